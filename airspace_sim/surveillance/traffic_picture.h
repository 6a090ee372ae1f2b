#pragma once
/// @file
/// The traffic picture: the tracks of the other aircraft as surveillance
/// delivers them, after delay, loss and measurement error. Fed the true
/// reports of each radar update; the in-process runner keeps one for all
/// aircraft, each aircraft_agent keeps its own from the DDS samples it
/// receives, and both produce the same tracks for the same inputs.

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "airspace_sim/routes/route_network.h"
#include "airspace_sim/surveillance/surveillance_model.h"
#include "airspace_sim/surveillance/track_report.h"

namespace atc {

class TrafficPicture final {
 public:
  /// `routes` must outlive the picture. `run_seed` is the simulation's seed;
  /// `update_interval_s` the time between radar updates (dead reckoning).
  TrafficPicture(const RouteNetwork& routes, SurveillanceModel model, std::uint64_t run_seed,
                 double update_interval_s);

  /// Feeds the true reports of radar update `step` (every active aircraft,
  /// any order) and rebuilds the picture. Steps must increase.
  void update(std::int64_t step, std::span<const TrackReport> truth);

  /// Tracks after the last update, sorted by id. Aircraft not in the last
  /// truth set (gone) never appear; new ones appear once their first report
  /// arrives. A track whose updates were lost is dead-reckoned along its
  /// route at its reported speed for up to max_coast_updates, then dropped;
  /// a delayed report is shown as measured (that is the latency).
  std::span<const TrackReport> tracks() const { return tracks_; }

  const SurveillanceModel& model() const { return model_; }

  /// Reports dropped by the loss model since construction.
  std::int64_t reports_lost() const { return reports_lost_; }

 private:
  TrackReport measure(const TrackReport& truth) const;

  const RouteNetwork* routes_;
  SurveillanceModel model_;
  double update_interval_s_;
  std::uint64_t key_seed_;
  std::int64_t last_step_ = -1;
  // Per aircraft: true reports of the last delay+1 updates, and the last
  // received (measured) report.
  std::map<AircraftId, std::vector<TrackReport>> history_;
  std::map<AircraftId, TrackReport> last_received_;
  std::vector<TrackReport> tracks_;
  std::int64_t reports_lost_ = 0;
};

}  // namespace atc
