// Every term of the shared reward (reward.h) against values worked out by
// hand: nothing near, an intruder inside the conflict range, a loss of
// separation (flagged or by distance), and the speed-change penalty psi.
#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/reward/reward.h"

namespace atc {
namespace {

constexpr double kLosNm = 3.0;  // the scenarios' default LoS radius
constexpr double kTol = 1e-12;  // a few roundings of numbers below 1

// Defaults: los_penalty 1, alpha 0.1, delta 0.005 /nm, near 10 nm, psi 0.001.
TEST(Reward, NothingNearAndHoldingIsZero) {
  const RewardConfig c;
  EXPECT_EQ(step_reward(c, false, INFINITY, kLosNm, Action::kHold), 0.0);  // no counted intruder
  EXPECT_EQ(step_reward(c, false, 25.0, kLosNm, Action::kHold), 0.0);
  // The range is d < near: at exactly 10 nm nothing is taken off.
  EXPECT_EQ(step_reward(c, false, 10.0, kLosNm, Action::kHold), 0.0);
}

TEST(Reward, InsideTheConflictRangeIsMinusAlphaPlusDeltaTimesDistance) {
  const RewardConfig c;
  // -0.1 + 0.005 * 6 = -0.07
  EXPECT_NEAR(step_reward(c, false, 6.0, kLosNm, Action::kHold), -0.07, kTol);
  // At the LoS radius itself (3 nm, not below it): -0.1 + 0.005 * 3 = -0.085
  EXPECT_NEAR(step_reward(c, false, 3.0, kLosNm, Action::kHold), -0.085, kTol);
  // Just inside the range: -0.1 + 0.005 * 9.5 = -0.0525
  EXPECT_NEAR(step_reward(c, false, 9.5, kLosNm, Action::kHold), -0.0525, kTol);
  // Nearer is worse: the term grows with the distance.
  EXPECT_LT(step_reward(c, false, 4.0, kLosNm, Action::kHold), step_reward(c, false, 8.0, kLosNm, Action::kHold));
}

TEST(Reward, LossOfSeparationIsTheFullPenalty) {
  const RewardConfig c;
  // Flagged lost: -1 whatever the distance handed in.
  EXPECT_EQ(step_reward(c, true, 0.0, kLosNm, Action::kHold), -1.0);
  EXPECT_EQ(step_reward(c, true, 7.0, kLosNm, Action::kHold), -1.0);
  EXPECT_EQ(step_reward(c, true, INFINITY, kLosNm, Action::kHold), -1.0);
  // Not flagged but the nearest intruder is inside the LoS radius: -1 too.
  EXPECT_EQ(step_reward(c, false, 2.9, kLosNm, Action::kHold), -1.0);
  // The radius is the caller's: 2.9 nm is inside the range (not a LoS) for a
  // 2.5 nm radius: -0.1 + 0.005 * 2.9 = -0.0855
  EXPECT_NEAR(step_reward(c, false, 2.9, 2.5, Action::kHold), -0.0855, kTol);
}

TEST(Reward, EverySpeedChangeCostsPsiOnTopOfTheStateTerm) {
  const RewardConfig c;
  // 0 - 0.001 for either change, none for hold (above).
  EXPECT_NEAR(step_reward(c, false, INFINITY, kLosNm, Action::kSlowDown), -0.001, kTol);
  EXPECT_NEAR(step_reward(c, false, INFINITY, kLosNm, Action::kSpeedUp), -0.001, kTol);
  // -0.1 + 0.005 * 6 - 0.001 = -0.071
  EXPECT_NEAR(step_reward(c, false, 6.0, kLosNm, Action::kSpeedUp), -0.071, kTol);
  // -1 - 0.001 = -1.001
  EXPECT_NEAR(step_reward(c, true, 0.0, kLosNm, Action::kSlowDown), -1.001, kTol);
}

// Every field of the configuration is used (none replaced by a constant):
// penalty 2, alpha 0.3, delta 0.02 /nm, near 12 nm, psi 0.05, LoS 5 nm.
TEST(Reward, EveryConfigurationFieldIsUsed) {
  RewardConfig c;
  c.los_penalty = 2.0;
  c.alpha = 0.3;
  c.delta_per_nm = 0.02;
  c.near_nm = 12.0;
  c.speed_change_penalty = 0.05;
  // -0.3 + 0.02 * 8 - 0.05 = -0.19
  EXPECT_NEAR(step_reward(c, false, 8.0, 5.0, Action::kSlowDown), -0.19, kTol);
  // 11 nm is inside a 12 nm range: -0.3 + 0.02 * 11 = -0.08
  EXPECT_NEAR(step_reward(c, false, 11.0, 5.0, Action::kHold), -0.08, kTol);
  EXPECT_EQ(step_reward(c, false, 12.0, 5.0, Action::kHold), 0.0);
  // 4 nm is inside a 5 nm LoS radius: -2 - 0.05 = -2.05
  EXPECT_NEAR(step_reward(c, false, 4.0, 5.0, Action::kSpeedUp), -2.05, kTol);
}

}  // namespace
}  // namespace atc
