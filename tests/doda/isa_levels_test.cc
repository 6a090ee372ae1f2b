#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/dropout.h"
#include "doda/nn/model_file.h"
#include "doda/nn/network.h"
#include "doda/nn/register_file.h"
#include "doda/voting/state_augmentation.h"

namespace atc::nn {
namespace {

Observation observation(int intruders, std::uint64_t which) {
  Observation o;
  CounterRng rng(7, RngPurpose::kTraining, which);
  for (int f = 0; f < kOwnshipFeatures; ++f) o.ownship(f) = static_cast<float>(rng.uniform01());
  o.intruders.resize(kIntruderFeatures, intruders);
  for (Eigen::Index i = 0; i < o.intruders.size(); ++i) o.intruders.data()[i] = static_cast<float>(rng.uniform01());
  o.intruder_ids.resize(static_cast<std::size_t>(intruders));
  return o;
}

const Model& shipped_model() {
  static const Model m = load_model(default_model_path());
  return m;
}

// The execution kernel (Kernel::kFast: small_matmul's ISA-sized tiles)
// against the reference kernel (Eigen's GEMM everywhere, the training
// arithmetic) on the shipped model, on whatever level this build is. The
// tolerance, 1e-5 on a logit, a value (relative beyond 1) or a probability,
// is 30-40 times the largest difference seen (logit 2.3e-7, probability
// 3.6e-7 on v4; 2.3e-7 and 1.8e-7 on v3; 1.9e-7 and 1.2e-7 on baseline):
// the rounding of 256-term sums through five layers, not a wrong product.
TEST(IsaLevels, FastKernelMatchesTheReferenceKernelWithinTolerance) {
  for (int intruders : {0, 1, 5, 20}) {
    for (int states : {1, 5, 25}) {
      StateBatch<float> batch;
      for (int s = 0; s < states; ++s) batch.push_back(observation(intruders, static_cast<std::uint64_t>(s)));
      ForwardCache<float> fast, reference;
      reference.kernel = Kernel::kReference;
      forward(shipped_model().parameters, batch, nullptr, nullptr, fast);
      forward(shipped_model().parameters, batch, nullptr, nullptr, reference);
      const auto near = [](float a, float b, float tol) { return std::abs(a - b) <= tol * std::max(1.0f, std::abs(b)); };
      for (Eigen::Index j = 0; j < states; ++j) {
        for (int a = 0; a < kActions; ++a) {
          ASSERT_PRED3(near, fast.logits(a, j), reference.logits(a, j), 1e-5f)
              << "logit " << a << " of state " << j << ", " << intruders << " intruders, on " << isa::kLevel;
          ASSERT_NEAR(fast.probs(a, j), reference.probs(a, j), 1e-5f) << "state " << j << " on " << isa::kLevel;
        }
        ASSERT_PRED3(near, fast.value(0, j), reference.value(0, j), 1e-5f) << "value of state " << j;
      }
    }
  }
}

/// FNV-1a over the bits of every probability.
void hash_bits(std::uint64_t& h, const Matrix<float>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, m.data() + i, sizeof bits);
    for (int byte = 0; byte < 4; ++byte) {
      h ^= (bits >> (8 * byte)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  }
}

// On x86-64-v4 the shipped model's probabilities, plain and DA+DO (5
// disturbed states x 5 dropout passes, as DodaPolicy computes them), are
// the bits the committed results were made with: the hash was recorded
// with the kernel of before issue 17 (64-byte tiles) and must not change.
// Other levels round differently (see the test above); they skip.
TEST(IsaLevels, ShippedModelGivesTheCommittedBitsOnV4) {
  if (!isa::level_is(isa::kLevel, "x86-64-v4")) GTEST_SKIP() << "bits pinned on x86-64-v4; this build is " << isa::kLevel;
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (int intruders : {0, 1, 5, 20}) {
    for (int step = 0; step < 10; ++step) {
      const Observation obs = observation(intruders, 100 + static_cast<std::uint64_t>(step));
      StateBatch<float> plain;
      plain.push_back(obs);
      ForwardCache<float> cache;
      forward(shipped_model().parameters, plain, nullptr, nullptr, cache);
      hash_bits(h, cache.probs);

      CounterRng noise(1, RngPurpose::kDodaNoise, 3, static_cast<std::uint64_t>(step));
      StateBatch<float> disturbed;
      doda::make_disturbed_states(obs, 5, 0.1, noise, disturbed);
      encode(shipped_model().parameters, disturbed, cache);
      CounterRng masks(1, RngPurpose::kDodaDropout, 3, static_cast<std::uint64_t>(step));
      Matrix<float> mask1(kTrunk, 25), mask2(kTrunk, 25), probs;
      fill_dropout_mask(masks, 0.2, mask1);
      fill_dropout_mask(masks, 0.2, mask2);
      McScratch<float> scratch;
      monte_carlo_policy(shipped_model().parameters, cache.z0, 5, mask1, mask2, scratch, probs);
      hash_bits(h, probs);
    }
  }
  EXPECT_EQ(h, 0xda54193dd78157c5ull) << std::hex << "got 0x" << h;
}

}  // namespace
}  // namespace atc::nn
