#pragma once
/// @file
/// The state of one simulated aircraft. Aircraft fly their route's straight
/// line, so position is one along-track distance.

#include <cstdint>
#include <limits>

namespace atc {

using AircraftId = std::uint32_t;

enum class FlightStatus : std::uint8_t {
  kActive = 0,
  kExited = 1,          // reached its exit without losing separation
  kLostSeparation = 2,  // came within the LoS radius of another aircraft (ended there, or
                        // under LoS handling continue, at its exit)
};

struct AircraftState {
  AircraftId id = 0;
  int route = 0;
  double along_track_m = 0.0;   // distance flown from the route start
  double tas_mps = 0.0;         // true airspeed
  double target_tas_mps = 0.0;  // selected speed the aircraft accelerates toward
  double spawn_t_s = 0.0;
  double end_t_s = std::numeric_limits<double>::quiet_NaN();  // time of exit or LoS
  FlightStatus status = FlightStatus::kActive;
  int speed_changes = 0;        // applied advisories other than hold
  int holds_forced = 0;         // steps held because no valid advisory arrived
  bool lost_separation = false; // has been in a loss of separation (it ends there unless LoS handling is continue)
};

}  // namespace atc
