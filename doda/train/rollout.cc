#include "doda/train/rollout.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/network.h"
#include "doda/voting/vote.h"

namespace atc::train {
namespace {

nn::ForwardCache<float> reference_cache() {
  nn::ForwardCache<float> c;
  c.kernel = nn::Kernel::kReference;
  return c;
}

/// The plain policy that also records what it did.
class RecordingPolicy final : public Policy {
 public:
  RecordingPolicy(const nn::Parameters<float>& params, std::vector<Transition>& out) : params_(params), out_(out) {}
  std::string name() const override { return "training-rollout"; }

 private:
  Decision do_decide(const DecisionContext& ctx) override {
    batch_.clear();
    batch_.push_back(ctx.observation);
    nn::forward(params_, batch_, nullptr, nullptr, cache_);
    Decision d;
    d.shares = {cache_.probs(0, 0), cache_.probs(1, 0), cache_.probs(2, 0)};
    CounterRng rng(ctx.seed, RngPurpose::kPolicySample, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
    d.action = doda::draw(d.shares, rng.uniform01());
    Transition t;
    t.observation = ctx.observation;
    t.aircraft = ctx.aircraft;
    t.step = ctx.step;
    t.action = d.action;
    const auto& l = cache_.logits;
    const float m = l.col(0).maxCoeff();
    t.log_prob = l(index_of(d.action), 0) - m - std::log((l.col(0).array() - m).exp().sum());
    t.value = cache_.value(0, 0);
    out_.push_back(std::move(t));
    return d;
  }

  const nn::Parameters<float>& params_;
  std::vector<Transition>& out_;
  nn::StateBatch<float> batch_;
  nn::ForwardCache<float> cache_ = reference_cache();  // the shipped model's training arithmetic
};

}  // namespace

void credit_aircraft(std::vector<Transition*>& flight, FlightStatus outcome, double los_nm, const RewardConfig& reward,
                     double gamma, double lambda) {
  const std::size_t n = flight.size();
  for (std::size_t i = 0; i < n; ++i) {
    Transition& t = *flight[i];
    if (i + 1 < n) {  // judged at the next decision by the nearest intruder then
      const double nearest_nm = units::m_to_nm(flight[i + 1]->observation.nearest_intruder_m);
      t.reward = static_cast<float>(step_reward(reward, false, nearest_nm, los_nm, t.action));
      t.done = false;
    } else {  // the flight ended in the interval after this decision
      const bool lost = outcome == FlightStatus::kLostSeparation;
      t.reward = static_cast<float>(step_reward(reward, lost, lost ? 0.0 : INFINITY, los_nm, t.action));
      t.done = true;
    }
  }
  double next_value = 0.0, next_adv = 0.0;
  for (std::size_t i = n; i-- > 0;) {
    Transition& t = *flight[i];
    const double not_done = t.done ? 0.0 : 1.0;
    const double delta = t.reward + gamma * next_value * not_done - t.value;
    const double adv = delta + gamma * lambda * not_done * next_adv;
    t.advantage = static_cast<float>(adv);
    t.return_ = static_cast<float>(adv + t.value);
    next_value = t.value;
    next_adv = adv;
  }
}

Episode collect_episode(const std::shared_ptr<const Sector>& sector, const nn::Parameters<float>& params,
                        std::uint64_t seed, int index, const EpisodeConfig& config, const RewardConfig& reward,
                        double gamma, double lambda) {
  std::vector<Transition> raw;
  RecordingPolicy policy(params, raw);
  Episode e;
  e.result = run_simulation(sector, seed, index, policy, config);
  // Group by aircraft, keeping step order (the episode records step-major).
  std::stable_sort(raw.begin(), raw.end(), [](const Transition& a, const Transition& b) { return a.aircraft < b.aircraft; });
  std::map<AircraftId, FlightStatus> outcome;
  for (const AircraftOutcome& o : e.result.outcomes) outcome[o.id] = o.status;
  const double los_nm = sector->scenario().separation.los_nm;
  for (std::size_t i = 0; i < raw.size();) {
    std::size_t j = i;
    std::vector<Transition*> flight;
    while (j < raw.size() && raw[j].aircraft == raw[i].aircraft) flight.push_back(&raw[j++]);
    credit_aircraft(flight, outcome.at(raw[i].aircraft), los_nm, reward, gamma, lambda);
    i = j;
  }
  e.transitions = std::move(raw);
  return e;
}

}  // namespace atc::train
