#pragma once
/// @file
/// Inverted-dropout masks from the counter-based generator: each entry is 0
/// with probability p, else 1/(1-p), so the expected activation is unchanged
/// and no rescaling is needed with dropout off. Each 64-bit draw gives four
/// 16-bit uniforms; p is realised to within 2^-17.

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/parameters.h"

namespace atc::nn {

template <typename S>
void fill_dropout_mask(CounterRng& rng, double p, Matrix<S>& mask) {
  const auto threshold = static_cast<std::uint32_t>(p * 65536.0 + 0.5);
  const S keep = static_cast<S>(1.0 / (1.0 - p));
  S* out = mask.data();
  const Eigen::Index n = mask.size();
  Eigen::Index i = 0;
  while (i < n) {
    std::uint64_t bits = rng.next_u64();
    for (int lane = 0; lane < 4 && i < n; ++lane, ++i) {
      out[i] = (bits & 0xFFFFu) < threshold ? S(0) : keep;
      bits >>= 16;
    }
  }
}

}  // namespace atc::nn
