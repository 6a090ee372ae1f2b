#pragma once
/// @file
/// The supervisor: runs K simulations of a configuration across processes,
/// one after the other (each by a SimulationDriver, simulation_driver.h).
/// For each simulation it starts airspace_sim, starts every aircraft's
/// aircraft_agent shortly before the aircraft enters (LaunchPlan), tells the
/// simulator which process answers for which aircraft (atc/agent_roster),
/// watches the agents (exit status, DDS liveliness) and replaces one that
/// dies while its aircraft flies, logs every loss of separation, and
/// collects the result from DDS events (ResultCollector). At the end it
/// writes the same result files as atc_run.

#include <atomic>
#include <cstdint>
#include <chrono>
#include <optional>
#include <map>
#include <string>

#include "airspace_sim/episode/simulation_result.h"
#include "airspace_sim/cli/options.h"
#include "doda/catalog/policy_catalog.h"
#include "supervisor/process/managed_process.h"

namespace atc {

struct SupervisorOptions {
  ScenarioChoice scenario;
  PolicyOptions policy;
  int simulations = 1;
  std::uint64_t seed = 1;          // simulation i uses seed + i
  int domain = 0;
  std::string qos;                 // resolved profile path
  std::string keystore;            // --secure: DDS-Security keystore (empty: plain DDS)
  bool realtime = false;
  double time_scale = 1.0;
  double launch_lead_s = 1.5;      // wall seconds an agent starts before its aircraft
  int max_waiting_agents = 6;      // agents started and still waiting for their aircraft, at most
  double advisory_timeout_s = 0.0;  // 0: 60 s, or a new agent's first-sweep timeout + 15 s if longer
  double max_forced_holds = 0.5;   // share of aircraft-steps held for want of an advisory above which the run fails
  std::string out_dir;
  std::string sim_binary;          // default: next to the supervisor's own build
  std::string agent_binary;        // an external agent, exec'd (no spawner then)
  // "fork": agents forked from a pre-loaded spawner (supervisor/process/spawner_client.h);
  // "exec": each agent exec'd. Agents on host launchers are started by them.
  std::string agent_start = "fork";
  bool sim_stats = false;          // each airspace_sim writes logs/sim_NNNN_stats.json
  bool agent_traces = false;       // each agent writes logs/sim_NNNN_aircraft_MMM.trace.csv
  bool record_tracks = false;      // also write tracks.csv, from the radar sweeps (as atc_run --record-tracks)
  bool quiet = false;
  std::string view;                // [ADDR:]PORT: start atc_view beside the run (view_child.h); "": none
  double stop_after_s = 0.0;       // > 0: start no simulation after this much wall time (soak)
  // LAN (host launchers, see supervisor/lan/): 0 hosts runs everything here.
  int hosts = 0;                   // place agents on host launchers; wait for this many
  std::string sim_host;            // start airspace_sim through this host's launcher ("" : here)
  double host_timeout_s = 5.0;     // a launcher silent this long is lost: its processes are re-placed
  double wait_hosts_s = 30.0;      // at start, wait this long for the launchers
};

/// Counts over a whole run.
struct SupervisorCounters {
  long simulations = 0;
  long agents_started = 0;
  long replacements = 0;     // agents that died while their aircraft had not ended, and were replaced
  long aircraft = 0;
  long violations = 0;
};

/// Sees a run's processes while it goes (the soak test's fault injection).
class RunHooks {
 public:
  virtual ~RunHooks() = default;
  /// Every turn of the supervision loop (after each event, and at the
  /// time next_tick() asks for): the agent processes of the running
  /// simulation, by aircraft.
  virtual void on_tick(int /*sim_index*/, const std::map<AircraftId, ManagedProcess*>& /*agents*/) {}
  /// When the hook next needs a turn even if nothing happens (none: only on events).
  virtual std::optional<std::chrono::steady_clock::time_point> next_tick() const { return std::nullopt; }
  /// After each simulation (result null if it failed).
  virtual void on_simulation_end(int /*sim_index*/, const SimulationResult* /*result*/,
                                 const SupervisorCounters& /*so_far*/) {}
};

/// Checks everything, then runs. Returns the exit code: 0 done, 1 a
/// simulation failed or an error ended the run (nothing written; the
/// previous results in the directory are untouched), 2 bad configuration
/// (nothing was started), 3 results written but not the policy's (no agent
/// ever answered, or forced holds over max_forced_holds), 130 interrupted
/// by `stop` (everything started was stopped, nothing written). The run
/// state (run_state.json) always ends with the outcome, for any of them.
/// Its event loop takes over SIGINT and SIGTERM and sets `stop` on them.
int run_supervisor(const SupervisorOptions& options, std::atomic<bool>& stop, RunHooks* hooks = nullptr);

}  // namespace atc
