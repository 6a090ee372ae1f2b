#pragma once
/// @file
/// A compiled scenario: the immutable model every simulation of a run shares
/// (projection, routes and crossings, speed envelope, timing), in SI.

#include <cstdint>

#include "airspace_sim/geo/local_projection.h"
#include "airspace_sim/routes/route_network.h"
#include "airspace_sim/scenario/scenario.h"
#include "airspace_sim/traffic/performance.h"

namespace atc {

class Sector final {
 public:
  /// Checks and compiles `scenario`; throws ScenarioError if it is unusable.
  explicit Sector(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  const LocalProjection& projection() const { return projection_; }
  const RouteNetwork& routes() const { return routes_; }
  const Performance& performance() const { return performance_; }

  double dt_s() const { return scenario_.timing.integration_step_s; }
  double decision_interval_s() const { return scenario_.timing.decision_interval_s; }
  /// Integration steps per decision interval (whole by construction).
  int substeps_per_decision() const { return substeps_; }
  double los_radius_m() const { return los_radius_m_; }
  double exit_radius_m() const { return exit_radius_m_; }

 private:
  Scenario scenario_;
  LocalProjection projection_;
  RouteNetwork routes_;
  Performance performance_;
  int substeps_ = 0;
  double los_radius_m_ = 0.0;
  double exit_radius_m_ = 0.0;
};

}  // namespace atc
