#include "supervisor/launch_plan.h"

#include <algorithm>

namespace atc {

LaunchPlan::LaunchPlan(std::vector<SpawnEvent> schedule, double decision_interval_s, double lead_wall_s, int max_waiting)
    : schedule_(std::move(schedule)), interval_s_(decision_interval_s), lead_wall_s_(lead_wall_s), max_waiting_(max_waiting) {}

void LaunchPlan::observe_clock(double sim_t_s, double wall_s) {
  if (last_sim_t_ >= 0.0 && wall_s > last_wall_ && sim_t_s > last_sim_t_) {
    const double r = (sim_t_s - last_sim_t_) / (wall_s - last_wall_);
    rate_ = rate_ == 0.0 ? r : 0.8 * rate_ + 0.2 * r;  // smooth: lockstep rates jump with the traffic
  }
  if (sim_t_s != last_sim_t_) {
    last_sim_t_ = sim_t_s;
    last_wall_ = wall_s;
  }
}

std::vector<AircraftId> LaunchPlan::due(double sim_t_s, int waiting) {
  std::vector<AircraftId> out;
  const double horizon = sim_t_s + std::max(interval_s_, rate_ * lead_wall_s_);
  while (next_ < schedule_.size()) {
    const SpawnEvent& e = schedule_[next_];
    const bool at_start = e.t_s <= 0.0;  // the first aircraft of every route: before anything runs
    if (!at_start && (e.t_s > horizon || waiting + static_cast<int>(out.size()) >= max_waiting_)) break;
    out.push_back(e.id);
    ++next_;
  }
  return out;
}

}  // namespace atc
