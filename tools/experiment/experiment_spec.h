#pragma once
/// @file
/// An experiment: a grid of cells (case x density x surveillance profile x
/// policy), each flown for the same simulations with the same seeds, so any
/// two policies of a (case, density, profile) fly identical traffic and can
/// be compared pair by pair. Read from a YAML file (see results/README.md).

#include <cstdint>
#include <string>
#include <vector>

#include "doda/catalog/policy_catalog.h"

namespace atc {

enum class Runtime { kInProcess, kDistributed };

/// One cell of the grid.
struct Cell {
  std::string scenario;  // case name or file
  std::string density;   // preset
  std::string profile;   // QoS profile name (deploy/qos/<name>.xml) or path
  std::string policy;

  /// Directory name, e.g. "B_default_clean_da+do".
  std::string name() const;
};

struct ExperimentSpec {
  std::string name;
  std::string description;
  std::string source;  // file it was read from
  Runtime runtime = Runtime::kInProcess;
  std::vector<std::string> cases;
  std::vector<std::string> densities{"default"};
  std::vector<std::string> profiles{"clean"};
  std::vector<std::string> policies;
  int simulations = 100;
  std::uint64_t seed = 1;              // simulation i of every cell uses seed + i
  std::string reference = "baseline";  // paired comparisons: the other learned policies against it
  PolicyOptions policy_options;        // model path and DODA parameters
  bool trajectories = false;           // record tracks of simulation 0 of every cell (plots)
  int domain = 90;                     // distributed runtime only (0..115)

  /// Cells in the order they run: case, density, profile, policy.
  std::vector<Cell> cells() const;
};

/// Reads and checks an experiment file. Throws ScenarioError naming the
/// file, line and field of every problem (unknown case, policy, density or
/// profile included), before anything runs.
ExperimentSpec load_experiment(const std::string& path);

/// The QoS profile file of a profile name ("clean" -> deploy/qos/clean.xml).
std::string profile_path(const std::string& profile);

}  // namespace atc
