// Every parameter tensor's gradient from the hand-derived reverse pass
// against central finite differences, in double precision, through the
// whole network with attention masking (states with 0, 1, 3 and 5
// intruders) and dropout masks on; and the PPO loss gradient.
#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/dropout.h"
#include "doda/nn/network.h"
#include "doda/train/ppo.h"

namespace atc::nn {
namespace {

struct Problem {
  Parameters<double> params;
  StateBatch<double> batch;
  Matrix<double> mask1, mask2, w_logits, w_value;  // loss = sum(w_logits .* logits) + sum(w_value .* value)
};

Problem make_problem() {
  Problem p;
  p.params = glorot_init(3).cast<double>();
  CounterRng rng(11, RngPurpose::kTraining, 1);
  for (Eigen::Index i = 0; i < p.params.flat().size(); ++i) p.params.flat()(i) += 0.05 * (rng.uniform01() - 0.5);
  for (int k : {0, 1, 3, 5}) {
    Observation o;
    for (int f = 0; f < kOwnIn; ++f) o.ownship(f) = static_cast<float>(rng.uniform01());
    o.intruders.resize(kIntruderIn, k);
    for (Eigen::Index f = 0; f < o.intruders.size(); ++f) o.intruders.data()[f] = static_cast<float>(rng.uniform01());
    p.batch.push_back(o);
  }
  const Eigen::Index b = p.batch.size();
  p.mask1.resize(kTrunk, b);
  p.mask2.resize(kTrunk, b);
  fill_dropout_mask(rng, 0.2, p.mask1);
  fill_dropout_mask(rng, 0.2, p.mask2);
  p.w_logits.resize(kActions, b);
  p.w_value.resize(1, b);
  for (Eigen::Index i = 0; i < p.w_logits.size(); ++i) p.w_logits.data()[i] = rng.uniform(-1, 1);
  for (Eigen::Index i = 0; i < p.w_value.size(); ++i) p.w_value.data()[i] = rng.uniform(-1, 1);
  return p;
}

double loss(const Problem& pr, const Parameters<double>& params) {
  ForwardCache<double> c;
  forward(params, pr.batch, &pr.mask1, &pr.mask2, c);
  return pr.w_logits.cwiseProduct(c.logits).sum() + pr.w_value.cwiseProduct(c.value).sum();
}

class GradientCheck : public ::testing::TestWithParam<int> {};

TEST_P(GradientCheck, TensorMatchesFiniteDifferences) {
  const auto tensor = static_cast<Tensor>(GetParam());
  const Problem pr = make_problem();
  ForwardCache<double> c;
  forward(pr.params, pr.batch, &pr.mask1, &pr.mask2, c);
  Parameters<double> grads;
  backward(pr.params, pr.batch, c, pr.w_logits, pr.w_value, grads);

  const std::size_t off = tensor_offset(tensor), size = tensor_size(tensor);
  // Up to 40 entries of each tensor, spread over it.
  const std::size_t stride = std::max<std::size_t>(1, size / 40);
  Parameters<double> probe = pr.params;
  double max_rel = 0.0;
  int compared = 0;
  for (std::size_t i = off; i < off + size; i += stride) {
    const double h = 1e-6;
    const double saved = probe.flat()(static_cast<Eigen::Index>(i));
    probe.flat()(static_cast<Eigen::Index>(i)) = saved + h;
    const double up = loss(pr, probe);
    probe.flat()(static_cast<Eigen::Index>(i)) = saved - h;
    const double down = loss(pr, probe);
    probe.flat()(static_cast<Eigen::Index>(i)) = saved;
    const double numeric = (up - down) / (2 * h);
    const double analytic = grads.flat()(static_cast<Eigen::Index>(i));
    // Relative agreement, with an absolute floor for entries near zero where
    // the finite difference itself is only good to ~1e-10.
    const double err = std::abs(numeric - analytic);
    max_rel = std::max(max_rel, err / std::max(1e-12, std::abs(numeric)));
    EXPECT_LT(err, 1e-5 * std::max(std::abs(numeric), std::abs(analytic)) + 1e-9) << kShapes[static_cast<std::size_t>(tensor)].name << "[" << i - off << "] numeric " << numeric
                         << " analytic " << analytic;
    ++compared;
  }
  EXPECT_GT(compared, 0);
  // The tensor must matter to the loss, or the check proves nothing.
  EXPECT_GT(grads.flat().segment(static_cast<Eigen::Index>(off), static_cast<Eigen::Index>(size)).norm(), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(AllTensors, GradientCheck, ::testing::Range(0, static_cast<int>(Tensor::kCount)),
                         [](const auto& param_info) {
                           std::string n = kShapes[static_cast<std::size_t>(param_info.param)].name;
                           for (char& ch : n) ch = ch == '.' ? '_' : ch;
                           return n;
                         });

TEST(GradientCheck, PaddingDoesNotLeakIntoTheContext) {
  // A state with no intruders gives the same output whatever else is in the batch.
  const Problem pr = make_problem();
  ForwardCache<double> all, alone;
  forward(pr.params, pr.batch, nullptr, nullptr, all);
  StateBatch<double> single;
  single.reshape_uniform(1, 0);
  single.own = pr.batch.own.leftCols(1);
  forward(pr.params, single, nullptr, nullptr, alone);
  EXPECT_NEAR((all.logits.col(0) - alone.logits.col(0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(all.context.col(0).isZero());
}

TEST(PpoLossGradient, MatchesFiniteDifferencesOfTheLoss) {
  train::PpoConfig cfg;
  cfg.entropy_coef = 0.05;  // make every term visible
  cfg.value_coef = 0.5;
  CounterRng rng(5, RngPurpose::kTraining, 2);
  std::vector<train::Transition> ts(6);
  Matrix<float> logits(kActions, 6), values(1, 6);
  for (int j = 0; j < 6; ++j) {
    ts[j].action = action_at(j % 3);
    ts[j].log_prob = static_cast<float>(std::log(0.2 + 0.1 * j));
    ts[j].advantage = static_cast<float>(rng.uniform(-2, 2));
    ts[j].return_ = static_cast<float>(rng.uniform(-1.5, 0.5));
    for (int k = 0; k < 3; ++k) logits(k, j) = static_cast<float>(rng.uniform(-1, 1));
    values(0, j) = static_cast<float>(rng.uniform(-2, 1));
  }
  values(0, 0) = ts[0].return_ + 3.0f;  // in Huber's linear part
  std::vector<const train::Transition*> chunk;
  for (const auto& t : ts) chunk.push_back(&t);
  const auto total_loss = [&](const Matrix<float>& l, const Matrix<float>& v) {
    Matrix<float> gl, gv;
    const train::UpdateStats s = train::ppo_loss_gradients(cfg, chunk, l, v, 6.0, gl, gv);
    return (s.policy_loss - cfg.entropy_coef * s.entropy + cfg.value_coef * s.value_loss) / 6.0;
  };
  Matrix<float> gl, gv;
  train::ppo_loss_gradients(cfg, chunk, logits, values, 6.0, gl, gv);
  const float h = 1e-3f;
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 3; ++k) {
      Matrix<float> up = logits, down = logits;
      up(k, j) += h;
      down(k, j) -= h;
      const double numeric = (total_loss(up, values) - total_loss(down, values)) / (2 * h);
      EXPECT_NEAR(gl(k, j), numeric, 2e-4 + 1e-3 * std::abs(numeric)) << "logit " << k << " of " << j;
    }
    Matrix<float> up = values, down = values;
    up(0, j) += h;
    down(0, j) -= h;
    const double numeric = (total_loss(logits, up) - total_loss(logits, down)) / (2 * h);
    EXPECT_NEAR(gv(0, j), numeric, 2e-4 + 1e-3 * std::abs(numeric)) << "value of " << j;
  }
}

}  // namespace
}  // namespace atc::nn
