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

/// One aircraft of an explicit schedule, as its file gives it.
struct ScheduledFlight {
  double t_s = 0.0;               // creation time
  std::string route;              // a route's name
  std::string callsign;           // empty: none given
  std::optional<double> cas_kts;  // default: aircraft.initial_cas_kts
  std::string file;               // where it was written (CSV or .scn), for messages;
  int line = 0;                   // empty and 0 for an entry of the YAML itself
};

struct TrafficSpec {
  int total_aircraft = 30;
  std::string density = "default";  // name of the preset or "custom"
  InterArrival interarrival;
  /// Explicit traffic, in time order: when not empty, these aircraft and no
  /// others fly (density, interarrival and total_aircraft do not apply;
  /// total_aircraft is set to the schedule's size).
  std::vector<ScheduledFlight> schedule;
};

struct TimingSpec {
  double decision_interval_s = 12.0;  // radar update / advisory period
  double integration_step_s = 1.0;    // at most 1 s
};

/// What a loss of separation does to the two aircraft.
enum class OnLos {
  kRemove,    // both end there (the paper's protocol)
  kContinue,  // both fly on; each episode is counted once, with its closest approach (BlueSky's count)
};

struct SeparationSpec {
  double los_nm = 3.0;        // loss of separation below this horizontal distance
  double exit_nm = 5.0;       // an aircraft this close to its exit has exited
  double lookahead_s = 300.0; // state-based conflict prediction horizon
  OnLos on_los = OnLos::kRemove;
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
  /// What the reader of a foreign format (BlueSky .scn) made of it and what
  /// it dropped, for the programs to tell the user; not part of the model.
  std::vector<std::string> import_notes;
};

}  // namespace atc
