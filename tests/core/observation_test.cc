#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/observation/observation.h"
#include "airspace_sim/traffic/kinematics.h"
#include "test_sectors.h"

namespace atc {
namespace {

constexpr double kR = 6371000.0;  // the projection's earth radius
constexpr double kDeg = units::kPi / 180.0;
const double kNm = units::nm_to_m(1.0);

TrackReport at(const Sector& s, AircraftId id, int route, double along_m, double tas_mps, double accel = 0.0) {
  TrackReport t;
  t.id = id;
  t.route = route;
  t.along_track_m = along_m;
  t.position_m = s.routes().route(route).position_at(along_m);
  t.tas_mps = tas_mps;
  t.accel_mps2 = accel;
  return t;
}

float speed_feature(const Sector& s, double tas) {
  const Performance& p = s.performance();
  return static_cast<float>((tas - p.tas_min_mps) / (p.tas_max_mps - p.tas_min_mps));
}

// Case B by hand: r0 flies west along latitude 41.0144, r2 south along
// longitude -93.79429, so in the equirectangular frame both are straight
// axis-parallel lines and every distance is a difference of coordinates.
TEST(Observation, CaseBHandWorkedGeometry) {
  auto sector = testing::shipped("B");
  const Sector& s = *sector;
  const double lat_c = (2 * 41.0144 + 2 * 41.5920 + 42.2628 + 40.3548) / 6.0;
  const double kx = kR * std::cos(lat_c * kDeg) * kDeg;  // metres per degree of longitude
  const double ky = kR * kDeg;                           // metres per degree of latitude
  const double len_r0 = kx * (95.0246 - 92.5640);
  const double len_r2 = ky * (42.2628 - 40.3548);
  const double max_d = std::max(len_r0, len_r2);
  EXPECT_NEAR(s.routes().route(0).length_m, len_r0, 1e-6);
  EXPECT_NEAR(s.routes().route(2).length_m, len_r2, 1e-6);
  EXPECT_NEAR(s.routes().max_length_m(), max_d, 1e-6);
  const double cross_r0 = kx * (93.79429 - 92.5640);  // crossing, along r0
  const double cross_r2 = ky * (42.2628 - 41.0144);   // crossing, along r2

  const double v_own = 200.0, v_int = 150.0;
  const TrackReport own = at(s, 0, 0, 20 * kNm, v_own, +0.5);
  const std::vector<TrackReport> traffic{
      own,
      at(s, 1, 2, 30 * kNm, v_int, -0.5),   // crossing route, both before the crossing
      at(s, 2, 0, 50 * kNm, v_own),         // same route, 30 nm ahead
      at(s, 3, 1, 40 * kNm, v_own),         // parallel route r1: never counted
      at(s, 4, 2, cross_r2 + 1 * kNm, v_int),  // r2, past the crossing: not counted
  };
  const Observation obs = observe(s, ObservationConfig{}, own, traffic);

  EXPECT_NEAR(obs.ownship(0), (len_r0 - 20 * kNm) / max_d, 1e-6);
  EXPECT_NEAR(obs.ownship(1), speed_feature(s, v_own), 1e-6);
  EXPECT_FLOAT_EQ(obs.ownship(2), 0.0f);  // route 0 of 3
  EXPECT_FLOAT_EQ(obs.ownship(3), 1.0f);  // accelerating
  EXPECT_NEAR(obs.ownship(4), 3 * kNm / max_d, 1e-6);

  ASSERT_EQ(obs.intruder_count(), 2);
  // Aircraft 1: dx = cross_r0 - 20 nm west of... own is at along 20 nm, the
  // crossing at cross_r0; the intruder 30 nm down r2 from its start, i.e.
  // cross_r2 - 30 nm north of the crossing.
  const double dx1 = cross_r0 - 20 * kNm, dy1 = cross_r2 - 30 * kNm;
  const double d1 = std::hypot(dx1, dy1);
  const double d2 = 30 * kNm;
  ASSERT_LT(d2, d1);  // the same-route aircraft is nearer: first column
  EXPECT_EQ(obs.intruder_ids[0], 2u);
  EXPECT_EQ(obs.intruder_ids[1], 1u);
  const auto i2 = obs.intruders.col(0);
  EXPECT_NEAR(i2(0), (len_r0 - 50 * kNm) / max_d, 1e-6);
  EXPECT_NEAR(i2(4), d2 / max_d, 1e-6);
  EXPECT_FLOAT_EQ(i2(5), 0.0f);  // same route: no crossing
  EXPECT_FLOAT_EQ(i2(6), 0.0f);
  const auto i1 = obs.intruders.col(1);
  EXPECT_NEAR(i1(0), (len_r2 - 30 * kNm) / max_d, 1e-6);
  EXPECT_NEAR(i1(1), speed_feature(s, v_int), 1e-6);
  EXPECT_FLOAT_EQ(i1(2), 1.0f);  // route 2 of 3
  EXPECT_FLOAT_EQ(i1(3), 0.0f);  // decelerating
  EXPECT_NEAR(i1(4), d1 / max_d, 1e-6);
  EXPECT_NEAR(i1(5), dx1 / max_d, 1e-6);
  EXPECT_NEAR(i1(6), dy1 / max_d, 1e-6);
  EXPECT_NEAR(obs.nearest_intruder_m, d2, 1e-6);
}

// For A, C and D: an independent line intersection (Eigen solve of
// start_a + s da = start_b + t db) gives the crossing; the observation of
// a pair placed before it must match.
struct CaseGeometry {
  const char* name;
  int routes;
  int crossings;
};

class ObservationEachCase : public ::testing::TestWithParam<CaseGeometry> {};

TEST_P(ObservationEachCase, CrossingPairFeaturesMatchAnIndependentIntersection) {
  const CaseGeometry g = GetParam();
  auto sector = testing::shipped(g.name);
  const Sector& s = *sector;
  ASSERT_EQ(s.routes().size(), g.routes);
  EXPECT_EQ(s.routes().crossing_count(), g.crossings);
  int checked = 0;
  for (int a = 0; a < s.routes().size(); ++a) {
    for (int b = 0; b < s.routes().size(); ++b) {
      if (a == b || !s.routes().crossing(a, b)) continue;
      const Route& ra = s.routes().route(a);
      const Route& rb = s.routes().route(b);
      Eigen::Matrix2d m;
      m << ra.exit_m - ra.start_m, -(rb.exit_m - rb.start_m);
      const Eigen::Vector2d st = m.colPivHouseholderQr().solve(rb.start_m - ra.start_m);
      const double ca = st(0) * ra.length_m, cb = st(1) * rb.length_m;
      // Place both 40% of the way to the crossing.
      const TrackReport own = at(s, 10, a, 0.6 * ca, 180.0);
      const TrackReport other = at(s, 11, b, 0.6 * cb, 220.0, 0.5);
      const double dist = (own.position_m - other.position_m).norm();
      const Observation obs = observe(s, ObservationConfig{}, own, std::vector<TrackReport>{own, other});
      const double max_d = s.routes().max_length_m();
      if (dist > units::nm_to_m(100.0)) {
        EXPECT_EQ(obs.intruder_count(), 0);
        continue;
      }
      ASSERT_EQ(obs.intruder_count(), 1) << g.name << " routes " << a << "," << b;
      EXPECT_NEAR(obs.intruders(4, 0), dist / max_d, 1e-6);
      EXPECT_NEAR(obs.intruders(5, 0), 0.4 * ca / max_d, 1e-5);
      EXPECT_NEAR(obs.intruders(6, 0), 0.4 * cb / max_d, 1e-5);
      EXPECT_NEAR(obs.intruders(2, 0), static_cast<double>(b) / (g.routes - 1), 1e-6);
      EXPECT_FLOAT_EQ(obs.intruders(3, 0), 1.0f);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Cases, ObservationEachCase,
                         ::testing::Values(CaseGeometry{"A", 2, 1}, CaseGeometry{"B", 3, 2},
                                           CaseGeometry{"C", 3, 3}, CaseGeometry{"D", 4, 5}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

// The geometry of the shipped cases as the paper and airspace_sim/scenarios/README.md give it.
TEST(Cases, RouteLengthsAndCrossingAnglesMatchMethodMd) {
  auto a = testing::shipped("A");
  EXPECT_NEAR(units::m_to_nm(a->routes().route(0).length_m), 224.6, 1.0);
  EXPECT_NEAR(a->routes().crossing(0, 1)->angle_deg, 17.7, 0.5);
  auto b = testing::shipped("B");
  for (const Route& r : b->routes().routes()) {
    EXPECT_GT(units::m_to_nm(r.length_m), 109.0);
    EXPECT_LT(units::m_to_nm(r.length_m), 116.0);
  }
  EXPECT_NEAR(b->routes().crossing(0, 2)->angle_deg, 90.0, 1.0);
  auto c = testing::shipped("C");
  std::vector<double> angles;
  for (auto [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}}) {
    angles.push_back(c->routes().crossing(i, j)->angle_deg);
  }
  std::sort(angles.begin(), angles.end());
  EXPECT_NEAR(angles[0], 38.0, 4.0);
  EXPECT_NEAR(angles[1], 77.0, 4.0);
  EXPECT_NEAR(angles[2], 115.0, 4.0);
}

TEST(Observation, SameRouteKeepsTheNearestTwoAheadAndBehindAndCapsTheCount) {
  auto sector = testing::shipped("A");
  const Sector& s = *sector;
  const TrackReport own = at(s, 0, 0, 100 * kNm, 200.0);
  std::vector<TrackReport> traffic{own};
  for (int k = 1; k <= 4; ++k) {
    traffic.push_back(at(s, static_cast<AircraftId>(k), 0, (100 + 10 * k) * kNm, 200.0));       // ahead
    traffic.push_back(at(s, static_cast<AircraftId>(10 + k), 0, (100 - 10 * k) * kNm, 200.0));  // behind
  }
  Observation obs = observe(s, ObservationConfig{}, own, traffic);
  ASSERT_EQ(obs.intruder_count(), 4);
  std::vector<AircraftId> ids = obs.intruder_ids;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<AircraftId>{1, 2, 11, 12}));
  ObservationConfig one;
  one.max_intruders = 1;
  obs = observe(s, one, own, traffic);
  ASSERT_EQ(obs.intruder_count(), 1);
  EXPECT_EQ(obs.intruder_ids[0], 1u);  // 10 nm ahead and 10 nm behind tie: lower id first
}

TEST(Observation, IntrudersBeyond100NmAreNotCounted) {
  auto sector = testing::shipped("A");
  const TrackReport own = at(*sector, 0, 0, 10 * kNm, 200.0);
  const TrackReport far = at(*sector, 1, 0, 120 * kNm, 200.0);
  EXPECT_EQ(observe(*sector, ObservationConfig{}, own, std::vector<TrackReport>{own, far}).intruder_count(), 0);
}

}  // namespace
}  // namespace atc
