#include "airspace_sim/traffic/spawn_schedule.h"

#include <algorithm>
#include <cmath>

#include <stdexcept>
#include <string>

#include "airspace_sim/geo/isa.h"
#include "airspace_sim/geo/units.h"
#include "airspace_sim/random/counter_rng.h"

namespace atc {

namespace {

std::vector<SpawnEvent> explicit_schedule(const Scenario& scenario) {
  const double dt = scenario.timing.integration_step_s;
  const double altitude_m = units::ft_to_m(scenario.aircraft.altitude_ft);
  std::vector<SpawnEvent> events;
  events.reserve(scenario.traffic.schedule.size());
  for (const ScheduledFlight& f : scenario.traffic.schedule) {
    const auto route = std::find_if(scenario.routes.begin(), scenario.routes.end(),
                                    [&](const RouteSpec& r) { return r.name == f.route; });
    if (route == scenario.routes.end()) {
      throw std::invalid_argument("make_spawn_schedule: unknown route '" + f.route + "' (the scenario was not checked)");
    }
    SpawnEvent e{std::round(f.t_s / dt) * dt, static_cast<int>(route - scenario.routes.begin()),
                 static_cast<AircraftId>(events.size())};
    if (f.cas_kts) e.initial_tas_mps = isa::cas_to_tas(units::kts_to_mps(*f.cas_kts), altitude_m);
    events.push_back(e);
  }
  return events;
}

}  // namespace

std::vector<SpawnEvent> make_spawn_schedule(const Scenario& scenario, std::uint64_t seed) {
  if (!scenario.traffic.schedule.empty()) return explicit_schedule(scenario);
  const int routes = static_cast<int>(scenario.routes.size());
  const int total = scenario.traffic.total_aircraft;
  const InterArrival ia = scenario.traffic.interarrival;
  const double dt = scenario.timing.integration_step_s;

  // Each route needs at most `total` spawns; generate that many per route and
  // keep the earliest `total` overall.
  std::vector<SpawnEvent> all;
  all.reserve(static_cast<std::size_t>(routes * total));
  for (int r = 0; r < routes; ++r) {
    CounterRng rng(seed, RngPurpose::kSpawnSchedule, static_cast<std::uint64_t>(r));
    double t = 0.0;  // unrounded, so rounding never accumulates
    for (int k = 0; k < total; ++k) {
      if (k > 0) t += rng.uniform(ia.min_s, ia.max_s);
      all.push_back({std::round(t / dt) * dt, r, 0});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const SpawnEvent& a, const SpawnEvent& b) {
    return a.t_s != b.t_s ? a.t_s < b.t_s : a.route < b.route;
  });
  all.resize(static_cast<std::size_t>(total));
  for (std::size_t i = 0; i < all.size(); ++i) all[i].id = static_cast<AircraftId>(i);
  return all;
}

}  // namespace atc
