#include "airspace_sim/scenario/scenario_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "airspace_sim/scenario/bluesky_scn.h"
#include "airspace_sim/scenario/density.h"
#include "airspace_sim/scenario/on_los.h"
#include "airspace_sim/scenario/procedural.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/schedule_csv.h"
#include "airspace_sim/scenario/synthetic.h"
#include "airspace_sim/scenario/validate.h"
#include "airspace_sim/scenario/yaml_reader.h"
#include "airspace_sim/util/data_dir.h"

namespace atc {
namespace {

void read_point(YamlReader& r, const YAML::Node& map, const std::string& field, const char* key, LatLon& out,
                bool required) {
  const YAML::Node n = map[key];
  const std::string path = YamlReader::join(field, key);
  if (!n) {
    if (required) r.error(map, path, "missing (required): {lat_deg: ..., lon_deg: ...}");
    return;
  }
  if (!r.expect_map(n, path, {"lat_deg", "lon_deg"})) return;
  r.read(n, path, "lat_deg", out.lat_deg, true);
  r.read(n, path, "lon_deg", out.lon_deg, true);
}

/// traffic.schedule: a list of {t_s, route, callsign, cas_kts}, or the name
/// of a CSV file (schedule_csv.h) relative to the scenario file.
void read_schedule(YamlReader& r, const YAML::Node& traffic, Scenario& s) {
  const YAML::Node n = traffic["schedule"];
  if (n.IsScalar()) {
    namespace fs = std::filesystem;
    fs::path csv(n.Scalar());
    if (csv.is_relative()) csv = fs::path(r.source()).parent_path() / csv;
    try {
      s.traffic.schedule = load_schedule_csv(csv.string());
    } catch (const ScenarioError& e) {
      for (const Diagnostic& d : e.diagnostics()) r.diagnostics().push_back(d);
    }
    return;
  }
  if (!n.IsSequence() || n.size() == 0) {
    r.error(n, "traffic.schedule", "expected a list of {t_s: ..., route: ...} or the name of a CSV file");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string field = "traffic.schedule[" + std::to_string(i) + "]";
    ScheduledFlight f;
    if (r.expect_map(n[i], field, {"t_s", "route", "callsign", "cas_kts"})) {
      r.read(n[i], field, "t_s", f.t_s, true);
      r.read(n[i], field, "route", f.route, true);
      r.read(n[i], field, "callsign", f.callsign);
      if (n[i]["cas_kts"]) {
        double cas = 0.0;
        r.read(n[i], field, "cas_kts", cas);
        f.cas_kts = cas;
      }
    }
    s.traffic.schedule.push_back(std::move(f));
  }
}

Scenario from_yaml(const YAML::Node& root, YamlReader& r) {
  Scenario s;
  s.source = r.source();
  if (!r.expect_map(root, "", {"name", "description", "routes", "centre", "aircraft", "traffic",
                               "timing", "separation"})) {
    return s;
  }
  r.read(root, "", "name", s.name, true);
  r.read(root, "", "description", s.description);

  const YAML::Node routes = root["routes"];
  if (!routes) {
    r.error(root, "routes", "missing (required): a list of routes with name, start and exit");
  } else if (!routes.IsSequence()) {
    r.error(routes, "routes", "expected a list of routes");
  } else {
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const std::string field = "routes[" + std::to_string(i) + "]";
      RouteSpec route;
      if (r.expect_map(routes[i], field, {"name", "start", "exit"})) {
        r.read(routes[i], field, "name", route.name, true);
        read_point(r, routes[i], field, "start", route.start, true);
        read_point(r, routes[i], field, "exit", route.exit, true);
      }
      s.routes.push_back(route);
    }
  }
  if (root["centre"]) {
    LatLon c;
    read_point(r, root, "", "centre", c, true);
    s.centre = c;
  }
  if (const YAML::Node a = root["aircraft"];
      a && r.expect_map(a, "aircraft", {"type", "altitude_ft", "initial_cas_kts", "min_cas_kts",
                                        "max_cas_kts", "accel_mps2"})) {
    r.read(a, "aircraft", "type", s.aircraft.type);
    r.read(a, "aircraft", "altitude_ft", s.aircraft.altitude_ft);
    r.read(a, "aircraft", "initial_cas_kts", s.aircraft.initial_cas_kts);
    r.read(a, "aircraft", "min_cas_kts", s.aircraft.min_cas_kts);
    r.read(a, "aircraft", "max_cas_kts", s.aircraft.max_cas_kts);
    r.read(a, "aircraft", "accel_mps2", s.aircraft.accel_mps2);
  }
  if (const YAML::Node t = root["traffic"];
      t && r.expect_map(t, "traffic", {"total_aircraft", "density", "interarrival", "schedule"})) {
    if (t["schedule"]) {
      read_schedule(r, t, s);
      // A schedule says which aircraft fly: nothing else may.
      for (const char* key : {"total_aircraft", "density", "interarrival"}) {
        if (t[key]) r.error(t[key], std::string("traffic.") + key, "does not apply with traffic.schedule: give one or the other");
      }
    }
    r.read(t, "traffic", "total_aircraft", s.traffic.total_aircraft);
    r.read(t, "traffic", "density", s.traffic.density);
    const YAML::Node ia = t["interarrival"];
    if (s.traffic.density == "custom") {
      if (!ia) {
        r.error(t, "traffic.interarrival", "missing: density 'custom' needs {min_s: ..., max_s: ...}");
      } else if (r.expect_map(ia, "traffic.interarrival", {"min_s", "max_s"})) {
        r.read(ia, "traffic.interarrival", "min_s", s.traffic.interarrival.min_s, true);
        r.read(ia, "traffic.interarrival", "max_s", s.traffic.interarrival.max_s, true);
      }
    } else if (auto preset = density_preset(s.traffic.density)) {
      s.traffic.interarrival = *preset;
      if (ia) r.error(ia, "traffic.interarrival", "only allowed with density: custom");
    } else {
      r.error(t["density"], "traffic.density",
              "unknown density '" + s.traffic.density + "' (known: default, high, low, custom)");
    }
  }
  if (!s.traffic.schedule.empty()) s.traffic.total_aircraft = static_cast<int>(s.traffic.schedule.size());
  if (const YAML::Node tm = root["timing"];
      tm && r.expect_map(tm, "timing", {"decision_interval_s", "integration_step_s"})) {
    r.read(tm, "timing", "decision_interval_s", s.timing.decision_interval_s);
    r.read(tm, "timing", "integration_step_s", s.timing.integration_step_s);
  }
  if (const YAML::Node sp = root["separation"];
      sp && r.expect_map(sp, "separation", {"los_nm", "exit_nm", "lookahead_s", "on_los"})) {
    r.read(sp, "separation", "los_nm", s.separation.los_nm);
    r.read(sp, "separation", "exit_nm", s.separation.exit_nm);
    r.read(sp, "separation", "lookahead_s", s.separation.lookahead_s);
    std::string on_los;
    r.read(sp, "separation", "on_los", on_los);
    if (sp["on_los"]) {
      if (const auto v = on_los_from_name(on_los)) {
        s.separation.on_los = *v;
      } else {
        r.error(sp["on_los"], "separation.on_los", "unknown handling '" + on_los + "' (known: remove, continue)");
      }
    }
  }
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

Scenario parse_scenario_yaml(std::string_view text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ScenarioError({{source, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg}});
  }
  YamlReader reader(source);
  if (!root || root.IsNull()) {
    throw ScenarioError({{source, 0, 0, "", "the file is empty"}});
  }
  Scenario s = from_yaml(root, reader);
  if (reader.diagnostics().empty()) {
    for (Diagnostic d : check_scenario(s)) {
      if (d.file.empty()) {  // a schedule's CSV file names its own lines
        d.file = source;
        reader.attach_location(d);
      }
      reader.diagnostics().push_back(d);
    }
  }
  if (!reader.diagnostics().empty()) throw ScenarioError(reader.diagnostics());
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({{path, 0, 0, "", "cannot open the file"}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ScenarioError({{path, 0, 0, "", "cannot read the file"}});
  return parse_scenario_yaml(buffer.str(), path);
}

std::string scenario_directory() {
  return data_path(DataItem::kScenarios);
}

Scenario load_scenario(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  std::string key = lower(name_or_path);
  if (key.rfind("steady:", 0) == 0) {
    char* end = nullptr;
    const long n = std::strtol(key.c_str() + 7, &end, 10);
    double length_nm = 400.0;
    if (*end == ':') length_nm = std::strtod(end + 1, &end);
    if (*end != '\0' || n <= 0) {
      throw ScenarioError({{"", 0, 0, "case", "expected steady:N or steady:N:LEN_NM, got '" + name_or_path + "'"}});
    }
    return steady_traffic_scenario(static_cast<int>(n), length_nm);
  }
  if (key.rfind("procedural:", 0) == 0) {
    // procedural:I (generator seed 1) or procedural:S:I, see procedural.h.
    const auto number = [&](const char* p, char** end) { return std::strtoull(p, end, 10); };
    char* end = nullptr;
    const char* p = key.c_str() + 11;
    std::uint64_t seed = 1, index = number(p, &end);
    if (*end == ':' && end != p) {
      seed = index;
      p = end + 1;
      index = number(p, &end);
    }
    if (*end != '\0' || end == p || !std::isdigit(static_cast<unsigned char>(*p))) {
      throw ScenarioError({{"", 0, 0, "case", "expected procedural:I or procedural:SEED:I, got '" + name_or_path + "'"}});
    }
    return procedural_sector(seed, index, evaluation_signatures());
  }
  if (key.size() == 1 && key[0] >= 'a' && key[0] <= 'z') key = "case_" + key;
  const fs::path shipped = fs::path(scenario_directory()) / (key + ".yaml");
  if (key.rfind("case_", 0) == 0 && fs::exists(shipped)) return load_scenario_file(shipped.string());
  if (fs::exists(name_or_path)) {
    if (fs::path(name_or_path).extension() == ".scn") return import_bluesky_scn_file(name_or_path);
    return load_scenario_file(name_or_path);
  }
  std::string known;
  if (fs::is_directory(scenario_directory())) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(scenario_directory())) {
      if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  }
  throw ScenarioError({{"", 0, 0, "case",
                        "'" + name_or_path + "' is neither a shipped case (" + known +
                            ") nor an existing scenario file"}});
}

}  // namespace atc
