#pragma once
/// @file
/// Loss-of-separation detection: every pair of aircraft closer than the LoS
/// radius (horizontal distance). A sort-and-sweep on x keeps it near O(n log n).

#include <span>
#include <vector>

#include <Eigen/Core>

#include "airspace_sim/traffic/aircraft.h"

namespace atc {

/// One aircraft's position, as the detector needs it.
struct PositionSample {
  AircraftId id = 0;
  Eigen::Vector2d position_m;
};

/// A pair closer than the radius; a < b.
struct SeparationLoss {
  AircraftId a = 0;
  AircraftId b = 0;
  double dist_m = 0.0;
  Eigen::Vector2d position_a_m;
  Eigen::Vector2d position_b_m;
};

/// Every pair of `aircraft` whose distance is below `radius_m`, sorted by (a, b).
std::vector<SeparationLoss> find_separation_losses(std::span<const PositionSample> aircraft,
                                                   double radius_m);

}  // namespace atc
