#include "airspace_sim/reward/reward.h"

namespace atc {

double step_reward(const RewardConfig& config, bool lost_separation, double nearest_nm,
                   double los_nm, Action action) {
  double r = 0.0;
  if (lost_separation || nearest_nm < los_nm) {
    r = -config.los_penalty;
  } else if (nearest_nm < config.near_nm) {
    r = -config.alpha + config.delta_per_nm * nearest_nm;
  }
  if (action != Action::kHold) r -= config.speed_change_penalty;
  return r;
}

}  // namespace atc
