#include <cmath>

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/parameters.h"

namespace atc::nn {

Parameters<float> glorot_init(unsigned long long seed) {
  Parameters<float> p;
  for (int t = 0; t < static_cast<int>(Tensor::kCount); ++t) {
    const TensorShape& s = kShapes[static_cast<std::size_t>(t)];
    auto w = p[static_cast<Tensor>(t)];
    if (s.cols == 1) {  // biases start at zero
      w.setZero();
      continue;
    }
    const double limit = std::sqrt(6.0 / (s.rows + s.cols));
    CounterRng rng(seed, RngPurpose::kWeightInit, static_cast<std::uint64_t>(t));
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = static_cast<float>(rng.uniform(-limit, limit));
  }
  return p;
}

}  // namespace atc::nn
