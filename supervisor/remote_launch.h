#pragma once
/// @file
/// The typed parameters of a process a host launcher starts for this
/// supervisor (idl/launch_request.idl): what the supervisor's own command
/// line for that process carries (simulation_driver.cc), minus what the
/// launcher chooses itself (binaries, QoS profile, domain, keystore, every
/// path). A scenario or model file travels by its file name only: the
/// launcher looks it up in its own directories (supervisor/lan/launch_args.h).

#include <cstdint>

#include "supervisor/lan/launch_client.h"
#include "supervisor/supervisor.h"

namespace atc {

/// Simulation `index` (seed `seed`) of the run `o`. Throws
/// std::invalid_argument if a name does not fit the wire's bounds.
RemoteParameters remote_simulator_parameters(const SupervisorOptions& o, int index, std::uint64_t seed,
                                             double step_timeout_s);
/// The agent of that simulation; `sim_pid` its simulator, `deadline_s` its
/// real-time deadline (0: lockstep), `first_sweep_timeout_s` how long it
/// waits for its first sweep and `sweep_gap_timeout_s` for a newer one (as
/// a local agent's --first-sweep-timeout and --sweep-gap-timeout).
RemoteParameters remote_agent_parameters(const SupervisorOptions& o, int index, std::uint64_t seed, std::uint32_t sim_pid,
                                         double deadline_s, double first_sweep_timeout_s, double sweep_gap_timeout_s);

}  // namespace atc
