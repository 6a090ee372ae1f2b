#pragma once
/// @file
/// The outcome of one simulation, identical whether it ran in-process or
/// distributed, and how it is computed from a finished World.

#include <cstdint>
#include <vector>

#include "airspace_sim/surveillance/track_report.h"
#include "airspace_sim/traffic/aircraft.h"
#include "airspace_sim/world/world.h"

namespace atc {

struct AircraftOutcome {
  AircraftId id = 0;
  int route = 0;
  double spawn_t_s = 0.0;
  double end_t_s = 0.0;
  FlightStatus status = FlightStatus::kActive;
  int speed_changes = 0;
  int holds_forced = 0;
};

/// A position sample for trajectory plots (recorded only on request).
struct TrackPoint {
  std::int64_t step = 0;
  AircraftId id = 0;
  int route = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double tas_mps = 0.0;
};

/// The point of one radar report: the runner records the truth's, the
/// supervisor the radar sweeps' (the same reports, from the wire).
inline TrackPoint track_point(const TrackReport& r) {
  return {r.step, r.id, r.route, r.position_m.x(), r.position_m.y(), r.tas_mps};
}

struct SimulationResult {
  int index = 0;              // position in the run
  std::uint64_t seed = 0;
  int aircraft = 0;           // aircraft flown
  int score = 0;              // aircraft that exited without loss of separation
  int lost_separation = 0;    // aircraft ended by a loss of separation
  int los_events = 0;         // pairs that lost separation (continue: LoS episodes)
  int speed_changes = 0;      // advisories other than hold, all aircraft
  int holds_forced = 0;       // steps an aircraft held because no valid advisory came
  double mean_flight_time_s = 0.0;
  double end_t_s = 0.0;       // simulated time when the last aircraft ended
  std::int64_t steps = 0;     // decision steps
  std::int64_t reports_lost = 0;  // surveillance reports dropped by the loss model
  std::int64_t samples_rejected = 0;  // distributed: advisories refused by airspace_sim
  std::vector<SeparationEvent> violations;
  std::vector<AircraftOutcome> outcomes;  // by id
  std::vector<TrackPoint> tracks;         // empty unless recorded
};

/// The decision steps an aircraft was in the air for, each of which gave it
/// an advisory or a forced hold: the steps k with spawn_t_s <= k * interval
/// < end_t_s (an aircraft spawned during a step is first asked at the next
/// one; one that ended during a step is not asked again).
std::int64_t decision_steps(const AircraftOutcome& o, double decision_interval_s);

/// The result of aircraft outcomes (any order) and the violations (any
/// order; kept by start time, then pair); aggregates are summed in id order,
/// so any source of the same outcomes (a World, DDS lifecycle events) gives
/// identical bits.
SimulationResult summarize(std::vector<AircraftOutcome> outcomes, std::vector<SeparationEvent> violations,
                           int index, std::uint64_t seed, std::int64_t steps, double end_t_s);

/// Summarises a finished world and the violations seen while running it.
SimulationResult summarize(const World& world, int index, std::uint64_t seed,
                           std::vector<SeparationEvent> violations);

}  // namespace atc
