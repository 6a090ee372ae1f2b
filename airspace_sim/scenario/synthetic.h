#pragma once
/// @file
/// A synthetic sector that keeps a chosen number of aircraft in the air at
/// once, for benchmarks: parallel north-south routes 6 nm apart, 400 nm long
/// by default, each spawning 10 aircraft 120 s apart. From t = 1080 s until
/// the first exits (about t = 3700 s for 400 nm) all of them fly; under
/// `hold` none ever loses separation. Selected as `--case steady:N` or
/// `steady:N:LEN_NM`.

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// `aircraft` in the air at once; must be a positive multiple of 10.
/// Throws ScenarioError otherwise.
Scenario steady_traffic_scenario(int aircraft, double route_nm = 400.0);

}  // namespace atc
