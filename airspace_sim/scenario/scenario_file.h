#pragma once
/// @file
/// Scenario files: YAML, human-editable, documented in
/// airspace_sim/scenarios/README.md. Every problem (syntax, a missing or
/// unknown field, a bad number, an inconsistent value) is reported with the
/// file, line, column and field path.

#include <string>
#include <string_view>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// Reads and checks a scenario file. Throws ScenarioError.
Scenario load_scenario_file(const std::string& path);

/// Parses scenario YAML text; `source` names it in messages. Throws ScenarioError.
Scenario parse_scenario_yaml(std::string_view text, const std::string& source);

/// A shipped case ("A".."D", "case_b", any case), a synthetic sector
/// ("steady:N", see synthetic.h) or a path to a scenario
/// file (.yaml, or a BlueSky .scn imported by bluesky_scn.h). Throws
/// ScenarioError naming the known cases when `name_or_path` is neither.
Scenario load_scenario(const std::string& name_or_path);

/// Directory of the shipped case files.
std::string scenario_directory();

}  // namespace atc
