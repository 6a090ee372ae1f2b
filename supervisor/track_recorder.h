#pragma once
/// @file
/// The trajectories of one distributed simulation, as the in-process runner
/// records them with --record-tracks: one point per aircraft in the air at
/// each decision step, before that step's advisories move it. They come
/// from the radar sweeps airspace_sim publishes, which carry the truth (a
/// QoS profile's surveillance noise is applied by each agent's own reader).

#include <cstdint>
#include <map>
#include <vector>

#include "airspace_sim/episode/simulation_result.h"
#include "atc_msg/radar_sweep.h"

namespace atc {

class TrackRecorder final {
 public:
  explicit TrackRecorder(std::uint64_t run_id) : run_id_(run_id) {}

  /// Keeps the reports of a step's sweep. False (and ignored) when it is of
  /// another run or is not a step's sweep (the run's last one has no reports).
  bool on_sweep(const msg::RadarSweep& s);

  /// The steps in [0, steps) whose sweep has not arrived.
  std::vector<std::int64_t> missing_steps(std::int64_t steps) const;

  /// Every point, by step, then in the sweep's order (ascending aircraft id,
  /// the order the in-process runner records them in).
  std::vector<TrackPoint> points() const;

 private:
  std::uint64_t run_id_;
  std::map<std::int64_t, std::vector<TrackPoint>> by_step_;
};

}  // namespace atc
