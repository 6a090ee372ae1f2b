#pragma once
/// @file
/// The soak's faults, injected into the running simulation's processes
/// through the supervisor's RunHooks: one every `every_s` of wall time, of a
/// kind and at an agent drawn from the soak's seed. kill: SIGKILL to an
/// agent (the supervisor must replace it); stop: SIGSTOP, then SIGCONT after
/// `stop_s` (the agent must catch up); loss: `loss_pct` % of UDP packets
/// dropped on lo for `loss_s` (only inside the soak's own network namespace).
/// Only processes of this run are signalled, by PID.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "supervisor/supervisor.h"

namespace atc {

struct FaultCounts {
  long kills = 0, stops = 0, losses = 0;
  long stops_resumed = 0, losses_healed = 0;
};

class FaultInjector final : public RunHooks {
 public:
  using Clock = std::chrono::steady_clock;
  /// `kinds`: a subset of {"kill", "stop", "loss"}; empty: no fault.
  FaultInjector(std::set<std::string> kinds, double every_s, double stop_s, double loss_pct, double loss_s,
                std::uint64_t seed);

  void on_tick(int sim, const std::map<AircraftId, ManagedProcess*>& agents) override;
  void on_simulation_end(int sim, const SimulationResult* r, const SupervisorCounters& c) override;
  /// The next fault, resume or heal.
  std::optional<Clock::time_point> next_tick() const override;

  /// Ends any fault still in force (at the end of the run).
  void heal();

  // Read by the soak's report thread while the supervisor runs.
  FaultCounts counts() const;
  SupervisorCounters counters() const;
  long failed_simulations() const;

 private:
  static Clock::duration seconds(double s);
  static void set_loss(double pct);

  const std::set<std::string> kinds_;
  const double every_s_, stop_s_, loss_pct_, loss_s_;
  const std::uint64_t seed_;
  Clock::time_point next_;
  long fault_index_ = 0;
  pid_t stopped_pid_ = 0;
  Clock::time_point resume_at_{};
  bool loss_on_ = false;
  Clock::time_point heal_at_{};

  mutable std::mutex mutex_;  // guards the three below
  FaultCounts counts_;
  SupervisorCounters counters_;
  long failed_ = 0;
};

}  // namespace atc
