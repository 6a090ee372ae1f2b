#pragma once
// Small sectors for tests, built in code so each test states its geometry.

#include <memory>

#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/sector/sector.h"

namespace atc::testing {

/// A shipped case with optional edits.
inline std::shared_ptr<const Sector> shipped(const char* name, int aircraft = 30) {
  Scenario s = load_scenario(name);
  s.traffic.total_aircraft = aircraft;
  return std::make_shared<const Sector>(s);
}

/// Two routes crossing at right angles at the sector centre (lat 40, lon -95):
/// r0 west -> east (crossing 127 km from its start), r1 south -> north
/// (crossing 111 km from its start).
inline Scenario cross_scenario() {
  Scenario s;
  s.name = "cross";
  s.source = "test";
  s.centre = LatLon{40.0, -95.0};
  s.routes = {{"r0", {40.0, -96.5}, {40.0, -93.5}}, {"r1", {39.0, -95.0}, {41.0, -95.0}}};
  return s;
}

}  // namespace atc::testing
