#include "airspace_sim/sector/sector.h"

#include <cmath>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/validate.h"

namespace atc {
namespace {

const Scenario& checked(const Scenario& s) {
  std::vector<Diagnostic> problems = check_scenario(s);
  if (!problems.empty()) {
    for (Diagnostic& d : problems) d.file = s.source;
    throw ScenarioError(std::move(problems));
  }
  return s;
}

LatLon centre_of(const Scenario& s) {
  if (s.centre) return *s.centre;
  LatLon c{0.0, 0.0};
  for (const RouteSpec& r : s.routes) {
    c.lat_deg += r.start.lat_deg + r.exit.lat_deg;
    c.lon_deg += r.start.lon_deg + r.exit.lon_deg;
  }
  const double n = 2.0 * static_cast<double>(s.routes.size());
  return {c.lat_deg / n, c.lon_deg / n};
}

std::vector<Route> project(const Scenario& s, const LocalProjection& proj) {
  std::vector<Route> routes;
  for (const RouteSpec& r : s.routes) {
    routes.push_back(make_route(r.name, proj.to_local_m(r.start), proj.to_local_m(r.exit)));
  }
  return routes;
}

}  // namespace

Sector::Sector(Scenario scenario)
    : scenario_(checked(scenario)),
      projection_(centre_of(scenario_)),
      routes_(project(scenario_, projection_)),
      performance_(Performance::from(scenario_.aircraft)),
      substeps_(static_cast<int>(
          std::lround(scenario_.timing.decision_interval_s / scenario_.timing.integration_step_s))),
      los_radius_m_(units::nm_to_m(scenario_.separation.los_nm)),
      exit_radius_m_(units::nm_to_m(scenario_.separation.exit_nm)) {}

}  // namespace atc
