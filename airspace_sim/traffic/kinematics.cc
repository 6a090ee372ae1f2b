#include "airspace_sim/traffic/kinematics.h"

#include <algorithm>
#include <cmath>

namespace atc {

void select_speed(AircraftState& aircraft, Action action, const Performance& perf) {
  switch (action) {
    case Action::kSlowDown: aircraft.target_tas_mps = perf.tas_min_mps; break;
    case Action::kHold: aircraft.target_tas_mps = aircraft.tas_mps; break;
    case Action::kSpeedUp: aircraft.target_tas_mps = perf.tas_max_mps; break;
  }
}

void advance(AircraftState& aircraft, const Performance& perf, double dt_s) {
  const double v0 = aircraft.tas_mps;
  const double gap = aircraft.target_tas_mps - v0;
  const double a = std::copysign(perf.accel_mps2, gap);
  const double t_reach = std::abs(gap) / perf.accel_mps2;  // time to reach the target
  if (t_reach > dt_s) {
    aircraft.along_track_m += v0 * dt_s + 0.5 * a * dt_s * dt_s;
    aircraft.tas_mps = v0 + a * dt_s;
  } else {
    aircraft.along_track_m += v0 * t_reach + 0.5 * a * t_reach * t_reach +
                              aircraft.target_tas_mps * (dt_s - t_reach);
    aircraft.tas_mps = aircraft.target_tas_mps;
  }
}

double acceleration_mps2(const AircraftState& aircraft, const Performance& perf) {
  const double gap = aircraft.target_tas_mps - aircraft.tas_mps;
  if (gap == 0.0) return 0.0;
  return std::copysign(perf.accel_mps2, gap);
}

}  // namespace atc
