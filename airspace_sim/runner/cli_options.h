#pragma once
/// @file
/// Command-line options shared by atc_run, airspace_sim, aircraft_agent and
/// supervisor, so one spelling and one check serve all of them.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "airspace_sim/scenario/overrides.h"
#include "doda/catalog/policy_catalog.h"

namespace atc {

/// Which sector, and how much traffic.
struct ScenarioChoice {
  std::string scenario;  // case A-D, steady:N, or a file
  ScenarioOverrides overrides;

  /// The flags that reproduce this choice on another command line.
  std::vector<std::string> to_args() const;
};

void add_scenario_options(CLI::App& app, ScenarioChoice& choice, bool required = true);
void add_policy_options(CLI::App& app, PolicyOptions& policy, bool required = true);

/// The policy flags that reproduce `policy` on another command line.
std::vector<std::string> policy_args(const PolicyOptions& policy);

/// "hold, random, ..." for help texts.
std::string known_policies();

}  // namespace atc
