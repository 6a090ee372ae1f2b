#pragma once
/// @file
/// The one place IDL samples and core types are converted. Doubles are
/// copied bit for bit, so an agent's observation built from samples equals
/// the in-process one.

#include <cstdint>
#include <optional>
#include <span>

#include "airspace_sim/sector/sector.h"
#include "airspace_sim/surveillance/track_report.h"
#include "airspace_sim/world/world.h"
#include "atc_msg/aircraft_lifecycle.h"
#include "atc_msg/aircraft_state.h"
#include "atc_msg/radar_sweep.h"
#include "atc_msg/separation_event.h"
#include "atc_msg/speed_advisory.h"

namespace atc::wire {

msg::AircraftState to_msg(const TrackReport& r, const Sector& sector, std::uint64_t run_id);
TrackReport from_msg(const msg::AircraftState& s);
/// The sweep of step `step`: `reports` (of that step, ascending by id) in
/// one sample, phase RUN_STEP.
msg::RadarSweep to_sweep(std::int64_t step, std::span<const TrackReport> reports, const Sector& sector,
                         std::uint64_t run_id);

msg::SpeedAction to_msg(Action a);
/// nullopt for a value outside the enumeration (garbage on the wire).
std::optional<Action> from_msg(msg::SpeedAction a);

msg::SeparationEvent to_msg(const SeparationEvent& e, const Sector& sector, std::uint64_t run_id);
SeparationEvent from_msg(const msg::SeparationEvent& e);

msg::AircraftLifecycle lifecycle_msg(const AircraftState& a, msg::LifecycleEvent event, std::int64_t step,
                                     double t_s, std::uint64_t run_id);

}  // namespace atc::wire
