#include "airspace_sim/traffic/spawn_schedule.h"

#include <algorithm>
#include <cmath>

#include "airspace_sim/random/counter_rng.h"

namespace atc {

std::vector<SpawnEvent> make_spawn_schedule(const Scenario& scenario, std::uint64_t seed) {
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
