#include "airspace_sim/detection/conflict_probe.h"

#include <algorithm>
#include <cmath>

namespace atc {

ClosestApproach closest_approach(const Eigen::Vector2d& rel_position_m,
                                 const Eigen::Vector2d& rel_velocity_mps) {
  const double v2 = rel_velocity_mps.squaredNorm();
  if (v2 < 1e-12) return {0.0, rel_position_m.norm()};  // no relative motion
  const double tcpa = -rel_position_m.dot(rel_velocity_mps) / v2;
  const double d2 = rel_position_m.squaredNorm() - tcpa * tcpa * v2;
  const double dcpa = tcpa > 0.0 ? std::sqrt(std::max(d2, 0.0)) : rel_position_m.norm();
  return {tcpa, dcpa};
}

bool predicts_conflict(const Eigen::Vector2d& rel_position_m, const Eigen::Vector2d& rel_velocity_mps,
                       double radius_m, double lookahead_s) {
  if (rel_position_m.norm() < radius_m) return true;
  const ClosestApproach cpa = closest_approach(rel_position_m, rel_velocity_mps);
  return cpa.tcpa_s > 0.0 && cpa.tcpa_s <= lookahead_s && cpa.dcpa_m < radius_m;
}

}  // namespace atc
