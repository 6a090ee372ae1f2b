#pragma once
/// @file
/// Command-line overrides of a scenario (density, inter-arrival, aircraft
/// count, LoS handling), checked with the option's name in every message.
/// A scenario with an explicit schedule refuses the traffic ones.

#include <optional>
#include <string>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

struct ScenarioOverrides {
  std::optional<std::string> density;       // preset name
  std::optional<std::string> interarrival;  // "MIN:MAX" seconds
  std::optional<int> aircraft;              // total aircraft per simulation
  std::optional<std::string> on_los = {};   // "remove" | "continue" (separation.on_los)
};

/// `scenario` with the overrides applied and checked. Throws ScenarioError
/// whose field names the offending option (e.g. "--interarrival").
Scenario apply_overrides(Scenario scenario, const ScenarioOverrides& overrides);

}  // namespace atc
