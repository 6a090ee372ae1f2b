#pragma once
/// @file
/// When to start each aircraft's agent process. An agent must be up when its
/// aircraft enters the sector, and a process takes about a second to start
/// and be discovered, so it is started `lead_wall_s` of wall time ahead of
/// its spawn time, judged by how fast simulated time currently runs (at
/// least one decision step ahead, at most `max_waiting` agents idle at once).

#include <cstdint>
#include <vector>

#include "airspace_sim/traffic/spawn_schedule.h"

namespace atc {

class LaunchPlan final {
 public:
  LaunchPlan(std::vector<SpawnEvent> schedule, double decision_interval_s, double lead_wall_s, int max_waiting);

  /// Records the simulation clock seen at a wall time (for the rate estimate).
  void observe_clock(double sim_t_s, double wall_s);
  /// Aircraft to launch now, given how many launched agents still wait for
  /// their aircraft; marks them launched.
  std::vector<AircraftId> due(double sim_t_s, int waiting);

  /// Simulated seconds per wall second, smoothed.
  double rate() const { return rate_; }
  bool all_launched() const { return next_ == schedule_.size(); }

 private:
  std::vector<SpawnEvent> schedule_;
  std::size_t next_ = 0;
  double interval_s_;
  double lead_wall_s_;
  int max_waiting_;
  double rate_ = 0.0;
  double last_sim_t_ = -1.0;
  double last_wall_ = 0.0;
};

}  // namespace atc
