#include "airspace_sim/scenario/bluesky_scn.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/validate.h"
#include "airspace_sim/util/format.h"

namespace atc {
namespace {

struct Waypoint {
  LatLon position;
  std::string name;  // empty for a lat,lon waypoint
  int line = 0;
  int defined = 0;   // DEFWPT order, 1-based; 0 for a lat,lon waypoint
};

/// A route found in the file, before it is named.
struct FoundRoute {
  LatLon start, exit;
  std::string exit_name;  // the last waypoint's name, if it has one
  int defined = 0;        // that waypoint's DEFWPT order
  std::vector<std::size_t> flights;  // indices into the schedule
};

struct Flight {
  int line = 0;
  double t_s = 0.0;
  std::string callsign;  // as written
  LatLon start;
  std::vector<Waypoint> waypoints;
  std::string type;
  double altitude_ft = 0;
  double cas_kts = 0;
};

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

/// Splits BlueSky arguments: commas and blanks both separate.
std::vector<std::string> split_args(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text) {
    if (ch == ',' || std::isspace(static_cast<unsigned char>(ch))) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool is_number(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

class Importer {
 public:
  explicit Importer(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& message) {
    throw ScenarioError({{source_, line, 0, "", message}});
  }

  double number(const std::string& s, int line, const char* what) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
      fail(line, std::string("bad ") + what + " '" + s + "'");
    }
    return v;
  }

  /// BlueSky's time stamp "HH:MM:SS.ss" in seconds.
  double time_stamp(const std::string& text, int line) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ':')) parts.push_back(part);
    if (parts.size() != 3) fail(line, "bad time stamp '" + text + "': expected HH:MM:SS.ss before '>'");
    const double h = number(parts[0], line, "hours of the time stamp");
    const double m = number(parts[1], line, "minutes of the time stamp");
    const double s = number(parts[2], line, "seconds of the time stamp");
    if (h < 0 || m < 0 || s < 0) fail(line, "negative time stamp '" + text + "'");
    return 3600.0 * h + 60.0 * m + s;
  }

  double altitude_ft(const std::string& s, int line) {
    const std::string u = upper(s);
    if (u.rfind("FL", 0) == 0) return 100.0 * number(u.substr(2), line, "flight level");
    return number(u, line, "altitude");
  }

  void command(double t_s, const std::string& cmd, const std::vector<std::string>& args, int line) {
    if (cmd == "CRE") {
      if (args.size() < 7) fail(line, "CRE needs acid,type,lat,lon,hdg,alt,spd");
      Flight f;
      f.line = line;
      f.t_s = t_s;
      f.callsign = args[0];
      f.type = args[1];
      f.start = {number(args[2], line, "latitude"), number(args[3], line, "longitude")};
      f.altitude_ft = altitude_ft(args[5], line);
      f.cas_kts = number(args[6], line, "speed");
      if (f.cas_kts < 1.0) fail(line, "speed given as Mach; only CAS in knots is supported");
      if (flights_.contains(upper(args[0]))) fail(line, "aircraft " + args[0] + " created twice");
      order_.push_back(upper(args[0]));
      flights_[upper(args[0])] = f;
      if (args.size() > 7) ++ignored_["CRE arguments after the speed"];
    } else if (cmd == "DEFWPT") {
      if (args.size() < 3) fail(line, "DEFWPT needs name,lat,lon");
      const int defined = static_cast<int>(waypoints_.size()) + 1;
      waypoints_[upper(args[0])] = {{number(args[1], line, "latitude"), number(args[2], line, "longitude")}, args[0],
                                    line, defined};
      if (args.size() > 3) ++ignored_["DEFWPT waypoint types"];
    } else if (cmd == "ADDWPT") {
      if (args.size() < 2) fail(line, "ADDWPT needs acid and a waypoint (lat,lon or a DEFWPT name)");
      auto it = flights_.find(upper(args[0]));
      if (it == flights_.end()) fail(line, "ADDWPT for unknown aircraft " + args[0]);
      std::size_t rest = 2;
      Waypoint w;
      if (is_number(args[1])) {
        if (args.size() < 3) fail(line, "ADDWPT " + args[0] + ": a latitude without a longitude");
        w = {{number(args[1], line, "latitude"), number(args[2], line, "longitude")}, "", line};
        rest = 3;
      } else {
        const auto named = waypoints_.find(upper(args[1]));
        if (named == waypoints_.end()) {
          fail(line, "waypoint '" + args[1] + "' is not defined by an earlier DEFWPT (BlueSky's navigation "
                     "database is not known here: give lat,lon or DEFWPT it)");
        }
        w = named->second;
        w.line = line;
      }
      it->second.waypoints.push_back(w);
      if (args.size() > rest) ++ignored_["ADDWPT altitude/speed constraints"];
    } else {
      ++ignored_[cmd];
    }
  }

  Scenario finish() {
    if (order_.empty()) fail(0, "no CRE command: the file defines no aircraft");
    Scenario s;
    s.source = source_;
    s.name = std::filesystem::path(source_).stem().string();
    s.description = "imported from BlueSky scenario " + source_;
    const Flight& first = flights_[order_.front()];
    s.aircraft.type = first.type;
    s.aircraft.altitude_ft = first.altitude_ft;
    s.aircraft.initial_cas_kts = first.cas_kts;
    std::vector<ScheduledFlight> schedule;
    for (const std::string& id : order_) {
      const Flight& f = flights_[id];
      if (f.waypoints.empty()) fail(f.line, "aircraft " + f.callsign + " has no ADDWPT: no route");
      if (f.altitude_ft != first.altitude_ft || f.type != first.type) {
        fail(f.line, "aircraft " + f.callsign + " differs in type or altitude from " + first.callsign +
                         "; a scenario has one aircraft type and altitude");
      }
      route_of(f).flights.push_back(schedule.size());
      ScheduledFlight entry{f.t_s, "", f.callsign, std::nullopt, source_, f.line};
      if (f.cas_kts != first.cas_kts) entry.cas_kts = f.cas_kts;
      schedule.push_back(entry);
    }
    // Routes ending at named waypoints come in the order those were defined
    // (an exported file's order), the others after them as they appeared.
    std::stable_sort(found_.begin(), found_.end(), [](const FoundRoute& a, const FoundRoute& b) {
      return (a.defined > 0) != (b.defined > 0) ? a.defined > 0 : a.defined < b.defined;
    });
    for (const FoundRoute& r : found_) {
      std::string name = r.exit_name.empty() ? "r" + std::to_string(s.routes.size()) : r.exit_name;
      const auto taken = [&](const std::string& n) {
        return std::any_of(s.routes.begin(), s.routes.end(), [&](const RouteSpec& x) { return x.name == n; });
      };
      if (taken(name)) name += "_" + std::to_string(s.routes.size());
      s.routes.push_back({name, r.start, r.exit});
      for (std::size_t i : r.flights) schedule[i].route = name;
    }
    // Ids follow the creation times; a file need not list them in order.
    std::stable_sort(schedule.begin(), schedule.end(),
                     [](const ScheduledFlight& a, const ScheduledFlight& b) { return a.t_s < b.t_s; });
    s.traffic.schedule = std::move(schedule);
    s.traffic.total_aircraft = static_cast<int>(s.traffic.schedule.size());

    const double dt = s.timing.integration_step_s;
    int off_grid = 0;
    for (const ScheduledFlight& f : s.traffic.schedule) off_grid += std::abs(f.t_s / dt - std::round(f.t_s / dt)) > 1e-9;
    std::string routes;
    for (const RouteSpec& r : s.routes) routes += (routes.empty() ? "" : ", ") + r.name;
    s.import_notes.push_back(fmt("%s: %zu aircraft on %zu routes (%s), created at their CRE times (%.2f-%.2f s)",
                                 source_.c_str(), s.traffic.schedule.size(), s.routes.size(), routes.c_str(),
                                 s.traffic.schedule.front().t_s, s.traffic.schedule.back().t_s));
    if (off_grid > 0) {
      s.import_notes.push_back(fmt("%s: %d creation times rounded to the %g s integration step", source_.c_str(),
                                   off_grid, dt));
    }
    if (!ignored_.empty()) {
      std::vector<std::pair<std::string, int>> counts(ignored_.begin(), ignored_.end());
      std::stable_sort(counts.begin(), counts.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      std::string list;
      for (const auto& [what, n] : counts) list += (list.empty() ? "" : ", ") + std::to_string(n) + " x " + what;
      s.import_notes.push_back(source_ + ": ignored: " + list);
    }
    std::vector<Diagnostic> problems = check_scenario(s);
    for (Diagnostic& d : problems) {
      if (d.file.empty()) d.file = source_;
    }
    if (!problems.empty()) throw ScenarioError(problems);
    return s;
  }

 private:
  /// The route `f` flies, added if it is new.
  FoundRoute& route_of(const Flight& f) {
    const Waypoint& last = f.waypoints.back();
    const LatLon exit = last.position;
    // Intermediate waypoints must lie on the straight line (within 1 nm).
    const LocalProjection proj(f.start);
    const Eigen::Vector2d e = proj.to_local_m(exit);
    for (std::size_t k = 0; k + 1 < f.waypoints.size(); ++k) {
      const Eigen::Vector2d w = proj.to_local_m(f.waypoints[k].position);
      const double cross = std::abs(e.x() * w.y() - e.y() * w.x()) / std::max(e.norm(), 1.0);
      if (cross > units::nm_to_m(1.0)) {
        fail(f.waypoints[k].line, "waypoint of " + f.callsign + " is " + std::to_string(units::m_to_nm(cross)) +
                                      " nm off the straight route; only straight routes are supported");
      }
    }
    for (FoundRoute& r : found_) {
      if (std::abs(r.start.lat_deg - f.start.lat_deg) < 1e-4 && std::abs(r.start.lon_deg - f.start.lon_deg) < 1e-4 &&
          std::abs(r.exit.lat_deg - exit.lat_deg) < 1e-4 && std::abs(r.exit.lon_deg - exit.lon_deg) < 1e-4) {
        return r;
      }
    }
    found_.push_back({f.start, exit, last.name, last.defined, {}});
    return found_.back();
  }

  std::string source_;
  std::map<std::string, Flight> flights_;  // by upper-case callsign
  std::vector<std::string> order_;
  std::map<std::string, Waypoint> waypoints_;  // DEFWPT, by upper-case name
  std::map<std::string, int> ignored_;         // command (or part) -> times
  std::vector<FoundRoute> found_;
};

}  // namespace

Scenario import_bluesky_scn(std::string_view text, const std::string& source) {
  Importer importer(source);
  std::istringstream in{std::string(text)};
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    double t_s = 0.0;  // a command without a time stamp runs at the start
    if (const auto gt = raw.find('>'); gt != std::string::npos) {
      std::string stamp = raw.substr(0, gt);
      stamp.erase(0, stamp.find_first_not_of(" \t"));
      stamp.erase(stamp.find_last_not_of(" \t") + 1);
      if (!stamp.empty()) t_s = importer.time_stamp(stamp, line);
      raw.erase(0, gt + 1);
    }
    const std::vector<std::string> words = split_args(raw);
    if (words.empty()) continue;
    importer.command(t_s, upper(words[0]), {words.begin() + 1, words.end()}, line);
  }
  return importer.finish();
}

Scenario import_bluesky_scn_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({{path, 0, 0, "", "cannot open the file"}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  return import_bluesky_scn(buffer.str(), path);
}

}  // namespace atc
