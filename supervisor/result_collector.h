#pragma once
/// @file
/// A simulation's result as the supervisor sees it on DDS: lifecycle events
/// give each aircraft's spawn, end and outcome, separation events the
/// violations, the final clock the steps and end time. summarize() turns
/// them into the same SimulationResult the in-process runner computes.
/// Radar sweeps, if fed, give its tracks as the runner records them with
/// --record-tracks: one point per aircraft in the air at each step, before
/// that step's advisories move it (the sweeps carry the truth: a QoS
/// profile's noise is applied by each agent's own reader).

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "airspace_sim/episode/simulation_result.h"
#include "atc_msg/aircraft_lifecycle.h"
#include "atc_msg/radar_sweep.h"
#include "atc_msg/separation_event.h"
#include "atc_msg/sim_clock.h"

namespace atc {

class ResultCollector final {
 public:
  /// `expected_aircraft`: the schedule's size; the result is finished only
  /// when every one of them has ended (0: not known, the final clock and no
  /// aircraft in flight suffice).
  explicit ResultCollector(std::uint64_t run_id, std::size_t expected_aircraft = 0)
      : run_id_(run_id), expected_aircraft_(expected_aircraft) {}

  /// Each returns false (and ignores the sample) when it is of another run.
  bool on_lifecycle(const msg::AircraftLifecycle& e);
  bool on_separation(const msg::SeparationEvent& e);
  bool on_clock(const msg::SimClock& c);
  /// Keeps a step's reports as track points; also false for the run's last
  /// sweep (no reports). A sweep received twice (a repair) counts once.
  bool on_sweep(const msg::RadarSweep& s);

  /// The final clock has come and every spawned aircraft has ended.
  bool finished() const;
  bool aborted() const { return aborted_; }
  /// Aircraft spawned and not ended.
  bool is_active(AircraftId id) const;
  bool has_ended(AircraftId id) const;
  int active_count() const;
  int ended_count() const;
  std::int64_t step() const { return step_; }
  double t_s() const { return t_s_; }

  /// The steps before the last clock's whose sweep has not come (only
  /// meaningful when sweeps are fed).
  std::vector<std::int64_t> missing_sweeps() const;
  bool has_sweeps() const { return !tracks_by_step_.empty(); }

  /// Tracks, if sweeps were fed: by step, then in the sweep's order
  /// (ascending aircraft id, the order the in-process runner records).
  SimulationResult result(int index, std::uint64_t seed) const;

 private:
  std::uint64_t run_id_;
  std::size_t expected_aircraft_ = 0;
  std::map<AircraftId, AircraftOutcome> aircraft_;
  std::vector<SeparationEvent> violations_;
  std::int64_t step_ = 0;
  double t_s_ = 0.0;
  std::int64_t reports_lost_ = 0;
  std::int64_t advisories_rejected_ = 0;
  std::map<std::int64_t, std::vector<TrackPoint>> tracks_by_step_;
  bool final_ = false;
  bool aborted_ = false;
};

}  // namespace atc
