// Throughput of the simulation core, single thread: aircraft-steps per
// second (one aircraft advanced one 1 s integration step, with loss-of-
// separation and exit detection) with 30 and with 300 aircraft in the air,
// and the cost of building every aircraft's observation at a decision step.
// Traffic: the synthetic steady:N sector (N aircraft flying at once, hold).

#include <chrono>
#include <cstdio>
#include <memory>

#include "airspace_sim/observation/observation.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/world/world.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Figures {
  double aircraft_steps_per_s;
  double observe_us_per_aircraft;
  double decision_step_ms;  // integrate 12 s + observe every aircraft
};

Figures measure(int n) {
  auto sector = std::make_shared<const atc::Sector>(atc::load_scenario("steady:" + std::to_string(n)));
  atc::World world(sector, 1);
  while (static_cast<int>(world.active().size()) < n) world.advance();  // everyone airborne

  const int steps = 150;  // 30 simulated minutes, all aircraft stay airborne
  long aircraft_steps = 0;
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) {
    aircraft_steps += static_cast<long>(world.active().size()) * sector->substeps_per_decision();
    world.advance();
  }
  const double advance_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (static_cast<int>(world.active().size()) != n) std::fprintf(stderr, "warning: aircraft left the air\n");

  const atc::ObservationConfig cfg;
  atc::Observation obs;
  const std::vector<atc::TrackReport> reports = world.truth_reports();
  const int reps = 3000 / n + 5;
  const auto t1 = Clock::now();
  for (int r = 0; r < reps; ++r) {
    for (const atc::TrackReport& own : reports) atc::observe(*sector, cfg, own, reports, obs);
  }
  const double observe_s = std::chrono::duration<double>(Clock::now() - t1).count();
  return {static_cast<double>(aircraft_steps) / advance_s, 1e6 * observe_s / (reps * static_cast<double>(n)),
          1e3 * (advance_s / steps + observe_s / reps)};
}

}  // namespace

int main() {
  std::printf("ATC-DODA simulation core (ISA %s, 1 thread, steady:N sector, hold)\n", ATC_ISA_LEVEL);
  std::printf("%-10s %20s %22s %24s\n", "aircraft", "aircraft-steps/s", "observe us/aircraft", "decision step ms (12 s)");
  for (int n : {30, 300}) {
    const Figures f = measure(n);
    std::printf("%-10d %20.3g %22.2f %24.3f\n", n, f.aircraft_steps_per_s, f.observe_us_per_aircraft, f.decision_step_ms);
  }
  std::printf("BlueSky (Python, case B, 30 aircraft, 1 s step): ~6-9e3 aircraft-steps/s (performance.md)\n");
  return 0;
}
