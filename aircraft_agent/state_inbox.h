#pragma once
/// @file
/// The radar sweeps an agent has received, by decision step, with bad
/// sweeps rejected and counted. It says when a step's picture is
/// complete (a state from every aircraft the clock lists) and hands the
/// steps over in order, so the agent's traffic picture sees the same
/// sequence of updates as the in-process runner's.

#include <cstdint>
#include <map>
#include <span>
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

  /// Whether states of `step` from every aircraft in `active` have arrived.
  bool complete(std::int64_t step, std::span<const std::uint32_t> active) const;
  /// The aircraft of `active` whose state of `step` has not arrived.
  std::vector<std::uint32_t> missing(std::int64_t step, std::span<const std::uint32_t> active) const;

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
  long rejected_ = 0;
  std::map<std::string, long> reasons_;
};

}  // namespace atc
