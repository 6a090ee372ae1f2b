// The checks every received sample passes before it is used
// (idl/wire/sample_checks.h): a well-formed radar state and advisory pass,
// and each malformed field, one at a time, is rejected with a reason that
// says what was wrong. Limits are checked on both sides: just inside passes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "atc_msg/aircraft_state.h"
#include "atc_msg/speed_advisory.h"
#include "idl/wire/sample_checks.h"
#include "../core/test_sectors.h"

namespace atc::wire {
namespace {

constexpr std::uint64_t kRun = 7;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Two crossing routes (test_sectors.h); the check's limits are the sector's.
class StateCheck : public ::testing::Test {
 protected:
  StateCheck() : sector(testing::cross_scenario()), route(sector.routes().route(1)) {}

  /// Aircraft 4 at step 10, 60 km along route 1 (south -> north), exactly on
  /// it, at the initial speed, accelerating.
  msg::AircraftState good() const {
    msg::AircraftState s;
    const Eigen::Vector2d at = route.position_at(60000.0);
    const LatLon ll = sector.projection().to_latlon(at);
    s.aircraft_id(4);
    s.run_id(kRun);
    s.step(10);
    s.t_s(120.0);
    s.route_index(1);
    s.along_track_m(60000.0);
    s.x_m(at.x());
    s.y_m(at.y());
    s.lat_deg(ll.lat_deg);
    s.lon_deg(ll.lon_deg);
    s.heading_deg(route.heading_deg);
    s.tas_mps(sector.performance().initial_tas_mps);
    s.cas_mps(129.0);  // about its 251 kt CAS (not checked)
    s.accel_mps2(0.5);
    return s;
  }

  /// The reason for `good()` changed by `change`.
  std::string why(const std::function<void(msg::AircraftState&)>& change) const {
    msg::AircraftState s = good();
    change(s);
    return check_state(s, sector, kRun);
  }

  Sector sector;
  const Route& route;
};

/// Whether a rejection's `reason` contains `part` (what the log must say).
::testing::AssertionResult says(const std::string& reason, const std::string& part) {
  if (reason.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "reason \"" << reason << "\" does not contain \"" << part << "\"";
}

TEST_F(StateCheck, AWellFormedStatePasses) {
  EXPECT_EQ(check_state(good(), sector, kRun), "");
  EXPECT_EQ(why([](msg::AircraftState& s) { s.accel_mps2(-0.5); }), "");  // decelerating
  EXPECT_EQ(why([](msg::AircraftState& s) { s.accel_mps2(0.0); }), "");   // steady
  EXPECT_EQ(why([](msg::AircraftState& s) { s.step(0); }), "");
  EXPECT_EQ(why([&](msg::AircraftState& s) {  // at either end of the route
              s.along_track_m(0.0);
              s.x_m(route.start_m.x());
              s.y_m(route.start_m.y());
            }),
            "");
  EXPECT_EQ(why([&](msg::AircraftState& s) {
              s.along_track_m(route.length_m);
              s.x_m(route.exit_m.x());
              s.y_m(route.exit_m.y());
            }),
            "");
}

TEST_F(StateCheck, AnotherRunOrANegativeStepIsRejected) {
  EXPECT_TRUE(says(why([](msg::AircraftState& s) { s.run_id(8); }), "another run (8)"));
  EXPECT_TRUE(says(why([](msg::AircraftState& s) { s.step(-1); }), "negative step"));
}

// NaN, +inf and -inf in each of the ten floating-point fields.
TEST_F(StateCheck, EveryNonFiniteFieldIsRejected) {
  const std::vector<std::pair<const char*, std::function<void(msg::AircraftState&, double)>>> fields{
      {"t_s", [](msg::AircraftState& s, double v) { s.t_s(v); }},
      {"along_track_m", [](msg::AircraftState& s, double v) { s.along_track_m(v); }},
      {"x_m", [](msg::AircraftState& s, double v) { s.x_m(v); }},
      {"y_m", [](msg::AircraftState& s, double v) { s.y_m(v); }},
      {"lat_deg", [](msg::AircraftState& s, double v) { s.lat_deg(v); }},
      {"lon_deg", [](msg::AircraftState& s, double v) { s.lon_deg(v); }},
      {"heading_deg", [](msg::AircraftState& s, double v) { s.heading_deg(v); }},
      {"tas_mps", [](msg::AircraftState& s, double v) { s.tas_mps(v); }},
      {"cas_mps", [](msg::AircraftState& s, double v) { s.cas_mps(v); }},
      {"accel_mps2", [](msg::AircraftState& s, double v) { s.accel_mps2(v); }},
  };
  for (const auto& field : fields) {
    const auto& set = field.second;
    for (double bad : {std::nan(""), kInf, -kInf}) {
      // The reason says "non-finite field" but not which one (the caller
      // adds only the aircraft id).
      EXPECT_TRUE(says(why([&](msg::AircraftState& s) { set(s, bad); }), "non-finite")) << field.first << " = " << bad;
    }
  }
}

TEST_F(StateCheck, AnUnknownRouteIsRejected) {
  // The cross sector has routes 0 and 1.
  EXPECT_TRUE(says(why([](msg::AircraftState& s) { s.route_index(2); }), "unknown route 2"));
  EXPECT_TRUE(says(why([](msg::AircraftState& s) { s.route_index(65535); }), "unknown route 65535"));
}

TEST_F(StateCheck, AnAlongTrackDistanceOffTheRouteIsRejected) {
  // Position kept on the route's line, so only the distance is wrong.
  const auto at = [&](double along) {
    return why([&](msg::AircraftState& s) {
      const Eigen::Vector2d p = route.position_at(along);
      s.along_track_m(along);
      s.x_m(p.x());
      s.y_m(p.y());
    });
  };
  EXPECT_TRUE(says(at(-1.0), "along-track"));
  EXPECT_TRUE(says(at(route.length_m + 1.0), "along-track"));
}

TEST_F(StateCheck, ASpeedOutsideHalfTheMinimumToOneAndAHalfTheMaximumIsRejected) {
  // Limits: 0.5 tas_min and 1.5 tas_max of the sector's performance. 156 and
  // 346 kt CAS at FL250 (ISA: 238.62 K, 37.6 kPa, 0.549 kg/m^3; CAS -> impact
  // pressure at sea level -> TAS at altitude) are 118.54 and 253.37 m/s TAS,
  // so the limits are 59.27 and 380.06 m/s.
  const Performance& p = sector.performance();
  ASSERT_NEAR(p.tas_min_mps, 118.54, 0.05);
  ASSERT_NEAR(p.tas_max_mps, 253.37, 0.05);
  const auto with_tas = [&](double tas) { return why([&](msg::AircraftState& s) { s.tas_mps(tas); }); };
  EXPECT_EQ(with_tas(0.5 * p.tas_min_mps + 0.01), "");
  EXPECT_EQ(with_tas(1.5 * p.tas_max_mps - 0.01), "");
  EXPECT_TRUE(says(with_tas(0.5 * p.tas_min_mps - 0.01), "speed out of range"));
  EXPECT_TRUE(says(with_tas(1.5 * p.tas_max_mps + 0.01), "speed out of range"));
  EXPECT_TRUE(says(with_tas(0.0), "speed out of range"));
  EXPECT_TRUE(says(with_tas(-200.0), "speed out of range"));
}

TEST_F(StateCheck, AnAccelerationOtherThanZeroOrTheSpeedChangeRateIsRejected) {
  // The A320's rate is 0.5 m/s^2; anything else (1e-9 tolerance) is garbage.
  for (double bad : {0.25, -0.25, 0.5 + 1e-6, -1.0, 1e-3}) {
    EXPECT_TRUE(says(why([&](msg::AircraftState& s) { s.accel_mps2(bad); }), "acceleration")) << bad;
  }
}

TEST_F(StateCheck, APositionMoreThanOneMetreOffItsRouteIsRejected) {
  EXPECT_EQ(why([](msg::AircraftState& s) { s.x_m(s.x_m() + 0.9); }), "");
  EXPECT_TRUE(says(why([](msg::AircraftState& s) { s.x_m(s.x_m() + 1.1); }), "position not on its route"));
  EXPECT_TRUE(says(why([](msg::AircraftState& s) { s.y_m(s.y_m() - 1.1); }), "position not on its route"));
  // 0.8 m east and 0.8 m north: 1.13 m off.
  EXPECT_TRUE(says(why([](msg::AircraftState& s) {
                  s.x_m(s.x_m() + 0.8);
                  s.y_m(s.y_m() + 0.8);
                }),
                "position not on its route"));
  // On the route's line but 5 km further than it says it has flown.
  EXPECT_TRUE(says(why([&](msg::AircraftState& s) {
                     const Eigen::Vector2d p = route.position_at(65000.0);
                     s.x_m(p.x());
                     s.y_m(p.y());
                   }),
                   "position not on its route"));
}

msg::SpeedAdvisory good_advisory() {
  msg::SpeedAdvisory a;
  a.aircraft_id(4);
  a.run_id(kRun);
  a.step(5);
  a.action(msg::SpeedAction::SPEED_UP);
  a.share_slow_down(0.2f);
  a.share_hold(0.2f);
  a.share_speed_up(0.6f);
  a.agent_pid(4242);
  return a;
}

std::string advisory_why(const std::function<void(msg::SpeedAdvisory&)>& change) {
  msg::SpeedAdvisory a = good_advisory();
  change(a);
  return check_advisory(a, kRun, 5);
}

TEST(AdvisoryCheck, AWellFormedAdvisoryPasses) {
  EXPECT_EQ(check_advisory(good_advisory(), kRun, 5), "");
  for (msg::SpeedAction act : {msg::SpeedAction::SLOW_DOWN, msg::SpeedAction::HOLD, msg::SpeedAction::SPEED_UP})
    EXPECT_EQ(advisory_why([&](msg::SpeedAdvisory& a) { a.action(act); }), "");
  // A unanimous vote: shares 0, 1, 0.
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) {
              a.share_slow_down(0.0f);
              a.share_hold(1.0f);
              a.share_speed_up(0.0f);
            }),
            "");
  // 0.2 + 0.2 + 0.6005 = 1.0005: within the 1e-3 the check allows.
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.share_speed_up(0.6005f); }), "");
}

TEST(AdvisoryCheck, AnotherRunOrStepIsRejected) {
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.run_id(8); }), "advisory of another run (8)");
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.step(4); }), "stale advisory (step 4, now 5)");
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.step(6); }), "advisory for a future step (6, now 5)");
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.step(-1); }), "stale advisory (step -1, now 5)");
}

TEST(AdvisoryCheck, AnActionOutsideTheEnumerationIsRejected) {
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.action(static_cast<msg::SpeedAction>(3)); }),
            "action outside the enumeration (3)");
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.action(static_cast<msg::SpeedAction>(0xFFFFFFFFu)); }),
            "action outside the enumeration (4294967295)");
}

TEST(AdvisoryCheck, EachNonFiniteOrOutOfRangeShareIsRejected) {
  const std::vector<std::pair<const char*, std::function<void(msg::SpeedAdvisory&, float)>>> shares{
      {"share_slow_down", [](msg::SpeedAdvisory& a, float v) { a.share_slow_down(v); }},
      {"share_hold", [](msg::SpeedAdvisory& a, float v) { a.share_hold(v); }},
      {"share_speed_up", [](msg::SpeedAdvisory& a, float v) { a.share_speed_up(v); }},
  };
  const float inf = std::numeric_limits<float>::infinity();
  for (const auto& share : shares) {
    const auto& set = share.second;
    for (float bad : {std::nanf(""), inf, -inf, -0.01f, 1.01f}) {
      // Named as "share", not which of the three.
      EXPECT_EQ(advisory_why([&](msg::SpeedAdvisory& a) { set(a, bad); }), "share out of [0, 1]")
          << share.first << " = " << bad;
    }
  }
}

TEST(AdvisoryCheck, SharesThatDoNotSumToOneAreRejected) {
  // 0.2 + 0.2 + 0.5 = 0.9; 0.2 + 0.2 + 0.602 = 1.002 (over the 1e-3 allowed);
  // 0 + 0 + 0 = 0.
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.share_speed_up(0.5f); }), "shares do not sum to 1");
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) { a.share_speed_up(0.602f); }), "shares do not sum to 1");
  EXPECT_EQ(advisory_why([](msg::SpeedAdvisory& a) {
              a.share_slow_down(0.0f);
              a.share_hold(0.0f);
              a.share_speed_up(0.0f);
            }),
            "shares do not sum to 1");
}

}  // namespace
}  // namespace atc::wire
