#pragma once
/// @file
/// One distributed simulation, as the supervisor drives it. It starts
/// airspace_sim, then each aircraft's aircraft_agent shortly before the
/// aircraft enters (LaunchPlan), names every agent on atc/agent_roster,
/// replaces an agent that dies while its aircraft has not ended, follows the
/// simulator's events into a ResultCollector, logs every loss of separation,
/// and stops every process it started when the simulation is over.
///
/// Inputs: the run's options and sector, the supervisor's DDS endpoints, and
/// the host launchers (null: every process on this host). Output: the
/// simulation's result rebuilt from the wire, or none if it failed or the
/// run was stopped; counters of the processes it started.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "airspace_sim/episode/simulation_result.h"
#include "airspace_sim/sector/sector.h"
#include "airspace_sim/util/progress_bar.h"
#include "idl/wire/agent_minting.h"
#include "idl/wire/node.h"
#include "supervisor/lan/launch_client.h"
#include "supervisor/launch_plan.h"
#include "supervisor/process/event_loop.h"
#include "supervisor/process/managed_process.h"
#include "supervisor/process/spawner_client.h"
#include "supervisor/result_collector.h"
#include "supervisor/supervisor.h"

namespace atc {

/// The supervisor's endpoints, created once per run and used by each of its
/// simulations in turn (the run id tells the simulations apart).
struct SupervisorEndpoints {
  wire::Reader<msg::AircraftLifecycle> lifecycle;
  wire::Reader<msg::SeparationEvent> separation;
  wire::Reader<msg::SimClock> clock;
  wire::Reader<msg::RadarSweep> sweeps;         // with --record-tracks only
  wire::Writer<msg::AgentRoster> roster;
  EventLoop* loop = nullptr;                    // the readers above wake it
};

/// The executables a simulation starts.
struct Executables {
  std::string sim;
  std::string agent;
  SpawnerClient* spawner = nullptr;  // local agents are forked from it (null: exec'd)
};

/// Counts of one simulation.
struct SimulationCounts {
  long agents_started = 0;
  long replacements = 0;
  long foreign_samples = 0;  // event samples from processes other than its simulator, rejected
};

class SimulationDriver final {
 public:
  SimulationDriver(const SupervisorOptions& options, std::shared_ptr<const Sector> sector, Executables executables,
                   const SupervisorEndpoints& endpoints, LaunchClient* launchers, const std::atomic<bool>& stop,
                   RunHooks* hooks);

  /// Runs simulation `index` (seed options.seed + index) to its end.
  std::optional<SimulationResult> run(int index, ProgressBar& bar, SimulationCounts& counts);

 private:
  /// One aircraft's agent process and how many came before it.
  struct AgentSlot {
    std::unique_ptr<ManagedProcess> process;
    std::uint32_t incarnation = 0;
    bool retry_of_first = false;  // its predecessors were reached by no sweep (roster retry_of_first)
    bool listed = false;  // on the roster (a remote agent once its launcher gave the pid)
    bool end_seen = false;
  };
  /// The state of the simulation being run.
  struct Simulation;

  void log(const std::string& m) const;
  std::vector<std::string> common_args(std::uint64_t seed, std::uint64_t run_id) const;
  std::unique_ptr<ManagedProcess> start_process(msg::LaunchProgram program, std::uint32_t key, std::uint32_t incarnation,
                                                std::uint64_t run_id, const std::vector<std::string>& argv,
                                                const std::string& log_path, std::string host,
                                                const std::function<RemoteParameters()>& remote);
  bool start_simulator(Simulation& s);
  void publish_roster(AircraftId id, std::uint64_t run_id, std::uint32_t pid, std::uint32_t incarnation,
                      const std::string& host, bool retry_of_first = false);
  void launch_agent(Simulation& s, AircraftId id, std::uint32_t incarnation, bool retry_of_first = false);
  /// How long a new agent waits for its first sweep: 0.15 s per aircraft
  /// of the run, at least 30 s.
  double first_sweep_timeout_s() const;
  /// Lockstep's wait for an advisory (airspace_sim --advisory-timeout):
  /// --advisory-timeout, or by default 60 s or the first-sweep timeout +
  /// 15 s if longer.
  double step_timeout_s() const;
  void list_if_started(const Simulation& s, AircraftId id, AgentSlot& slot);

  // The turns of the supervision loop.
  void take_events(Simulation& s);
  void take_sweeps(Simulation& s);
  bool holding_agents_for_sweeps(Simulation& s);
  bool launch_due_agents(Simulation& s);
  bool replace_dead_agents(Simulation& s);
  void report(Simulation& s, ProgressBar& bar);
  /// The next time the loop must turn without an event: the simulator's
  /// exit grace, the hold for sweeps, a host's expiry, the hooks' tick,
  /// and a watchdog turn at least every second.
  EventLoop::Clock::time_point next_deadline(const Simulation& s) const;

  // The end.
  void wait_for_last_sweeps(Simulation& s);
  void stop_processes(Simulation& s);
  std::optional<SimulationResult> result_of(Simulation& s);
  static void write_agent_stats(const std::string& path, const std::map<AircraftId, AgentSlot>& agents,
                                const ManagedProcess& sim);

  const SupervisorOptions& o_;
  std::shared_ptr<const Sector> sector_;
  Executables exe_;
  SupervisorEndpoints dds_;
  LaunchClient* launchers_;
  const std::atomic<bool>& stop_;
  RunHooks* hooks_;
  // DDS-Security: the identity of each agent started here, minted at its start (agent_minting.h).
  wire::AgentMinter minter_;
};

}  // namespace atc
