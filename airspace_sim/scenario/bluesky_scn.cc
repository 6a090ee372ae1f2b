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

namespace atc {
namespace {

struct Flight {
  int line = 0;
  LatLon start;
  std::vector<std::pair<LatLon, int>> waypoints;  // position, line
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

  double altitude_ft(const std::string& s, int line) {
    const std::string u = upper(s);
    if (u.rfind("FL", 0) == 0) return 100.0 * number(u.substr(2), line, "flight level");
    return number(u, line, "altitude");
  }

  void command(const std::string& cmd, const std::vector<std::string>& args, int line) {
    if (cmd == "CRE") {
      if (args.size() < 7) fail(line, "CRE needs acid,type,lat,lon,hdg,alt,spd");
      Flight f;
      f.line = line;
      f.type = args[1];
      f.start = {number(args[2], line, "latitude"), number(args[3], line, "longitude")};
      f.altitude_ft = altitude_ft(args[5], line);
      f.cas_kts = number(args[6], line, "speed");
      if (f.cas_kts < 1.0) fail(line, "speed given as Mach; only CAS in knots is supported");
      if (flights_.contains(upper(args[0]))) fail(line, "aircraft " + args[0] + " created twice");
      order_.push_back(upper(args[0]));
      flights_[upper(args[0])] = f;
    } else if (cmd == "ADDWPT") {
      if (args.size() < 3) fail(line, "ADDWPT needs acid lat,lon");
      auto it = flights_.find(upper(args[0]));
      if (it == flights_.end()) fail(line, "ADDWPT for unknown aircraft " + args[0]);
      it->second.waypoints.push_back(
          {{number(args[1], line, "latitude"), number(args[2], line, "longitude")}, line});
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
    for (const std::string& id : order_) {
      const Flight& f = flights_[id];
      if (f.waypoints.empty()) fail(f.line, "aircraft " + id + " has no ADDWPT: no route");
      if (f.altitude_ft != first.altitude_ft || f.cas_kts != first.cas_kts || f.type != first.type) {
        fail(f.line, "aircraft " + id + " differs in type, altitude or speed from " + order_.front() +
                         "; a scenario has one aircraft type, altitude and initial speed");
      }
      const LatLon exit = f.waypoints.back().first;
      // Intermediate waypoints must lie on the straight line (within 1 nm).
      const LocalProjection proj(f.start);
      const Eigen::Vector2d e = proj.to_local_m(exit);
      for (std::size_t k = 0; k + 1 < f.waypoints.size(); ++k) {
        const Eigen::Vector2d w = proj.to_local_m(f.waypoints[k].first);
        const double cross = std::abs(e.x() * w.y() - e.y() * w.x()) / std::max(e.norm(), 1.0);
        if (cross > units::nm_to_m(1.0)) {
          fail(f.waypoints[k].second, "waypoint of " + id + " is " +
                                          std::to_string(units::m_to_nm(cross)) +
                                          " nm off the straight route; only straight routes are supported");
        }
      }
      const bool known = std::any_of(s.routes.begin(), s.routes.end(), [&](const RouteSpec& r) {
        return std::abs(r.start.lat_deg - f.start.lat_deg) < 1e-4 &&
               std::abs(r.start.lon_deg - f.start.lon_deg) < 1e-4 &&
               std::abs(r.exit.lat_deg - exit.lat_deg) < 1e-4 &&
               std::abs(r.exit.lon_deg - exit.lon_deg) < 1e-4;
      });
      if (!known) s.routes.push_back({"r" + std::to_string(s.routes.size()), f.start, exit});
    }
    std::vector<Diagnostic> problems = check_scenario(s);
    for (Diagnostic& d : problems) d.file = source_;
    if (!problems.empty()) throw ScenarioError(problems);
    return s;
  }

 private:
  std::string source_;
  std::map<std::string, Flight> flights_;
  std::vector<std::string> order_;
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
    if (const auto gt = raw.find('>'); gt != std::string::npos) raw.erase(0, gt + 1);
    const std::vector<std::string> words = split_args(raw);
    if (words.empty()) continue;
    importer.command(upper(words[0]), {words.begin() + 1, words.end()}, line);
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
