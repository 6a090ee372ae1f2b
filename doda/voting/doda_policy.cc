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

Shares mean_of(const Shares& sum, int count) {
  Shares m{};
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = sum[i] / static_cast<float>(count);
  return m;
}

void accumulate(Shares& sum, const Shares& p) {
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += p[i];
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

// The action rule: a draw consumes one uniform of `rng`, the argmax none.
Action DodaPolicy::pick(const Shares& p, CounterRng& rng) const {
  return config_.action == ActionRule::kArgmax ? most_probable(p) : draw(p, rng.uniform01());
}

// Combines the voters' probabilities `p`: the hard vote counts the action
// each picks (the tie rule weighs their probability mass), the soft vote
// picks from their mean.
Decision DodaPolicy::combine(const std::vector<Shares>& p, CounterRng& rng) const {
  Shares mass{};
  for (const Shares& pj : p) accumulate(mass, pj);
  Decision d;
  if (config_.vote == VoteRule::kSoft) {
    d.shares = mean_of(mass, static_cast<int>(p.size()));
    d.action = pick(d.shares, rng);
    return d;
  }
  Counts votes{};
  for (const Shares& pj : p) ++votes[static_cast<std::size_t>(index_of(pick(pj, rng)))];
  d.action = majority_vote(votes, mass);
  d.shares = shares_of(votes);
  return d;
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
  d.action = pick(d.shares, rng);
  return d;
}

Decision DodaPolicy::decide_augment(const DecisionContext& ctx) {
  const int m = config_.disturbed_states;
  load_states(ctx, m, true);
  nn::forward(model_->parameters, batch_, nullptr, nullptr, cache_);
  CounterRng rng(ctx.seed, RngPurpose::kDodaDraw, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  std::vector<Shares> p(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) p[static_cast<std::size_t>(j)] = column_shares(cache_.probs, j);
  return combine(p, rng);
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
  // Each disturbed state's n passes become one distribution: the shares of
  // the actions they pick (hard) or their mean probabilities (soft).
  std::vector<Shares> p(static_cast<std::size_t>(states));
  for (int j = 0; j < states; ++j) {
    Counts passes{};
    Shares sum{};
    for (int i = 0; i < n; ++i) {
      const Shares pi = column_shares(probs_, static_cast<Eigen::Index>(j) * n + i);
      if (config_.vote == VoteRule::kSoft) {
        accumulate(sum, pi);
      } else {
        ++passes[static_cast<std::size_t>(index_of(pick(pi, rng)))];
      }
    }
    p[static_cast<std::size_t>(j)] = config_.vote == VoteRule::kSoft ? mean_of(sum, n) : shares_of(passes);
  }
  if (config_.mode == Mode::kDropout) {  // DO: the action rule on that distribution
    Decision d;
    d.shares = p[0];
    d.action = pick(d.shares, rng);
    return d;
  }
  return combine(p, rng);  // DA+DO: one voter per disturbed state
}

}  // namespace atc::doda
