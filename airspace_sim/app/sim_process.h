#pragma once
/// @file
/// The airspace_sim process: the world and its radar on DDS. Each decision
/// step it publishes the radar sweep of every active aircraft's state
/// (atc/radar_sweep, for the agents; atc/aircraft_state by aircraft, for
/// observers) and the clock (atc/sim_clock), collects the agents' advisories
/// (atc/speed_advisory; AdvisoryInbox checks them), applies them, advances
/// the World 12 s, and publishes lifecycle events and losses of separation.
///
/// Time: lockstep (default) advances as soon as every active aircraft with
/// an agent has answered; real time advances on the wall clock at
/// decision_interval / time_scale per step, and an aircraft without a valid
/// advisory by then holds speed (counted, logged).

#include <atomic>
#include <cstdint>
#include <string>

#include "airspace_sim/cli/options.h"
#include "idl/wire/lockstep.h"

namespace atc {

struct SimOptions {
  ScenarioChoice scenario;
  std::uint64_t seed = 1;
  std::uint64_t run_id = 1;
  int domain = 0;
  std::string qos;              // resolved profile path
  std::string keystore;            // --secure: DDS-Security keystore (empty: plain DDS)
  bool realtime = false;
  double time_scale = 1.0;      // real time: simulated seconds per wall second
  double advisory_timeout_s = wire::kDefaultStepTimeoutS;  // lockstep: hold an aircraft whose advisory has not come after this
  bool use_roster = true;       // accept advisories only from the supervisor's listed agents
  std::uint32_t supervisor_pid = 0;  // accept the roster only from this process (0: any)
  double linger_s = 30.0;       // at the end, stay up this long at most for readers to acknowledge
                                // (the supervisor ends it as soon as it holds the result)
  std::string stats_path;       // optional JSON with round-trip and step-time figures
};

/// Runs one simulation. Returns the process exit code: 0 finished, 130
/// stopped by `stop`, 1 a runtime failure (reported on stderr).
int run_airspace_sim(const SimOptions& options, const std::atomic<bool>& stop);

}  // namespace atc
