#include "airspace_sim/episode/simulation_result.h"

#include <algorithm>

namespace atc {

SimulationResult summarize(const World& world, int index, std::uint64_t seed,
                           std::vector<SeparationEvent> violations) {
  SimulationResult r;
  r.index = index;
  r.seed = seed;
  r.steps = world.step();
  r.end_t_s = world.t_s();
  double flight_time = 0.0;
  for (const AircraftState& a : world.ended()) {
    r.outcomes.push_back({a.id, a.route, a.spawn_t_s, a.end_t_s, a.status, a.speed_changes, a.holds_forced});
    r.score += a.status == FlightStatus::kExited ? 1 : 0;
    r.lost_separation += a.status == FlightStatus::kLostSeparation ? 1 : 0;
    r.speed_changes += a.speed_changes;
    r.holds_forced += a.holds_forced;
    flight_time += a.end_t_s - a.spawn_t_s;
  }
  std::sort(r.outcomes.begin(), r.outcomes.end(),
            [](const AircraftOutcome& x, const AircraftOutcome& y) { return x.id < y.id; });
  r.aircraft = static_cast<int>(r.outcomes.size());
  r.mean_flight_time_s = r.aircraft > 0 ? flight_time / r.aircraft : 0.0;
  r.los_events = static_cast<int>(violations.size());
  r.violations = std::move(violations);
  return r;
}

}  // namespace atc
