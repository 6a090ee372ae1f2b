#pragma once
/// @file
/// Adam (Kingma & Ba) over a flat parameter vector.

#include <cmath>
#include <utility>

#include "doda/nn/parameters.h"

namespace atc::train {

struct AdamConfig {
  double learning_rate = 1e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-7;  // the Keras default of the original
};

/// What Adam accumulates: first and second moment estimates and the step.
struct AdamState {
  nn::Vector<float> m, v;
  long t = 0;
};

class Adam final {
 public:
  Adam(Eigen::Index size, AdamConfig config)
      : config_(config), m_(nn::Vector<float>::Zero(size)), v_(nn::Vector<float>::Zero(size)) {}
  /// Continues from a saved state (a resumed training run).
  Adam(AdamConfig config, AdamState state)
      : config_(config), m_(std::move(state.m)), v_(std::move(state.v)), t_(state.t) {}

  /// params -= lr * m_hat / (sqrt(v_hat) + eps)
  void step(nn::Vector<float>& params, const nn::Vector<float>& grad) {
    ++t_;
    const float b1 = static_cast<float>(config_.beta1), b2 = static_cast<float>(config_.beta2);
    m_ = b1 * m_ + (1.0f - b1) * grad;
    v_ = b2 * v_ + (1.0f - b2) * grad.cwiseProduct(grad);
    const double c1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
    const double c2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
    const float lr = static_cast<float>(config_.learning_rate * std::sqrt(c2) / c1);
    const float eps = static_cast<float>(config_.epsilon * std::sqrt(c2));
    params.array() -= lr * m_.array() / (v_.array().sqrt() + eps);
  }

  long steps() const { return t_; }
  AdamState state() const { return {m_, v_, t_}; }
  /// Changes the step size (annealing); the moment estimates are kept.
  void set_learning_rate(double lr) { config_.learning_rate = lr; }

 private:
  AdamConfig config_;
  nn::Vector<float> m_, v_;
  long t_ = 0;
};

}  // namespace atc::train
