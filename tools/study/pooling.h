#pragma once
/// @file
/// Gains of a policy over a reference, per agent and pooled across agents.
/// Every agent's experiment flies the same cells on the same seeds, so the
/// gain is paired by seed within an agent, and across agents too.
///
/// Two pooled estimates, because they answer two questions:
/// - `over_seeds`: for these agents, on this traffic. The gain averaged over
///   the agents seed by seed, then the paired t-test and Wilcoxon test over
///   the seeds (one pair per seed, so the pairs stay independent).
/// - `over_agents`: for another agent trained by the same recipe. The mean
///   of the agents' mean gains with a Student-t interval on K - 1 degrees
///   of freedom: between-agent spread, which `over_seeds` does not see.

#include <string>
#include <utility>
#include <vector>

#include "airspace_sim/stats/paired_tests.h"
#include "tools/study/cell_scores.h"

namespace atc::study {

/// An experiment's cells under a label (an agent's name, a parameter value).
struct LabelledCells {
  std::string label;
  std::vector<CellScores> cells;
};

struct AgentGain {
  std::string agent;
  PairedComparison vs_reference;  // policy - reference, paired by seed
};

struct PooledGain {
  std::string scenario, density, surveillance, policy, reference;
  std::vector<AgentGain> agents;
  PairedComparison over_seeds;
  PairedComparison over_agents;  // its Wilcoxon fields are not meaningful for few agents
};

/// One PooledGain per (scenario, density, surveillance, policy != reference)
/// present in every experiment. Throws std::invalid_argument naming the
/// label and cell when experiments differ in cells or seeds, or a cell has
/// no reference.
std::vector<PooledGain> pool_gains(const std::vector<LabelledCells>& experiments, const std::string& reference);

}  // namespace atc::study
