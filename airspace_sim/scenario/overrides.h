#pragma once
/// @file
/// Command-line overrides of a scenario (density, inter-arrival, aircraft
/// count), checked with the option's name in every message.

#include <optional>
#include <string>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

struct ScenarioOverrides {
  std::optional<std::string> density;       // preset name
  std::optional<std::string> interarrival;  // "MIN:MAX" seconds
  std::optional<int> aircraft;              // total aircraft per simulation
};

/// `scenario` with the overrides applied and checked. Throws ScenarioError
/// whose field names the offending option (e.g. "--interarrival").
Scenario apply_overrides(Scenario scenario, const ScenarioOverrides& overrides);

}  // namespace atc
