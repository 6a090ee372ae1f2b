#pragma once
/// @file
/// State-based conflict prediction as in BlueSky: straight-line extrapolation
/// of relative position and velocity to the closest point of approach.

#include <Eigen/Core>

namespace atc {

/// Closest point of approach of an intruder relative to the ownship.
struct ClosestApproach {
  double tcpa_s = 0.0;  // time to CPA; negative when diverging
  double dcpa_m = 0.0;  // distance at CPA (current distance when diverging)
};

/// `rel_position_m` = intruder - ownship, `rel_velocity_mps` likewise.
ClosestApproach closest_approach(const Eigen::Vector2d& rel_position_m,
                                 const Eigen::Vector2d& rel_velocity_mps);

/// A predicted conflict: CPA within `lookahead_s` closer than `radius_m`, or
/// already closer than the radius.
bool predicts_conflict(const Eigen::Vector2d& rel_position_m, const Eigen::Vector2d& rel_velocity_mps,
                       double radius_m, double lookahead_s);

}  // namespace atc
