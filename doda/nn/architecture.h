#pragma once
/// @file
/// The D2MAV-A actor-critic (Brittain & Wei) as used by the DODA paper:
///
///   ownship x_o (5)   -> Dense(128) + LeakyReLU(0.2)            = s
///   intruder x_i (7)  -> Dense(128) + LeakyReLU(0.2), shared    = h_i
///   attention         score_i = (W_a h_i) . s (no bias), softmax over the
///                     real intruders (padding masked), c = sum alpha_i h_i,
///                     then Dense(128, no bias, tanh)             = t
///   trunk             [s; t] (256) -> Dense(256) + LeakyReLU(0.2) + dropout
///                                  -> Dense(256) + LeakyReLU(0.2) + dropout
///   heads             Dense(3) softmax policy (slow down, hold, speed up),
///                     Dense(1) value
///
/// Dropout (p = 0.2, inverted: kept units scaled by 1/(1-p)) sits only on the
/// two trunk layers, so encoders and attention never need recomputing for
/// another dropout mask. With no intruders the context is zero.

#include <array>
#include <cstddef>
#include <string>

namespace atc::nn {

inline constexpr int kOwnIn = 5;
inline constexpr int kIntruderIn = 7;
inline constexpr int kEmbed = 128;
inline constexpr int kTrunk = 256;
inline constexpr int kActions = 3;
inline constexpr double kLeak = 0.2;
inline constexpr double kDefaultDropout = 0.2;

/// The parameter tensors in their order in the flat parameter vector.
enum class Tensor : int {
  kOwnW, kOwnB,          // 128x5, 128
  kIntruderW, kIntruderB,  // 128x7, 128
  kAttentionW,           // 128x128
  kContextW,             // 128x128
  kTrunk1W, kTrunk1B,    // 256x256, 256
  kTrunk2W, kTrunk2B,    // 256x256, 256
  kPolicyW, kPolicyB,    // 3x256, 3
  kValueW, kValueB,      // 1x256, 1
  kCount
};

struct TensorShape {
  const char* name;
  int rows;
  int cols;
};

inline constexpr std::array<TensorShape, static_cast<std::size_t>(Tensor::kCount)> kShapes{{
    {"own.W", kEmbed, kOwnIn},        {"own.b", kEmbed, 1},
    {"intruder.W", kEmbed, kIntruderIn}, {"intruder.b", kEmbed, 1},
    {"attention.W", kEmbed, kEmbed},  {"context.W", kEmbed, kEmbed},
    {"trunk1.W", kTrunk, 2 * kEmbed}, {"trunk1.b", kTrunk, 1},
    {"trunk2.W", kTrunk, kTrunk},     {"trunk2.b", kTrunk, 1},
    {"policy.W", kActions, kTrunk},   {"policy.b", kActions, 1},
    {"value.W", 1, kTrunk},           {"value.b", 1, 1},
}};

constexpr std::size_t tensor_size(Tensor t) {
  const TensorShape& s = kShapes[static_cast<std::size_t>(t)];
  return static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.cols);
}

constexpr std::size_t tensor_offset(Tensor t) {
  std::size_t off = 0;
  for (int i = 0; i < static_cast<int>(t); ++i) off += tensor_size(static_cast<Tensor>(i));
  return off;
}

/// 167,172 parameters.
inline constexpr std::size_t kParameterCount = tensor_offset(Tensor::kCount);

/// One line naming the architecture, stored in model files.
inline std::string architecture_name() {
  return "d2mav-a own5-int7-embed128-attn128-trunk2x256-dropout-policy3-value1";
}

}  // namespace atc::nn
