#pragma once
/// @file
/// An explicit schedule in a CSV file (traffic.schedule: FILE.csv): a header
/// line naming the columns t_s and route, optionally callsign and cas_kts, in
/// any order, then one aircraft per line. Blank lines and lines starting
/// with '#' are skipped. Documented in airspace_sim/scenarios/README.md.

#include <string>
#include <string_view>
#include <vector>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// Parses CSV `text` named `source` in messages. Each flight records its
/// file and line. Throws ScenarioError naming the line of any malformed one;
/// the checks against the scenario (routes, order, spacing) are
/// check_scenario's.
std::vector<ScheduledFlight> parse_schedule_csv(std::string_view text, const std::string& source);

/// Reads and parses a schedule file. Throws ScenarioError.
std::vector<ScheduledFlight> load_schedule_csv(const std::string& path);

}  // namespace atc
