#pragma once
/// @file
/// Semantic checks of a scenario (ranges, consistency), independent of the
/// file format. Problems are reported against field paths.

#include <vector>

#include "airspace_sim/scenario/scenario.h"
#include "airspace_sim/scenario/scenario_error.h"

namespace atc {

/// Every problem of `scenario`; empty when it is usable. `field` of each
/// diagnostic is a path such as "traffic.interarrival.min_s".
std::vector<Diagnostic> check_scenario(const Scenario& scenario);

}  // namespace atc
