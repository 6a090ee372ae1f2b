#pragma once
/// @file
/// SIGINT and SIGTERM as a request to stop: they set a flag the process
/// polls at its next wake-up, so it can end what it is doing cleanly.

#include <atomic>

namespace atc {

/// Installs the handlers and returns the flag they set (one per process: a
/// signal handler can only reach static state).
///
/// `grace_s` > 0 bounds how long the process may take to honour the
/// request: the first signal also arms alarm(grace_s), and SIGALRM's
/// default action ends the process. For the processes of a run, whose
/// supervisor may be gone (a SIGKILLed supervisor's children get SIGTERM
/// from the kernel and nobody follows up with SIGKILL), so that one stuck
/// in a library call cannot outlive it. 0: no bound.
std::atomic<bool>& stop_on_signals(unsigned grace_s = 0);

/// The bound for airspace_sim and aircraft_agent: they stop within ~0.1 s
/// when nothing blocks them; a killed supervisor's test allows 5 s.
inline constexpr unsigned kRunProcessStopGraceS = 3;

}  // namespace atc
