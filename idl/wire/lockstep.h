#pragma once
/// @file
/// The lockstep's timeouts, shared by airspace_sim, aircraft_agent and the
/// supervisor so that their defaults agree, and the radar-sweep writer's
/// heartbeat period. Seconds of wall time.

#include <algorithm>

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

/// airspace_sim's radar-sweep writer heartbeats this often in a run of
/// `aircraft` aircraft: 10 ms up to 50, then 0.6 ms more an aircraft, the
/// profile's 100 ms from 200 on.
///
/// Why short: a new agent's reader asks for the writer's history on the
/// heartbeat that follows its match, and in lockstep the simulator writes
/// a sweep every millisecond or two. When a sweep was written in between,
/// the oldest one asked for has left the history, and Fast DDS 2.9 sends no
/// GAP for a sample below its history (ReaderProxy::requested_changes_set):
/// the reader holds every later sweep until the next heartbeat tells it
/// where the history now begins. At 100 ms that held most new agents of a
/// case-B run for 45-115 ms and their aircraft's first step with them.
/// Why growing: every heartbeat goes to every reader and each answers, and
/// a step takes longer with more agents (~1 ms with case B's 10-15 in the
/// air, ~40 ms with 200), so the heartbeats a step would grow as N^2. At 200
/// agents 67 ms made steady:200's step ~15% slower than 100 ms.
constexpr double sweep_heartbeat_period_s(int aircraft) {
  return std::clamp(0.010 + (aircraft - 50) * 0.0006, 0.010, 0.100);
}

}  // namespace atc::wire
