#pragma once
/// @file
/// The PPO update (Schulman et al. 2017) of the shared D2MAV-A policy:
/// clipped surrogate, entropy bonus and Huber value loss on pooled
/// transitions, minibatch Adam for several epochs. Dropout is on during the
/// update (the network is trained with it, as MC-dropout requires) and off
/// in rollouts. Gradients of a minibatch are split over threads in fixed
/// contiguous chunks and summed in order, so a seed and a thread count
/// always give the same weights.

#include <cstdint>
#include <span>

#include "doda/nn/parameters.h"
#include "doda/train/adam.h"
#include "doda/train/rollout.h"

namespace atc::train {

struct PpoConfig {
  AdamConfig adam;
  double clip = 0.2;
  double entropy_coef = 0.01;  // the original's 1e-4 let the policy collapse early (doda/README.md)
  double value_coef = 0.01;
  double huber_delta = 1.0;
  int minibatch = 512;
  int epochs = 8;
  double gamma = 0.95;
  double lambda = 0.95;
  double max_grad_norm = 0.5;  // global-norm clipping; 0 = off
  double dropout_p = 0.2;
  bool normalize_advantages = true;
};

struct UpdateStats {
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double approx_kl = 0.0;      // mean (old log-prob - new log-prob)
  double clip_fraction = 0.0;  // share of samples whose ratio was clipped
  double grad_norm = 0.0;      // mean before clipping
  long samples = 0;
};

/// Loss terms and d(loss)/d(logits), d(loss)/d(value) of one chunk, each
/// sample weighted 1/`total` (the minibatch size). Exposed for gradient tests.
UpdateStats ppo_loss_gradients(const PpoConfig& config, std::span<const Transition* const> chunk,
                               const nn::Matrix<float>& logits, const nn::Matrix<float>& values, double total,
                               nn::Matrix<float>& grad_logits, nn::Matrix<float>& grad_values);

/// One PPO update over `transitions` (advantages already computed).
UpdateStats ppo_update(const PpoConfig& config, std::span<Transition> transitions, nn::Parameters<float>& params,
                       Adam& adam, std::uint64_t seed, long update_index, int threads);

}  // namespace atc::train
