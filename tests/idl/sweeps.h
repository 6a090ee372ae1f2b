#pragma once
// A radar sweep of `aircraft` made-up reports (ids 0..aircraft-1, distinct
// positions and speeds) for the tests of the sweep's size on the wire.
#include <cstdint>

#include "atc_msg/radar_sweep.h"

namespace atc::testing {

inline msg::RadarSweep sweep_of(std::uint32_t aircraft, std::uint64_t run_id, std::int64_t step) {
  msg::RadarSweep sweep;
  sweep.run_id(run_id);
  sweep.step(step);
  sweep.t_s(12.0 * static_cast<double>(step));
  sweep.phase(msg::RunPhase::RUN_STEP);
  for (std::uint32_t id = 0; id < aircraft; ++id) {
    msg::AircraftState s;
    s.aircraft_id(id);
    s.run_id(run_id);
    s.step(step);
    s.x_m(100.0 * id);
    s.tas_mps(200.0 + 0.001 * id);
    sweep.reports().push_back(s);
  }
  return sweep;
}

}  // namespace atc::testing
