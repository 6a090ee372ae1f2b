#pragma once
/// @file
/// When and where aircraft enter the sector. A scenario with an explicit
/// schedule (traffic.schedule) gives it: the same for every seed. Otherwise
/// every route starts with one aircraft at t = 0; each route then spawns
/// again after its own random inter-arrival interval, U(min_s, max_s), until
/// the scenario's total is reached. Interval k of route r is draw k of the
/// stream (seed, spawn, r), so the schedule is a pure function of
/// (scenario, seed).

#include <cstdint>
#include <optional>
#include <vector>

#include "airspace_sim/scenario/scenario.h"
#include "airspace_sim/traffic/aircraft.h"

namespace atc {

struct SpawnEvent {
  double t_s = 0.0;  // on the integration grid
  int route = 0;
  AircraftId id = 0;  // ids are given in spawn order, 0-based
  /// Speed at creation; default: the scenario's initial speed.
  std::optional<double> initial_tas_mps = {};
};

/// The explicit schedule (id i is its entry i), or the first
/// `traffic.total_aircraft` random spawns in time order (ties by route);
/// times rounded to the integration step.
std::vector<SpawnEvent> make_spawn_schedule(const Scenario& scenario, std::uint64_t seed);

}  // namespace atc
