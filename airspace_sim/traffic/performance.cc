#include "airspace_sim/traffic/performance.h"

#include "airspace_sim/geo/isa.h"
#include "airspace_sim/geo/units.h"

namespace atc {

Performance Performance::from(const AircraftSpec& spec) {
  Performance p;
  p.altitude_m = units::ft_to_m(spec.altitude_ft);
  p.tas_min_mps = isa::cas_to_tas(units::kts_to_mps(spec.min_cas_kts), p.altitude_m);
  p.tas_max_mps = isa::cas_to_tas(units::kts_to_mps(spec.max_cas_kts), p.altitude_m);
  p.initial_tas_mps = isa::cas_to_tas(units::kts_to_mps(spec.initial_cas_kts), p.altitude_m);
  p.accel_mps2 = spec.accel_mps2;
  return p;
}

}  // namespace atc
