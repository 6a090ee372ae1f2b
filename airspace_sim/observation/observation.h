#pragma once
/// @file
/// The agent's state: the ownship's 5 and each counted intruder's 7
/// normalised features (D2MAV-A; described in airspace_sim/README.md, "State").
///
/// Ownship (5): distance to exit / max_d; (TAS - tas_min) / (tas_max - tas_min);
///   route index / (routes - 1); acceleration sign / 2 + 0.5; LoS radius / max_d.
/// Intruder (7): its distance to exit / max_d; its normalised TAS; its route
///   index / (routes - 1); its acceleration sign / 2 + 0.5; distance ownship ->
///   intruder / max_d; ownship distance to the routes' crossing / max_d;
///   intruder distance to it / max_d (both 0 on the same route).
/// max_d is the longest route's length. Every feature is clipped to [0, 1].
///
/// Intruders counted: on the ownship's route, the nearest `same_route_ahead`
/// ahead and `same_route_behind` behind within `range`; on a route crossing
/// the ownship's, those within `range` that, like the ownship, have not yet
/// passed the crossing. Nearest first, at most `max_intruders`.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/sector/sector.h"
#include "airspace_sim/surveillance/track_report.h"

namespace atc {

inline constexpr int kOwnshipFeatures = 5;
inline constexpr int kIntruderFeatures = 7;

struct ObservationConfig {
  int max_intruders = 20;
  double range_m = units::nm_to_m(100.0);
  int same_route_ahead = 2;
  int same_route_behind = 2;
};

struct Observation {
  Eigen::Matrix<float, kOwnshipFeatures, 1> ownship = Eigen::Matrix<float, kOwnshipFeatures, 1>::Zero();
  /// One column per counted intruder, nearest first.
  Eigen::Matrix<float, kIntruderFeatures, Eigen::Dynamic> intruders{kIntruderFeatures, 0};
  std::vector<AircraftId> intruder_ids;
  /// Distance to the nearest counted intruder (infinity when none), for the reward.
  double nearest_intruder_m = std::numeric_limits<double>::infinity();

  int intruder_count() const { return static_cast<int>(intruders.cols()); }
};

/// Builds the observation of `own` from the `traffic` it sees (which may
/// contain `own` itself; it is skipped by id). Reuses `out`'s storage.
void observe(const Sector& sector, const ObservationConfig& config, const TrackReport& own,
             std::span<const TrackReport> traffic, Observation& out);

/// Convenience form returning a new observation.
Observation observe(const Sector& sector, const ObservationConfig& config, const TrackReport& own,
                    std::span<const TrackReport> traffic);

}  // namespace atc
