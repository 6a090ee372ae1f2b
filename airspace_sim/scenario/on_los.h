#pragma once
/// @file
/// The names of the loss-of-separation handlings (scenario field
/// separation.on_los, option --on-los).

#include <optional>
#include <string_view>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// "remove" or "continue".
const char* on_los_name(OnLos on_los);

/// The handling named `name`; nullopt if unknown.
std::optional<OnLos> on_los_from_name(std::string_view name);

}  // namespace atc
