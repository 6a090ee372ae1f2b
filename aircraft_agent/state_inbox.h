#pragma once
/// @file
/// The radar sweeps an agent has received, by decision step, with bad
/// sweeps rejected and counted. It says which step is the newest and
/// whether an aircraft is in it, and hands the steps over in order, so the
/// agent's traffic picture sees the same sequence of updates as the
/// in-process runner's.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "airspace_sim/sector/sector.h"
#include "airspace_sim/surveillance/track_report.h"
#include "atc_msg/radar_sweep.h"

namespace atc {

class StateInbox final {
 public:
  StateInbox(const Sector& sector, std::uint64_t run_id) : sector_(&sector), run_id_(run_id) {}

  /// Takes a received sweep; returns "" or why it was rejected (counted).
  /// A sweep with one bad report is rejected whole: never half a picture.
  std::string offer(const msg::RadarSweep& sweep);

  /// The newest step whose sweep was accepted, -1 before the first (steps
  /// handed over by take_steps still count).
  std::int64_t latest_step() const { return latest_step_; }
  /// Whether the sweep of `step` (not yet handed over) has a report of `aircraft`.
  bool has(std::int64_t step, std::uint32_t aircraft) const;

  /// The reports of every step after `after` up to `upto` (ascending), each
  /// step's reports ascending by id; earlier steps are forgotten.
  std::vector<std::pair<std::int64_t, std::vector<TrackReport>>> take_steps(std::int64_t after, std::int64_t upto);

  long rejected() const { return rejected_; }
  const std::map<std::string, long>& rejections() const { return reasons_; }

 private:
  std::string check(const msg::RadarSweep& sweep) const;

  const Sector* sector_;
  std::uint64_t run_id_;
  std::map<std::int64_t, std::map<std::uint32_t, TrackReport>> steps_;
  std::int64_t latest_step_ = -1;
  long rejected_ = 0;
  std::map<std::string, long> reasons_;
};

}  // namespace atc
