#pragma once
/// @file
/// Speed envelope of the scenario's aircraft type at its cruise altitude, in
/// SI, derived once from the scenario's CAS limits through the ISA.

#include "airspace_sim/scenario/scenario.h"

namespace atc {

struct Performance {
  double altitude_m = 0.0;
  double tas_min_mps = 0.0;      // TAS of the minimum CAS at altitude
  double tas_max_mps = 0.0;      // TAS of the maximum CAS at altitude
  double initial_tas_mps = 0.0;  // TAS of the initial CAS at altitude
  double accel_mps2 = 0.0;       // magnitude of every speed change

  static Performance from(const AircraftSpec& spec);
};

}  // namespace atc
