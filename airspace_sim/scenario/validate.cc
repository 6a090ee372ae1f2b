#include "airspace_sim/scenario/validate.h"

#include <cctype>
#include <cmath>
#include <map>
#include <string>

#include "airspace_sim/geo/isa.h"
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

/// The explicit schedule: known routes, time order, speeds in the envelope,
/// distinct callsigns, and no aircraft created within the LoS radius of the
/// previous one on its route. An entry read from a CSV or .scn file is
/// reported at its own file and line.
void check_schedule(Checker& c, const Scenario& s) {
  const std::vector<ScheduledFlight>& schedule = s.traffic.schedule;
  std::map<std::string, int> route_index;
  std::string known_routes;
  for (std::size_t r = 0; r < s.routes.size(); ++r) {
    route_index.emplace(s.routes[r].name, static_cast<int>(r));
    known_routes += (known_routes.empty() ? "" : ", ") + s.routes[r].name;
  }
  const double altitude_m = units::ft_to_m(s.aircraft.altitude_ft);
  const bool altitude_ok = std::isfinite(altitude_m) && altitude_m >= 0.0 && altitude_m <= 20000.0;
  struct Previous {
    std::size_t index;
    double t_s;
    double tas_mps;
  };
  std::map<int, Previous> previous_on_route;
  std::map<std::string, std::size_t> callsigns;
  const auto name_of = [&](std::size_t i) {
    return schedule[i].callsign.empty() ? "aircraft " + std::to_string(i) : schedule[i].callsign;
  };
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    const ScheduledFlight& f = schedule[i];
    const auto problem = [&](const std::string& key, const std::string& message) {
      const std::string field = f.file.empty() ? "traffic.schedule[" + std::to_string(i) + "]." + key : key;
      c.out.push_back(Diagnostic{f.file, f.line, 0, field, name_of(i) + ": " + message});
    };
    if (!std::isfinite(f.t_s) || f.t_s < 0.0 || f.t_s > 30.0 * 86400.0) {
      problem("t_s", "must be between 0 and 2592000 s (30 days), got " + Checker::fmt(f.t_s));
    } else if (i > 0 && f.t_s < schedule[i - 1].t_s) {
      problem("t_s", Checker::fmt(f.t_s) + " s is earlier than the previous aircraft's (" +
                         Checker::fmt(schedule[i - 1].t_s) + " s): the schedule must be in time order");
    }
    if (!f.callsign.empty()) {
      bool plain = f.callsign.size() <= 16;
      for (unsigned char ch : f.callsign) plain = plain && (std::isalnum(ch) || ch == '_' || ch == '-');
      if (!plain) problem("callsign", "a callsign is 1-16 letters, digits, '_' or '-' (as BlueSky takes it)");
      if (const auto [it, fresh] = callsigns.emplace(f.callsign, i); !fresh) {
        problem("callsign", "callsign given twice (also aircraft " + std::to_string(it->second) + ")");
      }
    }
    const double cas_kts = f.cas_kts.value_or(s.aircraft.initial_cas_kts);
    if (f.cas_kts && !(cas_kts >= s.aircraft.min_cas_kts && cas_kts <= s.aircraft.max_cas_kts)) {
      problem("cas_kts", "must lie within [min_cas_kts, max_cas_kts] = [" + Checker::fmt(s.aircraft.min_cas_kts) +
                             ", " + Checker::fmt(s.aircraft.max_cas_kts) + "] kt, got " + Checker::fmt(cas_kts));
    }
    const auto route = route_index.find(f.route);
    if (route == route_index.end()) {
      problem("route", "unknown route '" + f.route + "' (known: " + known_routes + ")");
      continue;
    }
    // Out of order or out of range is reported above; the spacing needs both fixed.
    if (!altitude_ok || !std::isfinite(f.t_s) || f.t_s < 0.0 || (i > 0 && f.t_s < schedule[i - 1].t_s)) continue;
    const double tas_mps = isa::cas_to_tas(units::kts_to_mps(cas_kts), altitude_m);
    if (const auto p = previous_on_route.find(route->second); p != previous_on_route.end()) {
      // The previous aircraft has flown this far from the route's start when this one is created.
      const double gap_nm = units::m_to_nm((f.t_s - p->second.t_s) * p->second.tas_mps);
      if (gap_nm < s.separation.los_nm) {
        problem("t_s", "created " + Checker::fmt(gap_nm) + " nm behind " + name_of(p->second.index) + " (t_s " +
                           Checker::fmt(p->second.t_s) + ") on route " + f.route +
                           ", closer than the separation minimum (" + Checker::fmt(s.separation.los_nm) + " nm)");
      }
    }
    previous_on_route[route->second] = {i, f.t_s, tas_mps};
  }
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
  if (!t.schedule.empty()) {
    c.require(t.total_aircraft == static_cast<int>(t.schedule.size()), "traffic.total_aircraft",
              "does not apply with traffic.schedule (" + std::to_string(t.schedule.size()) + " aircraft)");
    check_schedule(c, s);
  }
  c.require(!t.schedule.empty() || t.total_aircraft >= static_cast<int>(s.routes.size()) || s.routes.empty(),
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
