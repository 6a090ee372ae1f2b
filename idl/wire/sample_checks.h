#pragma once
/// @file
/// Checks of received samples. A sample that fails is rejected and counted,
/// never applied; the returned reason goes to the log.

#include <cstdint>
#include <string>

#include "airspace_sim/sector/sector.h"
#include "atc_msg/aircraft_state.h"
#include "atc_msg/speed_advisory.h"

namespace atc::wire {

/// Why a radar state is unusable ("" if usable): another run, a non-finite
/// or out-of-range field, a position off its route.
std::string check_state(const msg::AircraftState& s, const Sector& sector, std::uint64_t run_id);

/// Why an advisory is unusable for `step` of `run_id` ("" if usable): another
/// run, another step (stale or early), an action outside the enumeration,
/// non-finite or out-of-range shares. Whether the aircraft is active and the
/// writer entitled to it is the simulator's check.
std::string check_advisory(const msg::SpeedAdvisory& a, std::uint64_t run_id, std::int64_t step);

}  // namespace atc::wire
