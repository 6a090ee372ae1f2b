// Procedural training sectors (airspace_sim/scenario/procedural.h): valid,
// reproducible, varied, and never one of the evaluation cases A-D.
#include <gtest/gtest.h>

#include <map>

#include "airspace_sim/scenario/procedural.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/sector/sector.h"

namespace atc {
namespace {

TEST(ProceduralSector, EvaluationCasesResembleThemselvesSoTheRuleCanBite) {
  const std::vector<SectorSignature> eval = evaluation_signatures();
  ASSERT_EQ(eval.size(), 4u);
  EXPECT_EQ(eval[0].routes, 2);  // case A: one 17.7 deg crossing
  ASSERT_EQ(eval[0].crossing_deg.size(), 1u);
  EXPECT_NEAR(eval[0].crossing_deg[0], 17.7, 1.0);
  EXPECT_EQ(eval[1].routes, 3);  // case B: r2 crosses the parallel r0 and r1
  EXPECT_EQ(eval[1].crossing_deg.size(), 2u);
  EXPECT_EQ(eval[3].routes, 4);  // case D
  for (const SectorSignature& s : eval) EXPECT_TRUE(resembles(s, s, 8.0));
  SectorSignature a = eval[0];
  a.crossing_deg[0] += 5.0;
  EXPECT_TRUE(resembles(a, eval[0], 8.0));
  a.crossing_deg[0] += 5.0;
  EXPECT_FALSE(resembles(a, eval[0], 8.0));
  EXPECT_FALSE(resembles(eval[1], eval[2], 8.0));
}

TEST(ProceduralSector, NoGeneratedSectorResemblesAnEvaluationCase) {
  const std::vector<SectorSignature> eval = evaluation_signatures();
  std::map<int, int> by_routes;
  int near_case_a = 0;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    const Scenario s = procedural_sector(1, i, eval);
    const SectorSignature sig = sector_signature(s);
    for (std::size_t k = 0; k < eval.size(); ++k) {
      ASSERT_FALSE(resembles(sig, eval[k], ProceduralSpec{}.resemblance_deg))
          << s.source << " resembles case " << static_cast<char>('A' + k);
    }
    ++by_routes[sig.routes];
    if (sig.routes == 2 && sig.crossing_deg.size() == 1 && sig.crossing_deg[0] < 40.0) ++near_case_a;
  }
  // Varied: every route count is drawn, and shallow two-route crossings
  // (case A's kind, outside its exclusion band) remain in the mix.
  EXPECT_GT(by_routes[2], 300);
  EXPECT_GT(by_routes[3], 300);
  EXPECT_GT(by_routes[4], 300);
  EXPECT_GT(near_case_a, 10);
}

TEST(ProceduralSector, WithoutTheExclusionCaseALikeSectorsAreDrawn) {
  // The exclusion is what keeps them out: without it the generator does
  // produce sectors resembling case A.
  const std::vector<SectorSignature> eval = evaluation_signatures();
  int resembling = 0;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    if (resembles(sector_signature(procedural_sector(1, i, {})), eval[0], ProceduralSpec{}.resemblance_deg)) ++resembling;
  }
  EXPECT_GT(resembling, 0);
}

TEST(ProceduralSector, ReproducibleValidAndSelectableByName) {
  const Scenario a = procedural_sector(7, 42, evaluation_signatures());
  const Scenario b = load_scenario("procedural:7:42");
  ASSERT_EQ(a.routes.size(), b.routes.size());
  for (std::size_t r = 0; r < a.routes.size(); ++r) {
    EXPECT_EQ(a.routes[r].start.lat_deg, b.routes[r].start.lat_deg);
    EXPECT_EQ(a.routes[r].exit.lon_deg, b.routes[r].exit.lon_deg);
  }
  EXPECT_EQ(a.traffic.interarrival.min_s, b.traffic.interarrival.min_s);
  EXPECT_EQ(load_scenario("procedural:42").source, "procedural:1:42");
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Scenario s = procedural_sector(3, i, {});
    EXPECT_NO_THROW(Sector{s}) << s.source;
    EXPECT_GE(s.traffic.interarrival.min_s, 150.0);
    EXPECT_LE(s.traffic.interarrival.max_s, 480.0);
  }
}

TEST(ProceduralSector, BadNamesAndSpecsAreRejected) {
  EXPECT_THROW(load_scenario("procedural:"), ScenarioError);
  EXPECT_THROW(load_scenario("procedural:x"), ScenarioError);
  EXPECT_THROW(load_scenario("procedural:1:"), ScenarioError);
  EXPECT_THROW(load_scenario("procedural:-3"), ScenarioError);
  ProceduralSpec bad;
  bad.min_routes = 1;
  EXPECT_THROW(procedural_sector(1, 0, {}, bad), ScenarioError);
  bad = {};
  bad.min_crossing_deg = 170.0;
  EXPECT_THROW(procedural_sector(1, 0, {}, bad), ScenarioError);
}

}  // namespace
}  // namespace atc
