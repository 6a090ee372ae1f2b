#pragma once
/// @file
/// The shared reward of every agent (paper eq. R(s, a) = R(s) + R(a)):
/// -1 at a loss of separation; -alpha + delta * d for LoS radius <= d < near
/// (d, nm, to the nearest counted intruder); 0 beyond; minus psi for any
/// advisory other than hold.

#include "airspace_sim/traffic/action.h"

namespace atc {

struct RewardConfig {
  double los_penalty = 1.0;
  double alpha = 0.1;
  double delta_per_nm = 0.005;
  double near_nm = 10.0;
  double speed_change_penalty = 0.001;  // psi
};

/// Reward of one decision, judged at the next step. `nearest_nm` is the
/// distance to the nearest counted intruder then (infinity if none).
double step_reward(const RewardConfig& config, bool lost_separation, double nearest_nm,
                   double los_nm, Action action);

}  // namespace atc
