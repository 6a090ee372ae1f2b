#include "tools/view/conflicts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "airspace_sim/detection/conflict_probe.h"

namespace atc::view {

std::vector<std::pair<std::uint32_t, std::uint32_t>> predicted_conflicts(const std::vector<MovingAircraft>& aircraft,
                                                                         double radius_m, double lookahead_s) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < aircraft.size(); ++i) {
    for (std::size_t j = i + 1; j < aircraft.size(); ++j) {
      const MovingAircraft& a = aircraft[i];
      const MovingAircraft& b = aircraft[j];
      if (predicts_conflict(b.position_m - a.position_m, b.velocity_mps - a.velocity_mps, radius_m, lookahead_s)) {
        pairs.emplace_back(std::min(a.id, b.id), std::max(a.id, b.id));
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

Eigen::Vector2d velocity_mps(double heading_deg, double speed_mps) {
  const double h = heading_deg * std::numbers::pi / 180.0;
  return {speed_mps * std::sin(h), speed_mps * std::cos(h)};
}

}  // namespace atc::view
