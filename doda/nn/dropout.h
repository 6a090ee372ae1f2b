#pragma once
/// @file
/// Inverted-dropout masks from the counter-based generator: each entry is 0
/// with probability p, else 1/(1-p), so the expected activation is unchanged
/// and no rescaling is needed with dropout off. Each 64-bit draw gives four
/// 16-bit uniforms; p is realised to within 2^-17.

#include <algorithm>
#include <cstring>
#include <vector>

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/parameters.h"

namespace atc::nn {

template <typename S>
void fill_dropout_mask(CounterRng& rng, double p, Matrix<S>& mask) {
  const auto threshold = static_cast<std::uint16_t>(std::min(65535.0, p * 65536.0 + 0.5));
  const S keep = static_cast<S>(1.0 / (1.0 - p));
  const auto n = static_cast<std::size_t>(mask.size());
  // Lane l of draw d is bits 16l..16l+15 of value d (little-endian order).
  std::vector<std::uint64_t> bits((n + 3) / 4);
  rng.fill(bits.data(), bits.size());
  std::vector<std::uint16_t> lanes(bits.size() * 4);
  std::memcpy(lanes.data(), bits.data(), lanes.size() * sizeof(std::uint16_t));
  S* out = mask.data();
  for (std::size_t i = 0; i < n; ++i) out[i] = lanes[i] < threshold ? S(0) : keep;
}

}  // namespace atc::nn
