#include "doda/voting/doda_policy.h"

#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/dropout.h"
#include "doda/voting/state_augmentation.h"
#include "doda/voting/vote.h"

namespace atc::doda {
namespace {

Shares column_shares(const nn::Matrix<float>& probs, Eigen::Index col) {
  return {probs(0, col), probs(1, col), probs(2, col)};
}

}  // namespace

DodaPolicy::DodaPolicy(std::shared_ptr<const nn::Model> model, DodaConfig config)
    : model_(std::move(model)), config_(config) {
  config_.check();
}

Decision DodaPolicy::do_decide(const DecisionContext& ctx) {
  switch (config_.mode) {
    case Mode::kBaseline: return decide_baseline(ctx);
    case Mode::kDropout: load_states(ctx, 1, false); return decide_dropout(ctx, 1);
    case Mode::kAugment: return decide_augment(ctx);
    case Mode::kBoth: load_states(ctx, config_.disturbed_states, true); return decide_dropout(ctx, config_.disturbed_states);
  }
  return certain(Action::kHold);
}

void DodaPolicy::load_states(const DecisionContext& ctx, int copies, bool disturb) {
  CounterRng rng(ctx.seed, RngPurpose::kDodaNoise, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  make_disturbed_states(ctx.observation, copies, disturb ? config_.noise_amplitude : 0.0, rng, batch_);
}

Decision DodaPolicy::decide_baseline(const DecisionContext& ctx) {
  load_states(ctx, 1, false);
  nn::forward(model_->parameters, batch_, nullptr, nullptr, cache_);
  CounterRng rng(ctx.seed, RngPurpose::kPolicySample, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  Decision d;
  d.shares = column_shares(cache_.probs, 0);
  d.action = draw(d.shares, rng.uniform01());
  return d;
}

Decision DodaPolicy::decide_augment(const DecisionContext& ctx) {
  const int m = config_.disturbed_states;
  load_states(ctx, m, true);
  nn::forward(model_->parameters, batch_, nullptr, nullptr, cache_);
  CounterRng rng(ctx.seed, RngPurpose::kDodaDraw, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  Counts votes{};
  Shares mass{};
  for (int j = 0; j < m; ++j) {
    const Shares p = column_shares(cache_.probs, j);
    ++votes[static_cast<std::size_t>(index_of(draw(p, rng.uniform01())))];
    for (std::size_t i = 0; i < mass.size(); ++i) mass[i] += p[i];
  }
  Decision d;
  d.action = majority_vote(votes, mass);
  d.shares = shares_of(votes);
  return d;
}

Decision DodaPolicy::decide_dropout(const DecisionContext& ctx, int states) {
  const int n = config_.dropout_passes;
  nn::encode(model_->parameters, batch_, cache_);
  CounterRng mask_rng(ctx.seed, RngPurpose::kDodaDropout, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  mask1_.resize(nn::kTrunk, static_cast<Eigen::Index>(states) * n);
  mask2_.resize(nn::kTrunk, static_cast<Eigen::Index>(states) * n);
  nn::fill_dropout_mask(mask_rng, config_.dropout_p, mask1_);
  nn::fill_dropout_mask(mask_rng, config_.dropout_p, mask2_);
  nn::monte_carlo_policy(model_->parameters, cache_.z0, n, mask1_, mask2_, mc_, probs_);

  CounterRng rng(ctx.seed, RngPurpose::kDodaDraw, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  std::vector<Shares> p(static_cast<std::size_t>(states));
  for (int j = 0; j < states; ++j) {
    Counts passes{};
    for (int i = 0; i < n; ++i) {
      const Shares pi = column_shares(probs_, static_cast<Eigen::Index>(j) * n + i);
      ++passes[static_cast<std::size_t>(index_of(draw(pi, rng.uniform01())))];
    }
    p[static_cast<std::size_t>(j)] = shares_of(passes);
  }
  Decision d;
  if (config_.mode == Mode::kDropout) {  // DO: draw from the pass shares
    d.shares = p[0];
    d.action = draw(d.shares, rng.uniform01());
    return d;
  }
  Counts votes{};  // DA+DO: one draw per disturbed state, then the vote
  Shares mass{};
  for (const Shares& pj : p) {
    ++votes[static_cast<std::size_t>(index_of(draw(pj, rng.uniform01())))];
    for (std::size_t i = 0; i < mass.size(); ++i) mass[i] += pj[i];
  }
  d.action = majority_vote(votes, mass);
  d.shares = shares_of(votes);
  return d;
}

}  // namespace atc::doda
