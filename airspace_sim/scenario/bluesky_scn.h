#pragma once
/// @file
/// Importer for BlueSky scenario files (.scn): what defines the traffic of a
/// sector of straight routes is kept, everything else is named.
///  - `HH:MM:SS.ss>CRE acid,type,lat,lon,hdg,alt,spd` creates an aircraft: its
///    time, callsign and CAS make an entry of the explicit schedule
///    (traffic.schedule), sorted by time; type and altitude must be those of
///    every other aircraft (a scenario has one of each).
///  - `ADDWPT acid lat,lon` or `ADDWPT acid NAME` (a `DEFWPT NAME,lat,lon`
///    waypoint) extends its route; the CRE position and the last waypoint make
///    the route (intermediate ones must lie within 1 nm of the straight line).
///    Aircraft flying the same chain share its route, named after its last
///    waypoint when that has a name, else r0, r1, ... in order of appearance.
///  - every other command (SPD, ALT, HDG after creation, DT, ASAS, PAN, ...)
///    and waypoint altitude/speed constraints are dropped and counted: the
///    scenario's import_notes say how many aircraft and routes were made and
///    list what was ignored ("ignored: 12 x SPD, 1 x DT").
/// Documented in airspace_sim/scenarios/README.md.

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
