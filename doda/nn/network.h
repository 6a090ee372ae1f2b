#pragma once
/// @file
/// Forward and reverse passes of the D2MAV-A network (architecture.h) over
/// batches, templated on the scalar: float for training and execution,
/// double for the finite-difference gradient checks. Backpropagation is
/// derived by hand layer by layer; tests check every tensor against finite
/// differences.
///
/// Dropout masks are inputs (entries 0 or 1/(1-p)), so the caller decides
/// where the randomness comes from; a null mask means dropout off.

#include <type_traits>

#include "doda/nn/parameters.h"
#include "doda/nn/state_batch.h"

namespace atc::nn {

/// The products of a forward pass. kFast takes the no-packing kernel for
/// narrow float products (small_matmul.h); kReference is Eigen's GEMM
/// everywhere, the arithmetic the shipped model was trained with: training
/// rollouts keep it, so retraining reproduces that model bit for bit.
enum class Kernel { kFast, kReference };

/// Intermediates of a forward pass, kept for the reverse pass. Storage is
/// reused between calls of equal sizes.
template <typename S>
struct ForwardCache {
  Kernel kernel = Kernel::kFast;    // how this cache's passes compute (set once)
  Matrix<S> own_pre, own_act;       // 128 x B
  Matrix<S> int_pre, int_act;       // 128 x N
  Matrix<S> query;                  // W_a^T s: 128 x B (score_i = h_i . query)
  Vector<S> alpha;                  // N attention weights
  Matrix<S> context;                // 128 x B, sum alpha_i h_i
  Matrix<S> context_pre, context_act;  // 128 x B, tanh(W_c context)
  Matrix<S> z0;                     // 256 x B trunk input
  Matrix<S> a1, h1, d1;             // 256 x B: pre-activation, activation, after dropout
  Matrix<S> a2, h2, d2;
  Matrix<S> mask1, mask2;           // empty when dropout is off
  Matrix<S> logits, probs;          // 3 x B
  Matrix<S> value;                  // 1 x B
};

/// Encoders and attention: fills the cache up to z0.
template <typename S>
void encode(const Parameters<S>& p, const StateBatch<S>& batch, ForwardCache<S>& c);

/// Trunk and both heads from c.z0. `mask1`, `mask2` (256 x B) or null.
/// (Masks are not deduced, so a null literal works.)
template <typename S>
void trunk_and_heads(const Parameters<S>& p, const std::type_identity_t<Matrix<S>>* mask1,
                     const std::type_identity_t<Matrix<S>>* mask2, ForwardCache<S>& c);

/// The whole forward pass.
template <typename S>
void forward(const Parameters<S>& p, const StateBatch<S>& batch, const std::type_identity_t<Matrix<S>>* mask1,
             const std::type_identity_t<Matrix<S>>* mask2, ForwardCache<S>& c) {
  encode(p, batch, c);
  trunk_and_heads(p, mask1, mask2, c);
}

/// Reverse pass: adds d(loss)/d(parameters) to `grads`, given d(loss)/d(logits)
/// (3 x B) and d(loss)/d(value) (1 x B) for the forward pass in `c`.
template <typename S>
void backward(const Parameters<S>& p, const StateBatch<S>& batch, const ForwardCache<S>& c,
              const Matrix<S>& grad_logits, const Matrix<S>& grad_value, Parameters<S>& grads);

/// Scratch of monte_carlo_policy().
template <typename S>
struct McScratch {
  Matrix<S> a1, h1, d1, a2, d2, logits;
};

/// MC-dropout policies: for each of the B states encoded in c.z0, `passes`
/// dropout passes. Layer 1's activation is computed once per state (dropout
/// follows it), then masked per pass. `mask1`, `mask2` are 256 x (B*passes),
/// column j*passes+i for pass i of state j; `probs` gets 3 x (B*passes).
template <typename S>
void monte_carlo_policy(const Parameters<S>& p, const Matrix<S>& z0, int passes, const Matrix<S>& mask1,
                        const Matrix<S>& mask2, McScratch<S>& scratch, Matrix<S>& probs);

/// Column-wise softmax, numerically stable.
template <typename S>
void softmax_columns(const Matrix<S>& logits, Matrix<S>& probs);

}  // namespace atc::nn
