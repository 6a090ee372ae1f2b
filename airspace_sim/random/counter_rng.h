#pragma once
/// @file
/// Counter-based random numbers. Every random draw in the project is a pure
/// function of (seed, purpose, a, b, i): value i of the stream keyed by
/// (seed, purpose, a, b), typically a = aircraft and b = step. No draw
/// depends on call order, thread or process, so a distributed run and an
/// in-process run of one seed draw the same numbers.
///
/// The generator is SplitMix64 (Steele, Lea, Flood 2014) started at a key
/// hashed from the tuple: output i = mix(key + (i + 1) * golden).

#include <cmath>
#include <cstdint>

namespace atc {

/// What a stream is for. Part of every key, so streams of different purposes
/// never coincide even for equal (seed, a, b).
enum class RngPurpose : std::uint32_t {
  kSpawnSchedule = 1,
  kRandomPolicy = 2,
  kPolicySample = 3,
  kDodaNoise = 4,
  kDodaDropout = 5,
  kDodaDraw = 6,
  kSurveillance = 7,
  kTraining = 8,
  kWeightInit = 9,
  kSeedDerivation = 10,
  kProceduralSector = 11,
};

class CounterRng final {
 public:
  CounterRng(std::uint64_t seed, RngPurpose purpose, std::uint64_t a, std::uint64_t b = 0)
      : key_(derive_key(seed, purpose, a, b)) {}

  /// The next 64 random bits of the stream.
  std::uint64_t next_u64() { return at(counter_++); }

  /// Value i of the stream, without moving it.
  std::uint64_t at(std::uint64_t i) const { return mix(key_ + (i + 1) * kGolden); }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  /// Standard normal (Box-Muller; two draws per call, the second discarded
  /// so that the i-th normal depends only on the stream position).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /// The next `n` values into `out` (the same values as n calls of
  /// next_u64(); written as one loop so the compiler can vectorise it).
  void fill(std::uint64_t* out, std::size_t n) {
    const std::uint64_t base = key_ + (counter_ + 1) * kGolden;
    for (std::size_t k = 0; k < n; ++k) out[k] = mix(base + k * kGolden);
    counter_ += n;
  }

  /// Draws taken so far.
  std::uint64_t position() const { return counter_; }

  /// A 64-bit seed derived from a tuple, for seeding sub-streams.
  static std::uint64_t derive_key(std::uint64_t seed, RngPurpose purpose, std::uint64_t a,
                                  std::uint64_t b) {
    std::uint64_t h = mix(seed + kGolden);
    h = mix(h ^ (static_cast<std::uint64_t>(purpose) * 0xD6E8FEB86659FD93ULL));
    h = mix(h ^ (a + 0x632BE59BD9B4E019ULL));
    h = mix(h ^ (b + 0x85157AF5ULL * 0x9E3779B1ULL));
    return h;
  }

 private:
  static constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace atc
