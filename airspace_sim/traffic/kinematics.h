#pragma once
/// @file
/// Speed-only kinematics (BlueSky legacy cruise model): the aircraft keeps its
/// straight route and altitude; its TAS moves toward the selected speed at a
/// constant rate and stops there without overshoot.

#include "airspace_sim/traffic/action.h"
#include "airspace_sim/traffic/aircraft.h"
#include "airspace_sim/traffic/performance.h"

namespace atc {

/// Applies an advisory: slow down selects the minimum speed, speed up the
/// maximum, hold the current speed (ends any speed change under way).
void select_speed(AircraftState& aircraft, Action action, const Performance& perf);

/// Advances speed and along-track position by `dt_s`. The position integrates
/// the piecewise-linear speed profile exactly, so the result does not depend
/// on how a time span is cut into steps.
void advance(AircraftState& aircraft, const Performance& perf, double dt_s);

/// Current longitudinal acceleration: +accel, -accel or 0 (m/s^2).
double acceleration_mps2(const AircraftState& aircraft, const Performance& perf);

}  // namespace atc
