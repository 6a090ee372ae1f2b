#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/geo/isa.h"
#include "airspace_sim/geo/units.h"
#include "airspace_sim/traffic/kinematics.h"

namespace atc {
namespace {

Performance a320_fl250() { return Performance::from(AircraftSpec{}); }

// From 251 to 346 kt CAS at 0.5 m/s^2: t = (TAS(346) - TAS(251)) / 0.5, and
// the distance flown meanwhile is v0 t + a t^2 / 2 (closed form).
TEST(Kinematics, AccelerationFrom251To346KtMatchesClosedForm) {
  const Performance perf = a320_fl250();
  const double h = units::ft_to_m(25000);
  const double v0 = isa::cas_to_tas(units::kts_to_mps(251), h);
  const double v1 = isa::cas_to_tas(units::kts_to_mps(346), h);
  const double t_closed = (v1 - v0) / 0.5;
  ASSERT_GT(t_closed, 100.0);

  AircraftState a;
  a.tas_mps = v0;
  a.target_tas_mps = v0;
  select_speed(a, Action::kSpeedUp, perf);
  double t = 0.0;
  while (a.tas_mps < perf.tas_max_mps) {
    advance(a, perf, 1.0);
    t += 1.0;
    ASSERT_LT(t, 1000.0);
  }
  // Reached within the integration step that contains the closed-form time.
  EXPECT_GE(t, t_closed);
  EXPECT_LT(t - 1.0, t_closed);
  EXPECT_DOUBLE_EQ(a.tas_mps, v1);  // no overshoot
  const double d_closed = v0 * t_closed + 0.25 * t_closed * t_closed + v1 * (t - t_closed);
  EXPECT_NEAR(a.along_track_m, d_closed, 1e-6);
}

TEST(Kinematics, PositionDoesNotDependOnHowTimeIsCut) {
  const Performance perf = a320_fl250();
  AircraftState coarse, fine;
  coarse.tas_mps = fine.tas_mps = perf.initial_tas_mps;
  select_speed(coarse, Action::kSlowDown, perf);
  select_speed(fine, Action::kSlowDown, perf);
  for (int i = 0; i < 30; ++i) advance(coarse, perf, 12.0);
  for (int i = 0; i < 3600; ++i) advance(fine, perf, 0.1);
  EXPECT_NEAR(coarse.along_track_m, fine.along_track_m, 1e-5);
  EXPECT_DOUBLE_EQ(coarse.tas_mps, perf.tas_min_mps);
}

TEST(Kinematics, OneDecisionStepChangesSpeedBySixMetresPerSecond) {
  const Performance perf = a320_fl250();
  AircraftState a;
  a.tas_mps = a.target_tas_mps = perf.initial_tas_mps;
  select_speed(a, Action::kSlowDown, perf);
  EXPECT_DOUBLE_EQ(acceleration_mps2(a, perf), -0.5);
  for (int i = 0; i < 12; ++i) advance(a, perf, 1.0);
  EXPECT_NEAR(a.tas_mps, perf.initial_tas_mps - 6.0, 1e-9);
  select_speed(a, Action::kHold, perf);
  EXPECT_DOUBLE_EQ(acceleration_mps2(a, perf), 0.0);
  const double v = a.tas_mps;
  advance(a, perf, 12.0);
  EXPECT_DOUBLE_EQ(a.tas_mps, v);
}

TEST(Kinematics, SpeedStaysWithinTheCasLimits) {
  const Performance perf = a320_fl250();
  EXPECT_NEAR(perf.tas_min_mps, 118.548, 0.01);
  EXPECT_NEAR(perf.tas_max_mps, 253.39, 0.01);
  AircraftState a;
  a.tas_mps = a.target_tas_mps = perf.initial_tas_mps;
  select_speed(a, Action::kSpeedUp, perf);
  for (int i = 0; i < 1000; ++i) advance(a, perf, 1.0);
  EXPECT_DOUBLE_EQ(a.tas_mps, perf.tas_max_mps);
  select_speed(a, Action::kSlowDown, perf);
  for (int i = 0; i < 1000; ++i) advance(a, perf, 1.0);
  EXPECT_DOUBLE_EQ(a.tas_mps, perf.tas_min_mps);
}

}  // namespace
}  // namespace atc
