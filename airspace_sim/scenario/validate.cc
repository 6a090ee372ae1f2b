#include "airspace_sim/scenario/validate.h"

#include <cmath>
#include <string>

#include "airspace_sim/geo/local_projection.h"
#include "airspace_sim/geo/units.h"

namespace atc {
namespace {

class Checker {
 public:
  void require(bool ok, std::string field, std::string message) {
    if (!ok) out.push_back(Diagnostic{{}, 0, 0, std::move(field), std::move(message)});
  }
  void finite_in(double v, double lo, double hi, const std::string& field, const char* unit) {
    require(std::isfinite(v) && v >= lo && v <= hi, field,
            "must be between " + fmt(lo) + " and " + fmt(hi) + " " + unit + ", got " + fmt(v));
  }
  static std::string fmt(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  std::vector<Diagnostic> out;
};

void check_point(Checker& c, const LatLon& p, const std::string& field) {
  c.finite_in(p.lat_deg, -89.0, 89.0, field + ".lat_deg", "degrees");
  c.finite_in(p.lon_deg, -180.0, 180.0, field + ".lon_deg", "degrees");
}

}  // namespace

std::vector<Diagnostic> check_scenario(const Scenario& s) {
  Checker c;
  c.require(!s.name.empty(), "name", "must not be empty");
  c.require(!s.routes.empty(), "routes", "at least one route is needed");
  for (std::size_t i = 0; i < s.routes.size(); ++i) {
    const RouteSpec& r = s.routes[i];
    const std::string field = "routes[" + std::to_string(i) + "]";
    c.require(!r.name.empty(), field + ".name", "must not be empty");
    for (std::size_t j = 0; j < i; ++j) {
      c.require(r.name != s.routes[j].name, field + ".name",
                "'" + r.name + "' is already the name of routes[" + std::to_string(j) + "]");
    }
    check_point(c, r.start, field + ".start");
    check_point(c, r.exit, field + ".exit");
    if (std::isfinite(r.start.lat_deg) && std::isfinite(r.exit.lat_deg) &&
        std::isfinite(r.start.lon_deg) && std::isfinite(r.exit.lon_deg)) {
      const LocalProjection proj(r.start);
      const double length_nm = units::m_to_nm(proj.to_local_m(r.exit).norm());
      c.require(length_nm > 2.0 * s.separation.exit_nm, field,
                "route is " + Checker::fmt(length_nm) + " nm long; it must be longer than twice "
                "the exit radius (" + Checker::fmt(2.0 * s.separation.exit_nm) + " nm)");
      c.require(length_nm <= 1000.0, field, "route is longer than 1000 nm; the flat-earth "
                "sector frame is not valid that far");
    }
  }
  if (s.centre) check_point(c, *s.centre, "centre");

  const AircraftSpec& a = s.aircraft;
  c.require(!a.type.empty(), "aircraft.type", "must not be empty");
  c.finite_in(a.altitude_ft, 1000.0, 45000.0, "aircraft.altitude_ft", "ft");
  c.finite_in(a.min_cas_kts, 60.0, 400.0, "aircraft.min_cas_kts", "kt");
  c.finite_in(a.max_cas_kts, 60.0, 400.0, "aircraft.max_cas_kts", "kt");
  c.require(a.min_cas_kts < a.max_cas_kts, "aircraft.min_cas_kts",
            "must be below aircraft.max_cas_kts");
  c.require(a.initial_cas_kts >= a.min_cas_kts && a.initial_cas_kts <= a.max_cas_kts,
            "aircraft.initial_cas_kts", "must lie within [min_cas_kts, max_cas_kts], got " +
                Checker::fmt(a.initial_cas_kts));
  c.finite_in(a.accel_mps2, 0.01, 5.0, "aircraft.accel_mps2", "m/s^2");

  const TrafficSpec& t = s.traffic;
  c.require(t.total_aircraft >= 1 && t.total_aircraft <= 100000, "traffic.total_aircraft",
            "must be between 1 and 100000, got " + std::to_string(t.total_aircraft));
  c.require(t.total_aircraft >= static_cast<int>(s.routes.size()) || s.routes.empty(),
            "traffic.total_aircraft", "must be at least the number of routes (" +
                std::to_string(s.routes.size()) + "): every route starts with one aircraft");
  c.finite_in(t.interarrival.min_s, 1.0, 86400.0, "traffic.interarrival.min_s", "s");
  c.finite_in(t.interarrival.max_s, 1.0, 86400.0, "traffic.interarrival.max_s", "s");
  c.require(!(t.interarrival.min_s > t.interarrival.max_s), "traffic.interarrival",
            "min_s (" + Checker::fmt(t.interarrival.min_s) + ") is greater than max_s (" +
                Checker::fmt(t.interarrival.max_s) + ")");

  const TimingSpec& tm = s.timing;
  c.finite_in(tm.integration_step_s, 0.01, 1.0, "timing.integration_step_s", "s");
  c.finite_in(tm.decision_interval_s, 1.0, 600.0, "timing.decision_interval_s", "s");
  if (std::isfinite(tm.integration_step_s) && tm.integration_step_s > 0) {
    const double ratio = tm.decision_interval_s / tm.integration_step_s;
    c.require(std::abs(ratio - std::round(ratio)) < 1e-9, "timing.decision_interval_s",
              "must be a whole multiple of timing.integration_step_s");
  }

  const SeparationSpec& sp = s.separation;
  c.finite_in(sp.los_nm, 0.1, 50.0, "separation.los_nm", "nm");
  c.finite_in(sp.exit_nm, 0.1, 50.0, "separation.exit_nm", "nm");
  c.finite_in(sp.lookahead_s, 1.0, 3600.0, "separation.lookahead_s", "s");
  return c.out;
}

}  // namespace atc
