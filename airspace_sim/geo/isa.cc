#include "airspace_sim/geo/isa.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace atc::isa {
namespace {

constexpr double kT0 = 288.15;        // sea-level temperature, K
constexpr double kP0 = 101325.0;      // sea-level pressure, Pa
constexpr double kRho0 = 1.225;       // sea-level density, kg/m^3
constexpr double kR = 287.05287;      // specific gas constant of air, J/(kg K)
constexpr double kLapse = -0.0065;    // troposphere lapse rate, K/m
constexpr double kTropopause = 11000.0;
constexpr double kGamma = 1.4;
// BlueSky's aero.vatmos constants: density follows (T/T0)^4.2568 in the
// troposphere and decays with a 6341.55 m scale height above it; pressure is
// rho R T. Using its form keeps our TAS limits equal to BlueSky's to 1e-6.
constexpr double kTropoDensityExponent = 4.256848030018761;
constexpr double kStratoScaleHeight = 6341.552161;

}  // namespace

Conditions at_altitude(double altitude_m) {
  if (!(altitude_m >= 0.0 && altitude_m <= 20000.0)) {
    throw std::invalid_argument("ISA altitude out of [0, 20000] m");
  }
  Conditions c{};
  c.temperature_k = kT0 + kLapse * std::min(altitude_m, kTropopause);
  c.density_kgpm3 = kRho0 * std::pow(c.temperature_k / kT0, kTropoDensityExponent) *
                    std::exp(-std::max(0.0, altitude_m - kTropopause) / kStratoScaleHeight);
  c.pressure_pa = c.density_kgpm3 * kR * c.temperature_k;
  return c;
}

double cas_to_tas(double cas_mps, double altitude_m) {
  const Conditions c = at_altitude(altitude_m);
  // Impact pressure from CAS at sea level, then TAS from it at altitude.
  const double qc = kP0 * (std::pow(1.0 + kRho0 * cas_mps * cas_mps / (7.0 * kP0), 3.5) - 1.0);
  const double k = (kGamma - 1.0) / kGamma;
  return std::sqrt(2.0 / k * c.pressure_pa / c.density_kgpm3 *
                   (std::pow(1.0 + qc / c.pressure_pa, k) - 1.0));
}

double tas_to_cas(double tas_mps, double altitude_m) {
  const Conditions c = at_altitude(altitude_m);
  const double qc = c.pressure_pa *
      (std::pow(1.0 + c.density_kgpm3 * tas_mps * tas_mps / (7.0 * c.pressure_pa), 3.5) - 1.0);
  const double k = (kGamma - 1.0) / kGamma;
  return std::sqrt(2.0 / k * kP0 / kRho0 * (std::pow(1.0 + qc / kP0, k) - 1.0));
}

}  // namespace atc::isa
