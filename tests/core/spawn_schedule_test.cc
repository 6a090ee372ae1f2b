#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "airspace_sim/scenario/density.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "test_sectors.h"

namespace atc {
namespace {

TEST(SpawnSchedule, EveryRouteStartsAtZeroAndIdsFollowTime) {
  Scenario s = load_scenario("C");
  const auto sched = make_spawn_schedule(s, 3);
  ASSERT_EQ(sched.size(), 30u);
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(sched[static_cast<std::size_t>(r)].t_s, 0.0);
    EXPECT_EQ(sched[static_cast<std::size_t>(r)].route, r);
  }
  for (std::size_t i = 1; i < sched.size(); ++i) {
    EXPECT_LE(sched[i - 1].t_s, sched[i].t_s);
    EXPECT_EQ(sched[i].id, i);
  }
}

// Inter-arrival intervals of a route, pooled over many seeds, follow
// U(min, max): range, mean, variance and a Kolmogorov-Smirnov bound.
TEST(SpawnSchedule, IntervalsAreUniformOnTheDensityRange) {
  for (const char* density : {"default", "high", "low"}) {
    Scenario s = load_scenario("B");
    s.traffic.interarrival = *density_preset(density);
    s.traffic.total_aircraft = 60;
    const double lo = s.traffic.interarrival.min_s, hi = s.traffic.interarrival.max_s;
    std::vector<double> gaps;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      std::map<int, double> last;
      for (const SpawnEvent& e : make_spawn_schedule(s, seed)) {
        if (last.contains(e.route)) gaps.push_back(e.t_s - last[e.route]);
        last[e.route] = e.t_s;
      }
    }
    ASSERT_GT(gaps.size(), 5000u);
    double sum = 0, ss = 0;
    for (double g : gaps) {
      // Times are rounded to the 1 s grid, so a gap may stray by 1 s.
      EXPECT_GE(g, lo - 1.0);
      EXPECT_LE(g, hi + 1.0);
      sum += g;
    }
    const double mean = sum / static_cast<double>(gaps.size());
    for (double g : gaps) ss += (g - mean) * (g - mean);
    const double var = ss / static_cast<double>(gaps.size() - 1);
    EXPECT_NEAR(mean, (lo + hi) / 2, 4.0 * (hi - lo) / std::sqrt(12.0 * static_cast<double>(gaps.size())) + 0.5) << density;
    EXPECT_NEAR(var, (hi - lo) * (hi - lo) / 12.0, 0.1 * (hi - lo) * (hi - lo) / 12.0 + 1.0) << density;
    std::sort(gaps.begin(), gaps.end());
    double ks = 0;
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      const double cdf = std::clamp((gaps[i] - lo) / (hi - lo), 0.0, 1.0);
      ks = std::max(ks, std::abs(cdf - static_cast<double>(i + 1) / static_cast<double>(gaps.size())));
    }
    // 1.63/sqrt(n) is the 1% critical value; the 1 s rounding adds 1/(hi-lo).
    EXPECT_LT(ks, 1.63 / std::sqrt(static_cast<double>(gaps.size())) + 1.0 / (hi - lo)) << density;
  }
}

TEST(SpawnSchedule, SameSeedSameScheduleOtherSeedAnother) {
  Scenario s = load_scenario("D");
  const auto a = make_spawn_schedule(s, 11), b = make_spawn_schedule(s, 11), c = make_spawn_schedule(s, 12);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t_s, b[i].t_s);
    EXPECT_EQ(a[i].route, b[i].route);
    differs = differs || a[i].t_s != c[i].t_s || a[i].route != c[i].route;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace atc
