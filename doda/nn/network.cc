#include "doda/nn/network.h"

#include <cmath>
#include <type_traits>

#include "doda/nn/small_matmul.h"

namespace atc::nn {
namespace {

/// Up to this many columns (a DODA decision has at most m*n = 25 with the
/// defaults; larger settings still fit) the no-packing kernel beats Eigen's GEMM.
constexpr Eigen::Index kSmallBatch = 64;

/// max(v, leak * v) is v > 0 ? v : leak * v bit for bit for 0 < leak < 1
/// (the product never rounds past v, and -0 and NaN map alike), but
/// vectorises without AVX-512's masks: the branch was a scalar loop with
/// unpredictable jumps on v3 and below.
template <typename S>
void leaky_relu(const Matrix<S>& a, Matrix<S>& h) {
  static_assert(kLeak > 0.0 && kLeak < 1.0);
  h = a.cwiseMax(a * static_cast<S>(kLeak));
}

/// g := g .* lrelu'(a)
template <typename S>
void leaky_relu_backward(const Matrix<S>& a, Matrix<S>& g) {
  const S leak = static_cast<S>(kLeak);
  g = g.binaryExpr(a, [leak](S gv, S av) { return av > S(0) ? gv : leak * gv; });
}

/// out = W x + b (b broadcast over columns). Narrow float products with
/// 16-aligned row counts take the no-packing kernel (small_matmul.h).
template <typename S, typename W, typename B, typename X>
void dense(const W& w, const B& b, const X& x, Matrix<S>& out, Kernel kernel = Kernel::kFast) {
  if constexpr (std::is_same_v<S, float>) {
    if (kernel == Kernel::kFast && w.rows() % 16 == 0 && x.cols() <= kSmallBatch) {
      const Matrix<S>& xm = x;  // contiguous column-major
      out.resize(w.rows(), xm.cols());
      small_matmul(w.data(), static_cast<int>(w.rows()), static_cast<int>(w.cols()), xm.data(),
                   static_cast<int>(xm.cols()), out.data());
      out.colwise() += b.col(0);
      return;
    }
  }
  out.noalias() = w * x;
  out.colwise() += b.col(0);
}

}  // namespace

template <typename S>
void softmax_columns(const Matrix<S>& logits, Matrix<S>& probs) {
  probs.resize(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const S m = logits.col(j).maxCoeff();
    probs.col(j) = (logits.col(j).array() - m).exp().matrix();
    probs.col(j) /= probs.col(j).sum();
  }
}

template <typename S>
void encode(const Parameters<S>& p, const StateBatch<S>& batch, ForwardCache<S>& c) {
  const Eigen::Index bsz = batch.own.cols();
  dense(p[Tensor::kOwnW], p[Tensor::kOwnB], batch.own, c.own_pre, c.kernel);
  leaky_relu(c.own_pre, c.own_act);
  dense(p[Tensor::kIntruderW], p[Tensor::kIntruderB], batch.intruders, c.int_pre, c.kernel);
  leaky_relu(c.int_pre, c.int_act);
  // score_i = (W_a h_i) . s = h_i . (W_a^T s): one matrix-vector product per state.
  c.query.noalias() = p[Tensor::kAttentionW].transpose() * c.own_act;
  c.alpha.resize(batch.intruders.cols());
  c.context.resize(kEmbed, bsz);
  for (Eigen::Index b = 0; b < bsz; ++b) {
    const int off = batch.offsets[static_cast<std::size_t>(b)];
    const int k = batch.intruder_count(static_cast<int>(b));
    if (k == 0) {  // no intruders: nothing to attend to
      c.context.col(b).setZero();
      continue;
    }
    const auto hb = c.int_act.middleCols(off, k);
    auto alpha = c.alpha.segment(off, k);
    alpha.noalias() = hb.transpose() * c.query.col(b);
    alpha = (alpha.array() - alpha.maxCoeff()).exp().matrix();
    alpha /= alpha.sum();
    c.context.col(b).noalias() = hb * alpha;
  }
  c.context_pre.noalias() = p[Tensor::kContextW] * c.context;
  c.context_act = c.context_pre.array().tanh().matrix();
  c.z0.resize(2 * kEmbed, bsz);
  c.z0.topRows(kEmbed) = c.own_act;
  c.z0.bottomRows(kEmbed) = c.context_act;
}

template <typename S>
void trunk_and_heads(const Parameters<S>& p, const std::type_identity_t<Matrix<S>>* mask1,
                     const std::type_identity_t<Matrix<S>>* mask2, ForwardCache<S>& c) {
  dense(p[Tensor::kTrunk1W], p[Tensor::kTrunk1B], c.z0, c.a1, c.kernel);
  leaky_relu(c.a1, c.h1);
  if (mask1) {
    c.mask1 = *mask1;
    c.d1 = c.h1.cwiseProduct(*mask1);
  } else {
    c.mask1.resize(0, 0);
    c.d1 = c.h1;
  }
  dense(p[Tensor::kTrunk2W], p[Tensor::kTrunk2B], c.d1, c.a2, c.kernel);
  leaky_relu(c.a2, c.h2);
  if (mask2) {
    c.mask2 = *mask2;
    c.d2 = c.h2.cwiseProduct(*mask2);
  } else {
    c.mask2.resize(0, 0);
    c.d2 = c.h2;
  }
  dense(p[Tensor::kPolicyW], p[Tensor::kPolicyB], c.d2, c.logits, c.kernel);
  softmax_columns(c.logits, c.probs);
  dense(p[Tensor::kValueW], p[Tensor::kValueB], c.d2, c.value, c.kernel);
}

template <typename S>
void backward(const Parameters<S>& p, const StateBatch<S>& batch, const ForwardCache<S>& c,
              const Matrix<S>& grad_logits, const Matrix<S>& grad_value, Parameters<S>& g) {
  // Heads.
  g[Tensor::kPolicyW].noalias() += grad_logits * c.d2.transpose();
  g[Tensor::kPolicyB] += grad_logits.rowwise().sum();
  g[Tensor::kValueW].noalias() += grad_value * c.d2.transpose();
  g[Tensor::kValueB] += grad_value.rowwise().sum();
  Matrix<S> gd = p[Tensor::kPolicyW].transpose() * grad_logits;
  gd.noalias() += p[Tensor::kValueW].transpose() * grad_value;

  // Trunk layer 2.
  if (c.mask2.size() > 0) gd = gd.cwiseProduct(c.mask2);
  leaky_relu_backward(c.a2, gd);
  g[Tensor::kTrunk2W].noalias() += gd * c.d1.transpose();
  g[Tensor::kTrunk2B] += gd.rowwise().sum();
  Matrix<S> g1 = p[Tensor::kTrunk2W].transpose() * gd;

  // Trunk layer 1.
  if (c.mask1.size() > 0) g1 = g1.cwiseProduct(c.mask1);
  leaky_relu_backward(c.a1, g1);
  g[Tensor::kTrunk1W].noalias() += g1 * c.z0.transpose();
  g[Tensor::kTrunk1B] += g1.rowwise().sum();
  const Matrix<S> gz0 = p[Tensor::kTrunk1W].transpose() * g1;

  // Context: t = tanh(W_c c).
  Matrix<S> gs = gz0.topRows(kEmbed);
  Matrix<S> gt = gz0.bottomRows(kEmbed).cwiseProduct(
      (Matrix<S>::Ones(kEmbed, c.context_act.cols()) - c.context_act.cwiseProduct(c.context_act)));
  g[Tensor::kContextW].noalias() += gt * c.context.transpose();
  const Matrix<S> gc = p[Tensor::kContextW].transpose() * gt;

  // Attention: c = H alpha, alpha = softmax(H^T q), q = W_a^T s.
  Matrix<S> gh = Matrix<S>::Zero(kEmbed, c.int_act.cols());
  Matrix<S> gq = Matrix<S>::Zero(kEmbed, c.query.cols());
  for (Eigen::Index b = 0; b < c.query.cols(); ++b) {
    const int off = batch.offsets[static_cast<std::size_t>(b)];
    const int k = batch.intruder_count(static_cast<int>(b));
    if (k == 0) continue;
    const auto hb = c.int_act.middleCols(off, k);
    const auto alpha = c.alpha.segment(off, k);
    const Vector<S> galpha = hb.transpose() * gc.col(b);
    const Vector<S> gscore = alpha.cwiseProduct((galpha.array() - alpha.dot(galpha)).matrix());
    gh.middleCols(off, k).noalias() += gc.col(b) * alpha.transpose();
    gh.middleCols(off, k).noalias() += c.query.col(b) * gscore.transpose();
    gq.col(b).noalias() = hb * gscore;
  }
  g[Tensor::kAttentionW].noalias() += c.own_act * gq.transpose();
  gs.noalias() += p[Tensor::kAttentionW] * gq;

  // Encoders.
  leaky_relu_backward(c.int_pre, gh);
  g[Tensor::kIntruderW].noalias() += gh * batch.intruders.transpose();
  g[Tensor::kIntruderB] += gh.rowwise().sum();
  leaky_relu_backward(c.own_pre, gs);
  g[Tensor::kOwnW].noalias() += gs * batch.own.transpose();
  g[Tensor::kOwnB] += gs.rowwise().sum();
}

template <typename S>
void monte_carlo_policy(const Parameters<S>& p, const Matrix<S>& z0, int passes, const Matrix<S>& mask1,
                        const Matrix<S>& mask2, McScratch<S>& s, Matrix<S>& probs) {
  const Eigen::Index states = z0.cols();
  dense(p[Tensor::kTrunk1W], p[Tensor::kTrunk1B], z0, s.a1);
  leaky_relu(s.a1, s.h1);
  s.d1.resize(kTrunk, states * passes);
  for (Eigen::Index j = 0; j < states; ++j) {
    for (int i = 0; i < passes; ++i) {
      const Eigen::Index col = j * passes + i;
      s.d1.col(col) = s.h1.col(j).cwiseProduct(mask1.col(col));
    }
  }
  dense(p[Tensor::kTrunk2W], p[Tensor::kTrunk2B], s.d1, s.a2);
  leaky_relu(s.a2, s.d2);
  s.d2 = s.d2.cwiseProduct(mask2);
  dense(p[Tensor::kPolicyW], p[Tensor::kPolicyB], s.d2, s.logits);
  softmax_columns(s.logits, probs);
}

#define ATC_NN_INSTANTIATE(S)                                                                                \
  template void softmax_columns<S>(const Matrix<S>&, Matrix<S>&);                                          \
  template void encode<S>(const Parameters<S>&, const StateBatch<S>&, ForwardCache<S>&);                   \
  template void trunk_and_heads<S>(const Parameters<S>&, const Matrix<S>*, const Matrix<S>*, ForwardCache<S>&); \
  template void backward<S>(const Parameters<S>&, const StateBatch<S>&, const ForwardCache<S>&,              \
                            const Matrix<S>&, const Matrix<S>&, Parameters<S>&);                             \
  template void monte_carlo_policy<S>(const Parameters<S>&, const Matrix<S>&, int, const Matrix<S>&,         \
                                      const Matrix<S>&, McScratch<S>&, Matrix<S>&);
ATC_NN_INSTANTIATE(float)
ATC_NN_INSTANTIATE(double)
#undef ATC_NN_INSTANTIATE

}  // namespace atc::nn
