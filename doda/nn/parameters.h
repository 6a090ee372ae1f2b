#pragma once
/// @file
/// The network's parameters as one flat vector (what Adam updates and model
/// files store) with a typed matrix view of each tensor.

#include <Eigen/Core>

#include "doda/nn/architecture.h"

namespace atc::nn {

template <typename S>
using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <typename S>
using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

template <typename S>
class Parameters {
 public:
  Parameters() : flat_(Vector<S>::Zero(static_cast<Eigen::Index>(kParameterCount))) {}

  Eigen::Map<Matrix<S>> operator[](Tensor t) {
    const TensorShape& s = kShapes[static_cast<std::size_t>(t)];
    return {flat_.data() + tensor_offset(t), s.rows, s.cols};
  }
  Eigen::Map<const Matrix<S>> operator[](Tensor t) const {
    const TensorShape& s = kShapes[static_cast<std::size_t>(t)];
    return {flat_.data() + tensor_offset(t), s.rows, s.cols};
  }

  Vector<S>& flat() { return flat_; }
  const Vector<S>& flat() const { return flat_; }

  template <typename T>
  Parameters<T> cast() const {
    Parameters<T> out;
    out.flat() = flat_.template cast<T>();
    return out;
  }

 private:
  Vector<S> flat_;
};

/// Glorot-uniform weights and zero biases (the Keras defaults of the
/// original), drawn from (seed, weight-init, tensor).
Parameters<float> glorot_init(unsigned long long seed);

}  // namespace atc::nn
