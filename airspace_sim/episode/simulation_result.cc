#include "airspace_sim/episode/simulation_result.h"

#include <algorithm>
#include <cmath>

namespace atc {

std::int64_t decision_steps(const AircraftOutcome& o, double decision_interval_s) {
  // Times are whole integration steps, so a small tolerance absorbs rounding.
  const auto first_step_at_or_after = [&](double t_s) {
    return static_cast<std::int64_t>(std::ceil(t_s / decision_interval_s - 1e-6));
  };
  return std::max<std::int64_t>(0, first_step_at_or_after(o.end_t_s) - first_step_at_or_after(o.spawn_t_s));
}

SimulationResult summarize(std::vector<AircraftOutcome> outcomes, std::vector<SeparationEvent> violations,
                           int index, std::uint64_t seed, std::int64_t steps, double end_t_s) {
  std::sort(outcomes.begin(), outcomes.end(),
            [](const AircraftOutcome& x, const AircraftOutcome& y) { return x.id < y.id; });
  SimulationResult r;
  r.index = index;
  r.seed = seed;
  r.steps = steps;
  r.end_t_s = end_t_s;
  double flight_time = 0.0;
  for (const AircraftOutcome& o : outcomes) {
    r.score += o.status == FlightStatus::kExited ? 1 : 0;
    r.lost_separation += o.status == FlightStatus::kLostSeparation ? 1 : 0;
    r.speed_changes += o.speed_changes;
    r.holds_forced += o.holds_forced;
    flight_time += o.end_t_s - o.spawn_t_s;
  }
  r.aircraft = static_cast<int>(outcomes.size());
  r.mean_flight_time_s = r.aircraft > 0 ? flight_time / r.aircraft : 0.0;
  // By start: under LoS handling continue an episode is reported when it ends
  // (remove reports each at its start, already in this order).
  std::stable_sort(violations.begin(), violations.end(), [](const SeparationEvent& x, const SeparationEvent& y) {
    if (x.t_s != y.t_s) return x.t_s < y.t_s;
    return x.loss.a != y.loss.a ? x.loss.a < y.loss.a : x.loss.b < y.loss.b;
  });
  r.los_events = static_cast<int>(violations.size());
  r.outcomes = std::move(outcomes);
  r.violations = std::move(violations);
  return r;
}

SimulationResult summarize(const World& world, int index, std::uint64_t seed,
                           std::vector<SeparationEvent> violations) {
  std::vector<AircraftOutcome> outcomes;
  for (const AircraftState& a : world.ended()) {
    outcomes.push_back({a.id, a.route, a.spawn_t_s, a.end_t_s, a.status, a.speed_changes, a.holds_forced});
  }
  return summarize(std::move(outcomes), std::move(violations), index, seed, world.step(), world.t_s());
}

}  // namespace atc
