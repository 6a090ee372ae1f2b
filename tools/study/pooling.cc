#include "tools/study/pooling.h"

#include <map>
#include <stdexcept>
#include <tuple>

namespace atc::study {
namespace {

using Key = std::tuple<std::string, std::string, std::string>;  // scenario, density, surveillance

const CellScores* find(const std::vector<CellScores>& cells, const Key& k, const std::string& policy) {
  for (const CellScores& c : cells) {
    if (c.scenario == std::get<0>(k) && c.density == std::get<1>(k) && c.surveillance == std::get<2>(k) &&
        c.policy == policy)
      return &c;
  }
  return nullptr;
}

std::string describe(const Key& k, const std::string& policy) {
  return case_label(std::get<0>(k)) + "/" + std::get<1>(k) + "/" + policy;
}

}  // namespace

std::vector<PooledGain> pool_gains(const std::vector<LabelledCells>& experiments, const std::string& reference) {
  if (experiments.empty()) throw std::invalid_argument("no experiment to pool");
  std::vector<PooledGain> out;
  for (const CellScores& first : experiments.front().cells) {
    if (first.policy == reference) continue;
    const Key key{first.scenario, first.density, first.surveillance};
    PooledGain g{first.scenario, first.density, first.surveillance, first.policy, reference, {}, {}, {}};
    std::vector<double> seed_sum(first.seeds.size(), 0.0), agent_means;
    for (const LabelledCells& e : experiments) {
      const CellScores* pol = find(e.cells, key, first.policy);
      const CellScores* ref = find(e.cells, key, reference);
      if (!pol || !ref)
        throw std::invalid_argument(e.label + ": no finished cell " + describe(key, pol ? reference : first.policy));
      if (pol->seeds != first.seeds || ref->seeds != first.seeds)
        throw std::invalid_argument(e.label + ": cell " + describe(key, first.policy) +
                                    " flew other seeds than " + experiments.front().label + "'s");
      g.agents.push_back({e.label, compare_paired(pol->score, ref->score)});
      agent_means.push_back(g.agents.back().vs_reference.mean_difference);
      for (std::size_t i = 0; i < seed_sum.size(); ++i) seed_sum[i] += pol->score[i] - ref->score[i];
    }
    const double k = static_cast<double>(experiments.size());
    for (double& s : seed_sum) s /= k;
    const std::vector<double> zeros_seeds(seed_sum.size(), 0.0), zeros_agents(agent_means.size(), 0.0);
    g.over_seeds = compare_paired(seed_sum, zeros_seeds);
    if (agent_means.size() >= 2) g.over_agents = compare_paired(agent_means, zeros_agents);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace atc::study
