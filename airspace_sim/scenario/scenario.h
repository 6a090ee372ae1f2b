#pragma once
/// @file
/// The scenario model: what a scenario file says, in the file's own units
/// (degrees, feet, knots, seconds, nautical miles). `Sector` compiles it into
/// the SI form the simulation uses.

#include <optional>
#include <string>
#include <vector>

#include "airspace_sim/geo/local_projection.h"

namespace atc {

/// A straight route from its entry point to its exit point.
struct RouteSpec {
  std::string name;
  LatLon start;
  LatLon exit;
};

/// The aircraft type every route flies and its speed envelope.
struct AircraftSpec {
  std::string type = "A320";
  double altitude_ft = 25000.0;
  double initial_cas_kts = 251.0;
  double min_cas_kts = 156.0;   // the "slow down" selection
  double max_cas_kts = 346.0;   // the "speed up" selection
  double accel_mps2 = 0.5;      // BlueSky legacy cruise speed-change rate
};

/// Random inter-arrival interval of a route's spawns, uniform in [min_s, max_s].
struct InterArrival {
  double min_s = 180.0;
  double max_s = 360.0;
};

struct TrafficSpec {
  int total_aircraft = 30;
  std::string density = "default";  // name of the preset or "custom"
  InterArrival interarrival;
};

struct TimingSpec {
  double decision_interval_s = 12.0;  // radar update / advisory period
  double integration_step_s = 1.0;    // at most 1 s
};

struct SeparationSpec {
  double los_nm = 3.0;        // loss of separation below this horizontal distance
  double exit_nm = 5.0;       // an aircraft this close to its exit has exited
  double lookahead_s = 300.0; // state-based conflict prediction horizon
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  // file it was read from, for messages
  std::vector<RouteSpec> routes;
  std::optional<LatLon> centre;  // default: mean of the route end points
  AircraftSpec aircraft;
  TrafficSpec traffic;
  TimingSpec timing;
  SeparationSpec separation;
};

}  // namespace atc
