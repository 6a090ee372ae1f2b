#pragma once
/// @file
/// Writes a simulation's traffic as a BlueSky scenario (.scn), so the same
/// traffic can be flown in BlueSky: one `DEFWPT` per route's exit (named as
/// the route), then per aircraft, at its creation time, `CRE` at its route's
/// start (heading along the route, the scenario's type and altitude, its CAS)
/// and `ADDWPT` to the exit. Numbers are written so that they read back
/// exactly: bluesky_scn.h imports the file into the same routes and
/// schedule. Callsigns are the schedule's, else AC000, AC001, ... by id.

#include <span>
#include <string>

#include "airspace_sim/sector/sector.h"
#include "airspace_sim/traffic/spawn_schedule.h"

namespace atc {

/// The .scn text of `schedule` in `sector`; `comment` (one line) heads it.
/// Throws std::invalid_argument if a route's name cannot be a BlueSky name.
std::string export_bluesky_scn(const Sector& sector, std::span<const SpawnEvent> schedule,
                               const std::string& comment);

}  // namespace atc
