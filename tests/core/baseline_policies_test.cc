#include <gtest/gtest.h>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "test_sectors.h"

namespace atc {
namespace {

// Two aircraft meeting at a right-angle crossing: hold loses separation,
// MVP resolves it by speed alone.
TEST(Mvp, ResolvesACrossingConflictThatHoldLoses) {
  auto sector = std::make_shared<const Sector>(testing::cross_scenario());
  const Crossing c = *sector->routes().crossing(0, 1);
  const double v = sector->performance().initial_tas_mps;
  const std::vector<SpawnEvent> schedule{{0.0, 0, 0}, {std::round((c.along_a_m - c.along_b_m) / v), 1, 1}};
  for (bool mvp : {false, true}) {
    World world(sector, schedule);
    HoldPolicy hold;
    MvpPolicy resolver;
    Policy& policy = mvp ? static_cast<Policy&>(resolver) : hold;
    Observation obs;
    int losses = 0;
    while (!world.finished()) {
      const auto truth = world.truth_reports();
      for (const TrackReport& own : truth) {
        observe(*sector, ObservationConfig{}, own, truth, obs);
        world.apply(own.id, policy.decide({*sector, 1, own.id, world.step(), own, truth, obs}).action);
      }
      losses += static_cast<int>(world.advance().separation_losses.size());
    }
    EXPECT_EQ(losses, mvp ? 0 : 1) << (mvp ? "mvp" : "hold");
  }
}

TEST(RandomPolicy, DrawsDependOnlyOnSeedAircraftAndStep) {
  auto sector = testing::shipped("A");
  RandomPolicy p;
  TrackReport own;
  Observation obs;
  std::array<int, 3> counts{};
  for (std::int64_t step = 0; step < 3000; ++step) {
    const Action a = p.decide({*sector, 5, 0, step, own, {}, obs}).action;
    EXPECT_EQ(a, p.decide({*sector, 5, 0, step, own, {}, obs}).action);
    ++counts[static_cast<std::size_t>(index_of(a))];
  }
  for (int c : counts) EXPECT_NEAR(c, 1000, 120);
}

}  // namespace
}  // namespace atc
