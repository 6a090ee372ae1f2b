#include "doda/voting/state_augmentation.h"

#include <algorithm>

namespace atc::doda {

void make_disturbed_states(const Observation& obs, int copies, double amplitude, CounterRng& rng,
                           nn::StateBatch<float>& batch) {
  const int k = obs.intruder_count();
  batch.reshape_uniform(copies, k);
  for (int j = 0; j < copies; ++j) {
    batch.own.col(j) = obs.ownship;
    batch.intruders.middleCols(static_cast<Eigen::Index>(j) * k, k) = obs.intruders;
  }
  if (amplitude == 0.0) return;
  const auto disturb = [&](float* v, Eigen::Index n) {
    for (Eigen::Index i = 0; i < n; ++i) {
      v[i] = std::clamp(v[i] + static_cast<float>(rng.uniform(-amplitude, amplitude)), 0.0f, 1.0f);
    }
  };
  for (int j = 0; j < copies; ++j) {
    disturb(batch.own.col(j).data(), nn::kOwnIn);
    disturb(batch.intruders.data() + static_cast<Eigen::Index>(j) * k * nn::kIntruderIn,
            static_cast<Eigen::Index>(k) * nn::kIntruderIn);
  }
}

}  // namespace atc::doda
