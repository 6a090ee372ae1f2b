#pragma once
/// @file
/// A batch of normalised states for the network: ownship features one column
/// per state, intruder features of all states packed column-wise.

#include <vector>

#include "airspace_sim/observation/observation.h"
#include "doda/nn/parameters.h"

namespace atc::nn {

template <typename S>
struct StateBatch {
  Matrix<S> own{kOwnIn, 0};             // 5 x B
  Matrix<S> intruders{kIntruderIn, 0};  // 7 x N, N = total intruders
  std::vector<int> offsets{0};          // B + 1; state b owns columns [offsets[b], offsets[b+1])

  int size() const { return static_cast<int>(own.cols()); }
  int intruder_count(int b) const { return offsets[static_cast<std::size_t>(b) + 1] - offsets[static_cast<std::size_t>(b)]; }

  void clear() {
    own.resize(kOwnIn, 0);
    intruders.resize(kIntruderIn, 0);
    offsets.assign(1, 0);
  }

  /// Appends one observation.
  void push_back(const Observation& obs) {
    const Eigen::Index b = own.cols(), n = intruders.cols(), k = obs.intruders.cols();
    own.conservativeResize(Eigen::NoChange, b + 1);
    own.col(b) = obs.ownship.template cast<S>();
    intruders.conservativeResize(Eigen::NoChange, n + k);
    intruders.middleCols(n, k) = obs.intruders.template cast<S>();
    offsets.push_back(static_cast<int>(n + k));
  }

  /// Makes a batch of `copies` states with `k` intruders each, uninitialised.
  void reshape_uniform(int copies, int k) {
    own.resize(kOwnIn, copies);
    intruders.resize(kIntruderIn, static_cast<Eigen::Index>(copies) * k);
    offsets.resize(static_cast<std::size_t>(copies) + 1);
    for (int b = 0; b <= copies; ++b) offsets[static_cast<std::size_t>(b)] = b * k;
  }
};

}  // namespace atc::nn
