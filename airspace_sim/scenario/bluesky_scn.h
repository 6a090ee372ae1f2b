#pragma once
/// @file
/// Importer for BlueSky scenario files (.scn): the CRE / ADDWPT subset that
/// defines straight routes. Each created aircraft's CRE position and last
/// waypoint make a route; aircraft flying the same route share it. Other
/// commands (PAN, ZOOM, ASAS, ...) are ignored; times are ignored because the
/// spawn schedule is random (density presets).

#include <string>
#include <string_view>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// Imports `text` (the content of a .scn file named `source`). Throws
/// ScenarioError naming the line of any malformed command.
Scenario import_bluesky_scn(std::string_view text, const std::string& source);

/// Reads and imports a .scn file.
Scenario import_bluesky_scn_file(const std::string& path);

}  // namespace atc
