#pragma once
/// @file
/// The policy's command-line options (--policy, --model, --doda-*), shared
/// by atc_run, aircraft_agent, supervisor and the tools above them.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "doda/catalog/policy_catalog.h"

namespace atc {

void add_policy_options(CLI::App& app, PolicyOptions& policy, bool required = true);

/// The policy flags that reproduce `policy` on another command line.
std::vector<std::string> policy_args(const PolicyOptions& policy);

/// "hold, random, ..." for help texts.
std::string known_policies();

}  // namespace atc
