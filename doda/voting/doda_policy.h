#pragma once
/// @file
/// The D2MAV-A agent with the DODA safety module, as a Policy.
///
///   baseline  one pass, dropout off; the action is drawn from the policy.
///   DO        n passes with dropout on the state; each pass draws an action
///             from its own policy; P(a) = share of passes drawing a; the
///             action is drawn from P.
///   DA        m disturbed states s_j = clip(s + U(-a, a), 0, 1), one pass
///             each (dropout off), each drawing an action; majority vote.
///   DA+DO     m disturbed states; for each, n dropout passes give p_j as
///             in DO and one action is drawn from p_j; majority vote over
///             the m draws.
///
/// That is the paper's reading (ActionRule::kSample, VoteRule::kHard). The
/// other: kArgmax takes the most probable action wherever a draw is said
/// above (the plain agent too); kSoft replaces every "share of passes
/// drawing a" and every vote by the mean of the voters' probabilities, on
/// which the action rule then acts once.
///
/// Every random number comes from the counter-based generator keyed by
/// (seed, aircraft, step) with separate purposes for noise, masks and
/// draws, so a decision is the same in any process and in any order. The
/// encoders and attention run once per disturbed state; the n dropout
/// passes of all m states go through the trunk as one batch, and layer 1
/// once per state (dropout follows it).

#include <memory>
#include <vector>

#include "airspace_sim/policy/policy.h"
#include "doda/nn/model_file.h"
#include "doda/nn/network.h"
#include "airspace_sim/random/counter_rng.h"
#include "doda/voting/doda_config.h"
#include "doda/voting/vote.h"

namespace atc::doda {

class DodaPolicy final : public Policy {
 public:
  /// `model` is shared read-only by every instance.
  DodaPolicy(std::shared_ptr<const nn::Model> model, DodaConfig config);

  std::string name() const override { return mode_name(config_.mode); }
  const DodaConfig& config() const { return config_; }

 private:
  Decision do_decide(const DecisionContext& ctx) override;
  Decision decide_baseline(const DecisionContext& ctx);
  Decision decide_dropout(const DecisionContext& ctx, int states);
  Decision decide_augment(const DecisionContext& ctx);
  Action pick(const Shares& p, CounterRng& rng) const;
  Decision combine(const std::vector<Shares>& p, CounterRng& rng) const;
  /// Fills batch_ with `copies` of the observation, disturbed if `disturb`.
  void load_states(const DecisionContext& ctx, int copies, bool disturb);

  std::shared_ptr<const nn::Model> model_;
  DodaConfig config_;
  // Scratch reused between decisions.
  nn::StateBatch<float> batch_;
  nn::ForwardCache<float> cache_;
  nn::McScratch<float> mc_;
  nn::Matrix<float> mask1_, mask2_, probs_;
};

}  // namespace atc::doda
