#include "tools/view/replay_run.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "airspace_sim/geo/isa.h"
#include "airspace_sim/geo/units.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/data_dir.h"
#include "tools/view/conflicts.h"

namespace atc::view {
namespace {

namespace fs = std::filesystem;

/// One parsed data line: the fields between commas, spaces trimmed.
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  return out;
}

class LineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double number(const std::string& f, const char* what) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || p != f.data() + f.size() || !std::isfinite(v)) {
    throw LineError(std::string(what) + " is not a number: '" + f.substr(0, 40) + "'");
  }
  return v;
}

std::int64_t whole(const std::string& f, const char* what) {
  std::int64_t v = 0;
  const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || p != f.data() + f.size() || v < 0) {
    throw LineError(std::string(what) + " is not a whole number >= 0: '" + f.substr(0, 40) + "'");
  }
  return v;
}

/// Calls `row(fields)` for every data line of `path` (after "# " comments
/// and the column header `header`); errors name path:line.
template <typename Row>
void read_csv(const std::string& path, const std::string& header, std::size_t columns, Row row) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  int n = 0;
  bool header_seen = header.empty();
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      if (line != header) throw std::runtime_error(path + ":" + std::to_string(n) + ": expected the header '" + header + "'");
      header_seen = true;
      continue;
    }
    const std::vector<std::string> f = split_fields(line);
    if (f.size() != columns) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + std::to_string(f.size()) + " fields, expected " +
                               std::to_string(columns));
    }
    try {
      row(f);
    } catch (const LineError& e) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  if (!header_seen) throw std::runtime_error(path + ": no header line '" + header + "'");
}

struct Point {
  std::uint32_t id;
  int route;
  double x_nm, y_nm, tas_kts;
};

std::shared_ptr<const Sector> replay_sector(const std::string& dir, const std::string& scenario, std::string& policy,
                                            std::string& surveillance, std::string& tool) {
  std::string source = scenario;
  const std::string summary = dir + "/summary.json";
  if (std::ifstream in(summary); in) {
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw std::runtime_error(summary + ": not valid JSON");
    policy = j.value("/policy/name"_json_pointer, std::string());
    surveillance = j.value("surveillance", std::string());
    tool = j.value("tool", std::string());
    if (source.empty()) source = j.value("/scenario/source"_json_pointer, std::string());
  } else if (source.empty()) {
    throw std::runtime_error(summary + ": cannot be read, and no --case says which sector the run flew");
  }
  // A shipped scenario is recorded relative to the project's root
  // (display_path.h): look for it in the data directory, installed or not.
  constexpr std::string_view kShipped = "airspace_sim/scenarios/";
  if (!fs::exists(source) && source.starts_with(kShipped)) {
    source = data_path(DataItem::kScenarios) + "/" + source.substr(kShipped.size());
  }
  return std::make_shared<const Sector>(load_scenario(source));
}

Advisory advisory_from(double tas_kts, double next_tas_kts) {
  const double d = next_tas_kts - tas_kts;
  if (d > 0.05) return Advisory::kSpeedUp;
  if (d < -0.05) return Advisory::kSlowDown;
  return Advisory::kHold;
}

}  // namespace

ReplayRun load_replay_run(const std::string& dir, const std::string& scenario) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a run directory");
  ReplayRun run;
  run.dir = dir;
  run.sector = replay_sector(dir, scenario, run.policy, run.surveillance, run.tool);
  const Sector& sector = *run.sector;

  const std::string tracks = dir + "/tracks.csv";
  if (!fs::exists(tracks)) throw std::runtime_error(tracks + ": not found (a run records it with --record-tracks)");
  std::map<int, std::map<std::int64_t, std::vector<Point>>> points;  // sim -> step -> points
  read_csv(tracks, "sim,step,aircraft,route,x_nm,y_nm,lat_deg,lon_deg,tas_kts", 9, [&](const auto& f) {
    const std::int64_t sim = whole(f[0], "sim");
    const std::int64_t route = whole(f[3], "route");
    if (sim > 1000000) throw LineError("sim " + f[0] + " out of range");
    if (route >= sector.routes().size()) {
      throw LineError("route " + f[3] + " is not a route of " + sector.scenario().name + " (" +
                      std::to_string(sector.routes().size()) + " routes): the run flew another sector (--case)");
    }
    points[static_cast<int>(sim)][whole(f[1], "step")].push_back(
        {static_cast<std::uint32_t>(whole(f[2], "aircraft")), static_cast<int>(route), number(f[4], "x_nm"),
         number(f[5], "y_nm"), number(f[8], "tas_kts")});
  });
  if (points.empty()) throw std::runtime_error(tracks + ": no track points");

  std::map<int, std::vector<ShownLoss>> losses;
  const std::string violations = dir + "/separation_violations.log";
  if (fs::exists(violations)) {
    read_csv(violations, "", 10, [&](const auto& f) {
      ShownLoss l;
      const int sim = static_cast<int>(whole(f[1], "sim"));
      l.step = whole(f[2], "step");
      l.a = static_cast<std::uint32_t>(whole(f[3], "aircraft a"));
      l.b = static_cast<std::uint32_t>(whole(f[4], "aircraft b"));
      l.dist_nm = number(f[5], "distance");
      const Eigen::Vector2d a = sector.projection().to_local_m({number(f[6], "lat a"), number(f[7], "lon a")});
      const Eigen::Vector2d b = sector.projection().to_local_m({number(f[8], "lat b"), number(f[9], "lon b")});
      l.x_a_nm = units::m_to_nm(a.x());
      l.y_a_nm = units::m_to_nm(a.y());
      l.x_b_nm = units::m_to_nm(b.x());
      l.y_b_nm = units::m_to_nm(b.y());
      losses[sim].push_back(l);
    });
  }
  std::map<int, std::vector<double>> exit_times;  // sim -> end_t_s of every exited aircraft
  const std::string aircraft = dir + "/aircraft.csv";
  if (fs::exists(aircraft)) {
    read_csv(aircraft, "sim,aircraft,route,spawn_t_s,end_t_s,outcome,speed_changes,holds_forced", 8, [&](const auto& f) {
      if (f[5] == "exited") exit_times[static_cast<int>(whole(f[0], "sim"))].push_back(number(f[4], "end_t_s"));
    });
  }

  const double altitude_m = units::ft_to_m(sector.scenario().aircraft.altitude_ft);
  const double dt = sector.decision_interval_s();
  for (const auto& [sim, steps] : points) {
    ReplaySimulation rs;
    rs.sim = sim;
    rs.first_step = steps.begin()->first;
    const std::int64_t last = steps.rbegin()->first;
    std::vector<ShownLoss>& sim_losses = losses[sim];
    for (const ShownLoss& l : sim_losses) rs.loss_steps.push_back(l.step);
    const std::vector<double>& exits = exit_times[sim];
    for (std::int64_t step = rs.first_step; step <= last; ++step) {
      SceneFrame f;
      f.sim = sim;
      f.step = step;
      f.t_s = static_cast<double>(step) * dt;
      const auto here = steps.find(step);
      const auto previous = steps.find(step - 1);
      std::vector<MovingAircraft> moving;
      if (here != steps.end()) {
        for (const Point& p : here->second) {
          ShownAircraft a;
          a.id = p.id;
          a.route = p.route;
          a.x_nm = p.x_nm;
          a.y_nm = p.y_nm;
          a.heading_deg = sector.routes().route(p.route).heading_deg;
          const double tas_mps = units::kts_to_mps(p.tas_kts);
          a.cas_kts = units::mps_to_kts(isa::tas_to_cas(tas_mps, altitude_m));
          a.advisory = Advisory::kHold;  // its first report: it flies its entry speed
          if (previous != steps.end()) {
            for (const Point& q : previous->second) {
              if (q.id == p.id) a.advisory = advisory_from(q.tas_kts, p.tas_kts);
            }
          }
          f.aircraft.push_back(a);
          moving.push_back({p.id, {units::nm_to_m(p.x_nm), units::nm_to_m(p.y_nm)}, velocity_mps(a.heading_deg, tas_mps)});
        }
      }
      std::sort(f.aircraft.begin(), f.aircraft.end(), [](const auto& x, const auto& y) { return x.id < y.id; });
      f.conflicts = predicted_conflicts(moving, sector.los_radius_m(), sector.scenario().separation.lookahead_s);
      for (const ShownLoss& l : sim_losses) {
        if (l.step <= step) f.losses.push_back(l);
      }
      f.exits = static_cast<int>(std::count_if(exits.begin(), exits.end(), [&](double t) { return t <= f.t_s; }));
      if (step == last) f.phase = "finished";
      rs.frames.push_back(std::move(f));
    }
    run.simulations.push_back(std::move(rs));
  }
  return run;
}

}  // namespace atc::view
