#pragma once
/// @file
/// The paper's traffic-density presets: inter-arrival intervals per route.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// "default" 3-6 min, "high" 2.6-3 min, "low" 6-10 min; nullopt if unknown.
std::optional<InterArrival> density_preset(std::string_view name);

/// The preset names, for messages and --help.
std::vector<std::string> density_names();

}  // namespace atc
