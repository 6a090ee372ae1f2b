#include "supervisor/track_recorder.h"

namespace atc {

bool TrackRecorder::on_sweep(const msg::RadarSweep& s) {
  if (s.run_id() != run_id_ || s.phase() != msg::RunPhase::RUN_STEP || s.step() < 0) return false;
  std::vector<TrackPoint>& points = by_step_[s.step()];
  points.clear();  // a sweep received twice (a repair) counts once
  for (const msg::AircraftState& r : s.reports()) {
    points.push_back({r.step(), r.aircraft_id(), r.route_index(), r.x_m(), r.y_m(), r.tas_mps()});
  }
  return true;
}

std::vector<std::int64_t> TrackRecorder::missing_steps(std::int64_t steps) const {
  std::vector<std::int64_t> missing;
  for (std::int64_t k = 0; k < steps; ++k) {
    if (!by_step_.contains(k)) missing.push_back(k);
  }
  return missing;
}

std::vector<TrackPoint> TrackRecorder::points() const {
  std::vector<TrackPoint> all;
  for (const auto& [step, points] : by_step_) all.insert(all.end(), points.begin(), points.end());
  return all;
}

}  // namespace atc
