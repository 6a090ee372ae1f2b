// LoS handling (separation.on_los): a crossing of known geometry gives, under
// `remove` and under `continue`, the event count, times and closest approach
// that the geometry gives by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/episode/simulation_result.h"
#include "airspace_sim/geo/units.h"
#include "airspace_sim/world/world.h"
#include "test_sectors.h"

namespace atc {
namespace {

/// Aircraft 0 flies r0 from t = 0, aircraft 1 r1 from t_b, both at the same
/// speed v: aircraft 1 passes the crossing `lag_s` (about 30 s) after
/// aircraft 0. With x, y their signed distances past the crossing and c the
/// cosine between the routes, their distance is sqrt(x^2 + y^2 - 2 x y c).
/// Aircraft 2 follows on r0 at 600 s, far from both.
struct Crossing2 {
  std::shared_ptr<const Sector> sector;
  double v = 0, la = 0, lb = 0, c = 0, t_b = 0;

  explicit Crossing2(OnLos on_los) {
    Scenario s = testing::cross_scenario();
    s.separation.on_los = on_los;
    sector = std::make_shared<const Sector>(s);
    const Crossing x = *sector->routes().crossing(0, 1);
    v = sector->performance().initial_tas_mps;
    la = x.along_a_m;
    lb = x.along_b_m;
    c = sector->routes().route(0).direction.dot(sector->routes().route(1).direction);
    t_b = std::round((la - lb) / v + 30.0);
  }
  double lag_s() const { return t_b + lb / v - la / v; }
  double dist_m(double t) const {
    const double x = v * t - la, y = v * (t - t_b) - lb;
    return std::sqrt(x * x + y * y - 2.0 * x * y * c);
  }
  std::vector<SpawnEvent> schedule() const { return {{0.0, 0, 0}, {t_b, 1, 1}, {600.0, 0, 2}}; }
  /// Runs to the end; the violations in the order reported, the world at the end.
  std::vector<SeparationEvent> fly(World& world) const {
    std::vector<SeparationEvent> all;
    while (!world.finished() && world.step() < 1000) {
      const StepEvents e = world.advance();
      all.insert(all.end(), e.separation_losses.begin(), e.separation_losses.end());
    }
    return all;
  }
};

TEST(LosHandling, ACrossingOfKnownGeometryGivesTheHandComputedEpisode) {
  const double los_m = units::nm_to_m(3.0);
  for (const OnLos on_los : {OnLos::kRemove, OnLos::kContinue}) {
    SCOPED_TRACE(on_los == OnLos::kRemove ? "remove" : "continue");
    const Crossing2 g(on_los);
    ASSERT_NEAR(g.c, 0.0, 1e-3);  // about 90 degrees
    // By hand: the integration steps (1 s) at which both fly and are under 3 nm.
    double first = -1, last = -1, closest_t = -1;
    for (double t = g.t_b + 1; t < 2000; t += 1) {
      if (g.dist_m(t) < los_m) {
        if (first < 0) first = t;
        last = t;
        if (closest_t < 0 || g.dist_m(t) < g.dist_m(closest_t)) closest_t = t;
      }
    }
    ASSERT_GT(first, 0);
    // The sampled closest approach lies within a second's closing of the continuous one, v * lag / sqrt 2.
    const double continuous_m = g.v * g.lag_s() / std::sqrt(2.0);
    EXPECT_GE(g.dist_m(closest_t), continuous_m - 1e-3 * continuous_m);
    EXPECT_LE(g.dist_m(closest_t), continuous_m + g.v);

    World world(g.sector, g.schedule());
    const std::vector<SeparationEvent> events = g.fly(world);
    ASSERT_EQ(events.size(), 1u);
    const SeparationEvent& e = events.front();
    EXPECT_EQ(e.loss.a, 0u);
    EXPECT_EQ(e.loss.b, 1u);
    EXPECT_DOUBLE_EQ(e.t_s, first);
    EXPECT_EQ(e.step, static_cast<std::int64_t>(std::ceil(first / 12.0)) - 1);
    const SimulationResult r = summarize(world, 0, 1, events);
    EXPECT_EQ(r.los_events, 1);
    EXPECT_EQ(r.lost_separation, 2);
    EXPECT_EQ(r.score, 1);  // aircraft 2
    const double length0 = g.sector->routes().route(0).length_m, length1 = g.sector->routes().route(1).length_m;
    const double exit_m = units::nm_to_m(5.0);
    if (on_los == OnLos::kRemove) {
      // Both end at the first sample under 3 nm, at that distance.
      EXPECT_NEAR(e.loss.dist_m, g.dist_m(first), 1e-3);
      EXPECT_DOUBLE_EQ(r.outcomes[0].end_t_s, first);
      EXPECT_DOUBLE_EQ(r.outcomes[1].end_t_s, first);
    } else {
      // One episode, from its start, with the closest sample, ...
      EXPECT_NEAR(e.loss.dist_m, g.dist_m(closest_t), 1e-3);
      EXPECT_LT(g.dist_m(closest_t), g.dist_m(first) - 1000.0);  // much closer than at the start
      EXPECT_NEAR((e.loss.position_a_m - e.loss.position_b_m).norm(), e.loss.dist_m, 1e-6);
      // ... and both fly on to their exits, recorded as having lost separation.
      EXPECT_DOUBLE_EQ(r.outcomes[0].end_t_s, std::ceil((length0 - exit_m) / g.v));
      EXPECT_DOUBLE_EQ(r.outcomes[1].end_t_s, g.t_b + std::ceil((length1 - exit_m) / g.v));
      EXPECT_EQ(r.outcomes[0].status, FlightStatus::kLostSeparation);
      EXPECT_EQ(r.outcomes[1].status, FlightStatus::kLostSeparation);
      EXPECT_EQ(r.outcomes[2].status, FlightStatus::kExited);
      EXPECT_GT(last, closest_t);
    }
  }
}

// Under continue an episode is reported in the interval in which it ends:
// the first sample at or over 3 nm after it began.
TEST(LosHandling, ContinueReportsTheEpisodeWhenThePairSeparates) {
  const Crossing2 g(OnLos::kContinue);
  double end = -1;
  bool inside = false;
  for (double t = g.t_b + 1; t < 2000 && end < 0; t += 1) {
    if (g.dist_m(t) < units::nm_to_m(3.0)) inside = true;
    else if (inside) end = t;
  }
  ASSERT_GT(end, 0);
  World world(g.sector, g.schedule());
  while (!world.finished()) {
    const double before = world.t_s();
    const StepEvents e = world.advance();
    const bool ends_here = end > before && end <= world.t_s();
    EXPECT_EQ(e.separation_losses.size(), ends_here ? 1u : 0u) << "interval ending at " << world.t_s();
  }
}

}  // namespace
}  // namespace atc
