#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/detection/conflict_probe.h"
#include "airspace_sim/episode/simulation_result.h"
#include "airspace_sim/world/world.h"
#include "test_sectors.h"

namespace atc {
namespace {

// Two aircraft fly at equal speed toward the crossing of two perpendicular
// routes from equal distances: they meet there, and lose separation when
// their distance, sqrt(2) * d_to_crossing, falls under 3 nm.
TEST(World, LossOfSeparationOnACrossingIsDetectedWhenDistanceFallsUnder3Nm) {
  auto sector = std::make_shared<const Sector>(testing::cross_scenario());
  const Crossing c = *sector->routes().crossing(0, 1);
  // Start r1's aircraft so that both are equally far from the crossing.
  const double offset = c.along_a_m - c.along_b_m;
  ASSERT_GT(offset, 0.0);
  const double v = sector->performance().initial_tas_mps;
  const double t1 = std::round(offset / v);  // r1 aircraft spawns once r0's has flown `offset`
  World world(sector, std::vector<SpawnEvent>{{0.0, 0, 0}, {t1, 1, 1}});
  std::vector<SeparationEvent> losses;
  while (!world.finished() && world.step() < 200) {
    StepEvents e = world.advance();
    losses.insert(losses.end(), e.separation_losses.begin(), e.separation_losses.end());
  }
  ASSERT_EQ(losses.size(), 1u);
  const SeparationEvent& los = losses.front();
  EXPECT_EQ(los.loss.a, 0u);
  EXPECT_EQ(los.loss.b, 1u);
  EXPECT_LT(los.loss.dist_m, units::nm_to_m(3.0));
  // Distance shrinks by about sqrt(2) v per second: the first sample under 3 nm.
  EXPECT_GT(los.loss.dist_m, units::nm_to_m(3.0) - std::sqrt(2.0) * v * 1.01);
  // Expected time: when r0's aircraft is (3 nm / sqrt 2 + residual) from the crossing.
  const double t_expected = (c.along_a_m - units::nm_to_m(3.0) / std::sqrt(2.0)) / v;
  EXPECT_NEAR(los.t_s, t_expected, 2.0);
  ASSERT_EQ(world.ended().size(), 2u);
  for (const AircraftState& a : world.ended()) EXPECT_EQ(a.status, FlightStatus::kLostSeparation);
}

TEST(World, AnAircraftExitsWithin5NmOfItsRouteEnd) {
  auto sector = std::make_shared<const Sector>(testing::cross_scenario());
  World world(sector, std::vector<SpawnEvent>{{0.0, 0, 0}});
  const double length = sector->routes().route(0).length_m;
  const double v = sector->performance().initial_tas_mps;
  while (!world.finished()) world.advance();
  ASSERT_EQ(world.ended().size(), 1u);
  const AircraftState& a = world.ended().front();
  EXPECT_EQ(a.status, FlightStatus::kExited);
  EXPECT_LE(length - a.along_track_m, units::nm_to_m(5.0));
  EXPECT_GT(length - a.along_track_m, units::nm_to_m(5.0) - v * 1.0);
  EXPECT_NEAR(a.end_t_s, std::ceil((length - units::nm_to_m(5.0)) / v), 1e-9);
}

// The supervisor's share of forced holds divides by decision_steps: with
// every aircraft held at every step, each aircraft's forced holds equal its
// decision steps exactly (aircraft spawn and end inside steps here).
TEST(World, DecisionStepsCountEveryStepAnAircraftWasAsked) {
  auto sector = testing::shipped("B", 12);
  World world(sector, 3);
  while (!world.finished()) {
    for (const AircraftState& a : world.active()) world.force_hold(a.id);
    world.advance();
  }
  const SimulationResult r = summarize(world, 0, 3, {});
  ASSERT_EQ(r.outcomes.size(), 12u);
  std::int64_t steps = 0;
  int inside_a_step = 0;
  for (const AircraftOutcome& o : r.outcomes) {
    EXPECT_EQ(decision_steps(o, sector->decision_interval_s()), o.holds_forced) << "aircraft " << o.id;
    steps += decision_steps(o, sector->decision_interval_s());
    inside_a_step += std::fmod(o.spawn_t_s, sector->decision_interval_s()) != 0.0 ? 1 : 0;
  }
  EXPECT_EQ(steps, r.holds_forced);
  EXPECT_GT(inside_a_step, 0);  // the case the rule is about
  AircraftOutcome o;
  o.spawn_t_s = 24.0;
  o.end_t_s = 36.0;
  EXPECT_EQ(decision_steps(o, 12.0), 1);  // asked at 24 s; ended at 36 s, before the step of 36 s
  o.end_t_s = 37.0;
  EXPECT_EQ(decision_steps(o, 12.0), 2);
}

TEST(World, SpawnsFollowTheScheduleAndTheSimulationEnds) {
  auto sector = testing::shipped("B");
  World world(sector, 7);
  EXPECT_EQ(world.active().size(), 3u);  // one per route at t = 0
  std::size_t spawned = 3;
  while (!world.finished()) spawned += world.advance().spawned.size();
  EXPECT_EQ(spawned, 30u);
  EXPECT_EQ(world.ended().size(), 30u);
}

TEST(World, ApplyToAnInactiveAircraftIsRejected) {
  auto sector = testing::shipped("A");
  World world(sector, 1);
  EXPECT_THROW(world.apply(999, Action::kSpeedUp), std::invalid_argument);
  EXPECT_NO_THROW(world.apply(0, Action::kSpeedUp));
  EXPECT_EQ(world.find_active(0)->speed_changes, 1);
}

TEST(ConflictProbe, PredictsTheClosestApproachOfACrossing) {
  // Intruder 10 km east moving west at 100 m/s, ownship static: CPA in 100 s at 0 m.
  const ClosestApproach cpa = closest_approach({10000, 0}, {-100, 0});
  EXPECT_DOUBLE_EQ(cpa.tcpa_s, 100.0);
  EXPECT_NEAR(cpa.dcpa_m, 0.0, 1e-9);
  // Offset 3 km north: dcpa 3 km.
  const ClosestApproach off = closest_approach({10000, 3000}, {-100, 0});
  EXPECT_NEAR(off.dcpa_m, 3000.0, 1e-9);
  EXPECT_TRUE(predicts_conflict({10000, 3000}, {-100, 0}, 5556, 300));
  EXPECT_FALSE(predicts_conflict({10000, 3000}, {-100, 0}, 5556, 50));  // beyond look-ahead
  EXPECT_FALSE(predicts_conflict({10000, 3000}, {100, 0}, 5556, 300));  // diverging
}

}  // namespace
}  // namespace atc
