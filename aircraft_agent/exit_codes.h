#pragma once
/// @file
/// An aircraft_agent's exit codes: what the process that started it (the
/// supervisor, a launcher) reads from its end.

namespace atc {

inline constexpr int kAgentExitDone = 0;            // its aircraft or the run ended
inline constexpr int kAgentExitFailure = 1;         // a runtime failure (said on stderr)
inline constexpr int kAgentExitBadConfig = 2;       // its scenario, model or options are unusable
inline constexpr int kAgentExitNeverAppeared = 3;   // its aircraft never appeared (start timeout)
/// No sweep of the simulator reached it (first-sweep timeout), or none
/// since the last one for its sweep-gap timeout: its answers cannot be
/// counted on, so its replacement is a second try at a first agent (the
/// supervisor says so on the roster, and lockstep waits for it).
inline constexpr int kAgentExitNoSweep = 4;
inline constexpr int kAgentExitStopped = 130;       // SIGINT or SIGTERM

}  // namespace atc
