#pragma once
/// @file
/// The pairs the page draws as predicted conflicts: closest point of
/// approach within the scenario's look-ahead closer than the LoS radius
/// (airspace_sim/detection/conflict_probe.h, as BlueSky predicts), from the
/// positions and velocities of one sweep.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace atc::view {

struct MovingAircraft {
  std::uint32_t id = 0;
  Eigen::Vector2d position_m;
  Eigen::Vector2d velocity_mps;
};

/// Every pair (a < b) predicted to lose separation within `lookahead_s`, or already closer than `radius_m`.
std::vector<std::pair<std::uint32_t, std::uint32_t>> predicted_conflicts(const std::vector<MovingAircraft>& aircraft,
                                                                         double radius_m, double lookahead_s);

/// Velocity from true track (degrees, clockwise from north) and ground speed.
Eigen::Vector2d velocity_mps(double heading_deg, double speed_mps);

}  // namespace atc::view
