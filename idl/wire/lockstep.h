#pragma once
/// @file
/// The lockstep's timeouts, shared by airspace_sim, aircraft_agent and the
/// supervisor so that their defaults agree. Seconds of wall time.

namespace atc::wire {

/// How long airspace_sim waits for an advisory before it holds the aircraft
/// (its --advisory-timeout), unless told otherwise.
inline constexpr double kDefaultStepTimeoutS = 60.0;

/// An agent that took a sweep and no newer one for this long is cut off:
/// a healthy run sends one at least every step timeout, and a retried
/// first agent may be waited for up to its first-sweep timeout on top.
constexpr double sweep_gap_timeout_s(double step_timeout_s, double first_sweep_timeout_s) {
  return step_timeout_s + first_sweep_timeout_s;
}

}  // namespace atc::wire
