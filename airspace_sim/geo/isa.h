#pragma once
/// @file
/// International Standard Atmosphere (troposphere and lower stratosphere, to
/// 20 km) and the compressible CAS <-> TAS conversion BlueSky uses.

namespace atc::isa {

/// ISA conditions at a geopotential altitude.
struct Conditions {
  double temperature_k;
  double pressure_pa;
  double density_kgpm3;
};

/// Conditions at `altitude_m` (0 <= altitude_m <= 20000).
Conditions at_altitude(double altitude_m);

/// Calibrated to true airspeed at `altitude_m` (both speeds in m/s).
double cas_to_tas(double cas_mps, double altitude_m);

/// True to calibrated airspeed at `altitude_m` (both speeds in m/s).
double tas_to_cas(double tas_mps, double altitude_m);

}  // namespace atc::isa
