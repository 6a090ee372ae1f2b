#pragma once
/// @file
/// One simulation of a sector: its aircraft and clock, advanced one decision
/// interval at a time. Knows nothing of policies or DDS: the in-process
/// runner, training and the airspace_sim process all drive it the same way:
///
///   while (!world.finished()) {
///     reports = world.truth_reports();        // the radar update of this step
///     for each active aircraft: world.apply(id, advisory)
///     events = world.advance();               // 12 s in integration steps
///   }
///
/// Within an integration step: move every aircraft, advance the clock, spawn
/// the aircraft due, detect losses of separation, then exits (within the exit
/// radius of the route's end). What a loss of separation does is the
/// scenario's separation.on_los: under `remove` both aircraft end there and
/// the event is reported at once; under `continue` both fly on, and the pair's
/// episode is reported once, when it ends (the pair is separated again or one
/// of them exits), with its start time and its closest approach; an aircraft
/// that had one ends at its exit as kLostSeparation.

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <vector>

#include "airspace_sim/detection/separation.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "airspace_sim/sector/sector.h"
#include "airspace_sim/surveillance/track_report.h"
#include "airspace_sim/traffic/action.h"
#include "airspace_sim/traffic/aircraft.h"

namespace atc {

/// A loss of separation with the time it was detected (under LoS handling
/// continue: the episode's start, and `loss` at its closest approach).
struct SeparationEvent {
  std::int64_t step = 0;  // decision step during which it happened
  double t_s = 0.0;
  SeparationLoss loss;
};

/// What happened during one decision interval.
struct StepEvents {
  std::vector<AircraftId> spawned;
  std::vector<AircraftId> exited;
  std::vector<AircraftId> lost;  // ended with a loss of separation on record (kLostSeparation)
  std::vector<SeparationEvent> separation_losses;  // reported in this interval (see above)
};

class World final {
 public:
  /// A simulation of `sector` with the spawn schedule drawn from `seed`.
  World(std::shared_ptr<const Sector> sector, std::uint64_t seed);
  /// A simulation with an explicit schedule (ids must be 0..n-1 in order).
  World(std::shared_ptr<const Sector> sector, std::vector<SpawnEvent> schedule);

  World(const World&) = default;
  World& operator=(const World&) = default;

  const Sector& sector() const { return *sector_; }
  const std::vector<SpawnEvent>& schedule() const { return schedule_; }

  /// Decision steps completed; the current step's time is step() * interval.
  std::int64_t step() const { return step_; }
  double t_s() const { return t_s_; }
  /// Every scheduled aircraft has spawned and reached a terminal state.
  bool finished() const { return next_spawn_ == schedule_.size() && active_.empty(); }

  /// Aircraft flying now, ascending id.
  std::span<const AircraftState> active() const { return active_; }
  const AircraftState* find_active(AircraftId id) const;
  /// Aircraft that reached a terminal state, in order of ending.
  std::span<const AircraftState> ended() const { return ended_; }

  /// The true report of an active aircraft at the current step.
  TrackReport report(const AircraftState& aircraft) const;
  /// True reports of every active aircraft (ascending id): the radar update.
  std::vector<TrackReport> truth_reports() const;

  /// Applies an advisory to an active aircraft for the coming interval.
  /// Throws std::invalid_argument if `id` is not active.
  void apply(AircraftId id, Action action);
  /// No valid advisory arrived for `id`: it holds speed, and it is counted.
  void force_hold(AircraftId id);

  /// Integrates one decision interval.
  StepEvents advance();

 private:
  AircraftState* find_mutable(AircraftId id);
  void spawn_due(StepEvents& events);
  void remove_at_los(std::span<const SeparationLoss> losses, StepEvents& events);
  void track_los_episodes(std::span<const SeparationLoss> losses);
  void close_los_episodes(std::span<const SeparationLoss> losses, StepEvents& events);

  std::shared_ptr<const Sector> sector_;
  std::vector<SpawnEvent> schedule_;
  std::size_t next_spawn_ = 0;
  std::int64_t step_ = 0;
  std::int64_t substep_ = 0;  // integration steps completed (time = substep_ * dt)
  double t_s_ = 0.0;
  std::vector<AircraftState> active_;
  std::vector<AircraftState> ended_;
  /// LoS handling continue: the episodes under way, by pair (a < b), each
  /// with its start and its closest approach so far.
  std::map<std::pair<AircraftId, AircraftId>, SeparationEvent> open_losses_;
};

}  // namespace atc
