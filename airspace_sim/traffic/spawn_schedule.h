#pragma once
/// @file
/// When and where aircraft enter the sector. Every route starts with one
/// aircraft at t = 0; each route then spawns again after its own random
/// inter-arrival interval, U(min_s, max_s), until the scenario's total is
/// reached. Interval k of route r is draw k of the stream (seed, spawn, r), so
/// the schedule is a pure function of (scenario, seed).

#include <cstdint>
#include <vector>

#include "airspace_sim/scenario/scenario.h"
#include "airspace_sim/traffic/aircraft.h"

namespace atc {

struct SpawnEvent {
  double t_s = 0.0;  // on the integration grid
  int route = 0;
  AircraftId id = 0;  // ids are given in spawn order, 0-based
};

/// The first `traffic.total_aircraft` spawns in time order (ties by route),
/// with times rounded to the integration step.
std::vector<SpawnEvent> make_spawn_schedule(const Scenario& scenario, std::uint64_t seed);

}  // namespace atc
