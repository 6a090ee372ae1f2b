#pragma once
/// @file
/// One aircraft as surveillance reports it at a decision step: the data an
/// aircraft's agent receives of itself and of the traffic around it. It maps
/// one to one onto the IDL type atc::msg::AircraftState.

#include <cstdint>

#include <Eigen/Core>

#include "airspace_sim/traffic/aircraft.h"

namespace atc {

struct TrackReport {
  AircraftId id = 0;
  std::int64_t step = 0;       // decision step of the measurement
  int route = 0;
  double along_track_m = 0.0;  // distance flown from the route start
  double cross_track_m = 0.0;  // offset left(+)/right(-) of the route; 0 for true states
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // local frame
  double tas_mps = 0.0;
  double accel_mps2 = 0.0;     // -accel, 0 or +accel
};

}  // namespace atc
