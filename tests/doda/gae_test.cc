// Rewards and GAE of one aircraft's flight (credit_aircraft) against a hand
// computation: each decision is judged by the nearest intruder at the next
// one, the last by how the flight ended (exit or loss of separation), and
// nothing is bootstrapped past that end.
//
//   delta_i = r_i + gamma V_{i+1} (1 - done_i) - V_i
//   A_i     = delta_i + gamma lambda (1 - done_i) A_{i+1}
//   R_i     = A_i + V_i
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "airspace_sim/geo/units.h"
#include "doda/train/rollout.h"

namespace atc::train {
namespace {

constexpr double kLosNm = 3.0;
// Rewards, values and results are floats: a few roundings of numbers below 1.
constexpr double kTol = 1e-6;

Transition decision(Action action, float value, double nearest_nm) {
  Transition t;
  t.action = action;
  t.value = value;
  t.observation.nearest_intruder_m = std::isinf(nearest_nm) ? INFINITY : units::nm_to_m(nearest_nm);
  t.done = true;  // stale flags must be overwritten
  return t;
}

std::vector<Transition*> pointers(std::vector<Transition>& flight) {
  std::vector<Transition*> p;
  for (Transition& t : flight) p.push_back(&t);
  return p;
}

// Four decisions, then the aircraft exits; gamma 0.9, lambda 0.8 (gamma
// lambda = 0.72), default reward (alpha 0.1, delta 0.005, near 10, psi 0.001).
TEST(Gae, FourStepFlightEndingInAnExit) {
  std::vector<Transition> flight{
      decision(Action::kHold, 0.5f, INFINITY),  // its own nearest is never used
      decision(Action::kSpeedUp, 0.4f, 6.0),
      decision(Action::kHold, -0.2f, 20.0),
      decision(Action::kSlowDown, 0.1f, 4.0),
  };
  std::vector<Transition*> p = pointers(flight);
  credit_aircraft(p, FlightStatus::kExited, kLosNm, RewardConfig{}, 0.9, 0.8);

  // Rewards: r0 judged at 6 nm: -0.1 + 0.005*6 = -0.07; r1 at 20 nm, a speed
  // change: 0 - 0.001; r2 at 4 nm: -0.1 + 0.005*4 = -0.08; r3 the exit, a
  // speed change: 0 - 0.001.
  EXPECT_NEAR(flight[0].reward, -0.07, kTol);
  EXPECT_NEAR(flight[1].reward, -0.001, kTol);
  EXPECT_NEAR(flight[2].reward, -0.08, kTol);
  EXPECT_NEAR(flight[3].reward, -0.001, kTol);
  EXPECT_FALSE(flight[0].done);
  EXPECT_FALSE(flight[1].done);
  EXPECT_FALSE(flight[2].done);
  EXPECT_TRUE(flight[3].done);

  // i=3 (done): delta = -0.001 - 0.1 = -0.101 = A3; R3 = -0.101 + 0.1 = -0.001
  // i=2: delta = -0.08 + 0.9*0.1 + 0.2 = 0.21; A2 = 0.21 + 0.72*(-0.101) = 0.13728;
  //      R2 = 0.13728 - 0.2 = -0.06272
  // i=1: delta = -0.001 + 0.9*(-0.2) - 0.4 = -0.581; A1 = -0.581 + 0.72*0.13728
  //      = -0.4821584; R1 = -0.4821584 + 0.4 = -0.0821584
  // i=0: delta = -0.07 + 0.9*0.4 - 0.5 = -0.21; A0 = -0.21 + 0.72*(-0.4821584)
  //      = -0.557154048; R0 = -0.557154048 + 0.5 = -0.057154048
  EXPECT_NEAR(flight[3].advantage, -0.101, kTol);
  EXPECT_NEAR(flight[2].advantage, 0.13728, kTol);
  EXPECT_NEAR(flight[1].advantage, -0.4821584, kTol);
  EXPECT_NEAR(flight[0].advantage, -0.557154048, kTol);
  EXPECT_NEAR(flight[3].return_, -0.001, kTol);
  EXPECT_NEAR(flight[2].return_, -0.06272, kTol);
  EXPECT_NEAR(flight[1].return_, -0.0821584, kTol);
  EXPECT_NEAR(flight[0].return_, -0.057154048, kTol);
}

// Three decisions, then a loss of separation; gamma 0.5, lambda 0.5 (gamma
// lambda = 0.25).
TEST(Gae, ThreeStepFlightEndingInALossOfSeparation) {
  std::vector<Transition> flight{
      decision(Action::kHold, 0.25f, 30.0),
      decision(Action::kHold, -0.5f, 8.0),
      decision(Action::kSpeedUp, -0.75f, 5.0),
  };
  std::vector<Transition*> p = pointers(flight);
  credit_aircraft(p, FlightStatus::kLostSeparation, kLosNm, RewardConfig{}, 0.5, 0.5);

  // r0 at 8 nm: -0.1 + 0.04 = -0.06; r1 at 5 nm: -0.1 + 0.025 = -0.075;
  // r2 the LoS, a speed change: -1 - 0.001 = -1.001.
  EXPECT_NEAR(flight[0].reward, -0.06, kTol);
  EXPECT_NEAR(flight[1].reward, -0.075, kTol);
  EXPECT_NEAR(flight[2].reward, -1.001, kTol);
  EXPECT_TRUE(flight[2].done);

  // i=2 (done): A2 = -1.001 + 0.75 = -0.251; R2 = -1.001
  // i=1: delta = -0.075 + 0.5*(-0.75) + 0.5 = 0.05; A1 = 0.05 + 0.25*(-0.251)
  //      = -0.01275; R1 = -0.01275 - 0.5 = -0.51275
  // i=0: delta = -0.06 + 0.5*(-0.5) - 0.25 = -0.56; A0 = -0.56 + 0.25*(-0.01275)
  //      = -0.5631875; R0 = -0.5631875 + 0.25 = -0.3131875
  EXPECT_NEAR(flight[2].advantage, -0.251, kTol);
  EXPECT_NEAR(flight[1].advantage, -0.01275, kTol);
  EXPECT_NEAR(flight[0].advantage, -0.5631875, kTol);
  EXPECT_NEAR(flight[2].return_, -1.001, kTol);
  EXPECT_NEAR(flight[1].return_, -0.51275, kTol);
  EXPECT_NEAR(flight[0].return_, -0.3131875, kTol);
}

// A one-decision flight: no successor to bootstrap from, so A = r - V and
// R = r, for an exit (r = 0, hold) and a LoS (r = -1, hold). V = 0.3.
TEST(Gae, SingleDecisionFlightIsNotBootstrapped) {
  for (const auto& [outcome, r] :
       {std::pair{FlightStatus::kExited, 0.0}, std::pair{FlightStatus::kLostSeparation, -1.0}}) {
    std::vector<Transition> flight{decision(Action::kHold, 0.3f, 2.0)};  // its own 2 nm does not count
    std::vector<Transition*> p = pointers(flight);
    credit_aircraft(p, outcome, kLosNm, RewardConfig{}, 0.95, 0.95);
    EXPECT_NEAR(flight[0].reward, r, kTol);
    EXPECT_NEAR(flight[0].advantage, r - 0.3, kTol);
    EXPECT_NEAR(flight[0].return_, r, kTol);
    EXPECT_TRUE(flight[0].done);
  }
}

// An intruder observed inside the LoS radius mid-flight (the aircraft went
// on) costs the full penalty for the decision before: r0 = -1 at 2.5 nm.
// gamma 0.9, lambda 1 (plain discounted returns since R = A + V):
// V0 = 0.2, V1 = 0.6. i=1 (exit, hold): r1 = 0, A1 = 0 - 0.6 = -0.6, R1 = 0.
// i=0: delta = -1 + 0.9*0.6 - 0.2 = -0.66; A0 = -0.66 + 0.9*1*(-0.6) = -1.2;
// R0 = -1.2 + 0.2 = -1 (= r0 + 0.9 R1).
TEST(Gae, ObservedLossOfSeparationMidFlightIsPenalised) {
  std::vector<Transition> flight{decision(Action::kHold, 0.2f, INFINITY), decision(Action::kHold, 0.6f, 2.5)};
  std::vector<Transition*> p = pointers(flight);
  credit_aircraft(p, FlightStatus::kExited, kLosNm, RewardConfig{}, 0.9, 1.0);
  EXPECT_NEAR(flight[0].reward, -1.0, kTol);
  EXPECT_NEAR(flight[1].reward, 0.0, kTol);
  EXPECT_NEAR(flight[1].advantage, -0.6, kTol);
  EXPECT_NEAR(flight[0].advantage, -1.2, kTol);
  EXPECT_NEAR(flight[0].return_, -1.0, kTol);
  EXPECT_NEAR(flight[1].return_, 0.0, kTol);
}

}  // namespace
}  // namespace atc::train
