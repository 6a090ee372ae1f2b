// Throughput of the simulation core: aircraft-steps per second (one
// aircraft advanced one integration step, with separation detection), with
// 30 and with 300 aircraft in the air, and whole decision steps with the
// observation of every aircraft built.
//
// The synthetic scenario keeps N aircraft flying: N/4 aircraft on each of
// the four routes of case D, spread along them, flying hold.

#include <chrono>
#include <cstdio>
#include <memory>

#include "airspace_sim/observation/observation.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/world/world.h"

namespace {

using Clock = std::chrono::steady_clock;

/// A world with `n` aircraft already spread along the routes.
atc::World make_world(const std::shared_ptr<const atc::Sector>& sector, int n) {
  std::vector<atc::SpawnEvent> schedule;
  for (int i = 0; i < n; ++i) schedule.push_back({0.0, i % sector->routes().size(), static_cast<atc::AircraftId>(i)});
  atc::World w(sector, schedule);
  return w;
}

struct Figures {
  double aircraft_steps_per_s;
  double decision_steps_per_s;
  double observe_us_per_aircraft;
};

Figures measure(int n) {
  atc::Scenario s = atc::load_scenario("D");
  s.traffic.total_aircraft = n;
  s.separation.los_nm = 0.01;  // keep everyone flying: measure cost, not outcomes
  s.separation.exit_nm = 0.1;
  // Longer routes so the aircraft stay in the air for the whole measurement.
  auto sector = std::make_shared<const atc::Sector>(s);
  atc::World world = make_world(sector, n);
  // Spread them: advance with different speeds for a while.
  for (const auto& a : world.active()) {
    world.apply(a.id, a.id % 3 == 0 ? atc::Action::kSlowDown : (a.id % 3 == 1 ? atc::Action::kHold : atc::Action::kSpeedUp));
  }
  for (int k = 0; k < 20; ++k) world.advance();

  // Integration throughput (advance includes detection and exits).
  const int steps = n >= 300 ? 100 : 400;
  const auto t0 = Clock::now();
  long aircraft_steps = 0;
  for (int k = 0; k < steps && !world.finished(); ++k) {
    aircraft_steps += static_cast<long>(world.active().size()) * sector->substeps_per_decision();
    world.advance();
  }
  const double adv_s = std::chrono::duration<double>(Clock::now() - t0).count();

  // Observation cost for every aircraft at one step, repeated.
  atc::ObservationConfig cfg;
  atc::Observation obs;
  const std::vector<atc::TrackReport> reports = world.truth_reports();
  const int reps = n >= 300 ? 20 : 200;
  const auto t1 = Clock::now();
  for (int r = 0; r < reps; ++r) {
    for (const atc::TrackReport& own : reports) atc::observe(*sector, cfg, own, reports, obs);
  }
  const double obs_s = std::chrono::duration<double>(Clock::now() - t1).count();
  const double obs_per_step_s = obs_s / reps;
  const double adv_per_step_s = adv_s / steps;
  return {static_cast<double>(aircraft_steps) / adv_s, 1.0 / (adv_per_step_s + obs_per_step_s),
          1e6 * obs_s / (reps * static_cast<double>(reports.size()))};
}

}  // namespace

int main() {
  std::printf("ATC-DODA simulation core benchmark (ISA %s, 1 thread)\n", ATC_ISA_LEVEL);
  std::printf("%-10s %22s %26s %22s\n", "aircraft", "aircraft-steps/s", "decision steps/s (+obs)", "observe us/aircraft");
  for (int n : {30, 300}) {
    const Figures f = measure(n);
    std::printf("%-10d %22.3g %26.1f %22.2f\n", n, f.aircraft_steps_per_s, f.decision_steps_per_s, f.observe_us_per_aircraft);
  }
  std::printf("(one aircraft-step = one aircraft advanced one 1 s integration step, with LoS and exit detection;\n"
              " BlueSky, Python, case B with 30 aircraft: ~6-9 thousand aircraft-steps/s per performance.md)\n");
  return 0;
}
