#pragma once
/// @file
/// The aircraft_agent process: one aircraft's decision maker. It subscribes
/// to the radar sweeps, builds its own traffic picture and observation from
/// what it received over DDS (never from the simulator's memory), runs its
/// policy (plain or DODA) locally, and publishes its advisory for each sweep
/// its aircraft is in. It ends when its aircraft is no longer in the sweeps
/// (it exited or lost separation), or when a sweep says the run ended.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "airspace_sim/cli/options.h"
#include "airspace_sim/sector/sector.h"
#include "doda/catalog/policy_catalog.h"

namespace atc {

struct AgentOptions {
  ScenarioChoice scenario;
  PolicyOptions policy;
  std::uint64_t seed = 1;        // the simulation's seed: every draw is keyed by it
  std::uint64_t run_id = 1;
  std::uint32_t aircraft = 0;
  std::uint32_t incarnation = 0;
  std::uint32_t sim_pid = 0;       // accept sweeps only from this process (0: any)
  double deadline_s = 0.0;         // real time: offered advisory deadline (0: none)
  int domain = 0;
  std::string qos;
  std::string keystore;            // --secure: DDS-Security keystore (empty: plain DDS)
  double start_timeout_s = 120.0;  // give up if the aircraft never appears
  // Leave (exit 4, the supervisor starts a replacement) if no sweep of the
  // simulator arrived by then: the sweeps do not reach this process. Seen
  // once: 21 agents started within one second of a steady:50 run never
  // received a sweep, while their replacements received them at once.
  double first_sweep_timeout_s = 30.0;
  // Leave (exit 4) if, after a sweep, no newer one arrived for this long:
  // the sweeps stopped reaching this process. A healthy lockstep run sends
  // one at least every simulator step timeout (60 s by default), so the
  // supervisor passes that plus the first-sweep timeout. Seen once at 500
  // agents: an agent that had taken a few sweeps received no user data
  // again (its discovery traffic still flowed), and the simulator held its
  // aircraft 60 s a step until the agent was ended by hand. 0: 60 s plus
  // the first-sweep timeout.
  double sweep_gap_timeout_s = 0.0;
  std::string trace_path;          // optional CSV: every observation and decision
};

/// What an agent loads before it creates its participant: its scenario's
/// sector and its policy (the model's weights). A spawner (spawner.h)
/// loads it once and every agent forked from it shares the pages.
struct AgentPreload {
  std::string key;  // the scenario and policy options it was loaded for (preload_key)
  std::shared_ptr<const Sector> sector;
  PolicyBundle policy;
};

/// The scenario and policy options as one string: two agents with the same
/// key load the same preload.
std::string preload_key(const ScenarioChoice& scenario, const PolicyOptions& policy);
/// Loads them. Throws as loading in the agent would (ScenarioError,
/// nn::ModelError, std::invalid_argument).
AgentPreload load_agent_preload(const ScenarioChoice& scenario, const PolicyOptions& policy);

/// Returns the exit code (exit_codes.h): done, never appeared, no sweep,
/// stopped; it throws where agent_main returns failure or bad config. With
/// `preload` (its key must be the options'), the sector and policy are
/// taken from it instead of being loaded.
int run_aircraft_agent(const AgentOptions& options, const std::atomic<bool>& stop,
                       const AgentPreload* preload = nullptr);

}  // namespace atc
