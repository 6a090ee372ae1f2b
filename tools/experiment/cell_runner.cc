#include "tools/experiment/cell_runner.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/display_path.h"
#include "airspace_sim/util/parallel_for.h"
#include "doda/catalog/policy_options.h"
#include "doda/nn/model_file.h"
#include "idl/wire/qos_profile.h"
#include "supervisor/process/child_process.h"
#include "tools/experiment/fingerprint.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Sector> sector_of(const Cell& c) {
  return std::make_shared<const Sector>(
      apply_overrides(load_scenario(c.scenario), ScenarioOverrides{c.density, std::nullopt, std::nullopt}));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  return out;
}

}  // namespace

CellRunner::CellRunner(const ExperimentSpec& spec, std::string out_dir, int jobs, EventLoop& loop)
    : spec_(spec), out_dir_(std::move(out_dir)), jobs_(std::max(1, jobs)), loop_(loop), stop_(loop.stop_flag()) {
  const std::string model =
      spec.policy_options.model_path.empty() ? nn::default_model_path() : spec.policy_options.model_path;
  model_id_ = fs::exists(model) ? nn::model_id(model) : "none";
}

std::string CellRunner::cell_dir(const Cell& cell) const { return out_dir_ + "/cells/" + cell.name(); }

std::string CellRunner::fingerprint(const Cell& cell) const {
  return numbers_fingerprint(spec_, cell, model_id_).dump();
}

std::string CellRunner::made_otherwise(const Cell& cell) const {
  const fs::path p = fs::path(cell_dir(cell)) / "cell.json";
  if (!fs::exists(p)) return "";
  const nlohmann::json j = nlohmann::json::parse(read_file(p.string()), nullptr, false);
  if (j.is_discarded()) return "cell.json: unreadable";
  return fingerprint_differences(j.value("fingerprint", ""), numbers_fingerprint(spec_, cell, model_id_));
}

std::optional<CellRecord> CellRunner::finished(const Cell& cell) const {
  const fs::path p = fs::path(cell_dir(cell)) / "cell.json";
  if (!fs::exists(p)) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(read_file(p.string()), nullptr, false);
  if (j.is_discarded() ||
      !fingerprint_differences(j.value("fingerprint", ""), numbers_fingerprint(spec_, cell, model_id_)).empty()) {
    return std::nullopt;
  }
  CellRecord r;
  r.cell = cell;
  r.policy_details = j.value("policy_details", "");
  r.surveillance = j.value("surveillance", "");
  r.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
  r.score = j.at("score").get<std::vector<double>>();
  r.los_events = j.at("los_events").get<std::vector<double>>();
  r.speed_changes = j.at("speed_changes").get<std::vector<double>>();
  r.flight_time_s = j.at("mean_flight_time_s").get<std::vector<double>>();
  return r;
}

std::optional<CellRecord> CellRunner::run(const Cell& cell, ProgressBar& bar) {
  if (auto done = finished(cell)) {
    bar.advance(spec_.simulations, cell.name() + " (done before)");
    return done;
  }
  fs::create_directories(cell_dir(cell));
  fs::remove(fs::path(cell_dir(cell)) / "cell.json");
  const bool ok = spec_.runtime == Runtime::kDistributed ? run_distributed(cell, bar) : run_in_process(cell, bar);
  if (!ok) return std::nullopt;
  CellRecord r = record_from_outputs(cell);
  nlohmann::ordered_json j;
  j["fingerprint"] = fingerprint(cell);
  j["made_with"] = made_with();
  j["policy_details"] = r.policy_details;
  j["surveillance"] = r.surveillance;
  j["seeds"] = r.seeds;
  j["score"] = r.score;
  j["los_events"] = r.los_events;
  j["speed_changes"] = r.speed_changes;
  j["mean_flight_time_s"] = r.flight_time_s;
  write_file_atomically(cell_dir(cell) + "/cell.json", j.dump() + "\n");  // last: marks the cell finished
  return r;
}

bool CellRunner::run_in_process(const Cell& cell, ProgressBar& bar) {
  const auto sector = sector_of(cell);
  PolicyOptions options = spec_.policy_options;
  options.name = cell.policy;
  const PolicyBundle policy = make_policy(options);
  EpisodeConfig config;
  config.observation = policy.observation;
  const std::string qos = profile_path(cell.profile);
  config.surveillance = wire::surveillance_from_profile(qos);
  std::vector<SimulationResult> results(static_cast<std::size_t>(spec_.simulations));
  std::vector<std::string> errors(results.size());
  std::vector<std::unique_ptr<Policy>> instances(static_cast<std::size_t>(std::max(1, jobs_)));  // one per worker
  // The pool runs beside the loop, which keeps watching for signals.
  std::atomic<bool> done{false};
  {
    std::jthread pool([&] {
      parallel_for(spec_.simulations, jobs_, [&](int worker, int i) {
        auto& instance = instances[static_cast<std::size_t>(worker)];
        if (!instance) instance = policy.factory();
        EpisodeConfig mine = config;
        mine.record_tracks = spec_.trajectories && i == 0;
        try {
          results[static_cast<std::size_t>(i)] =
              run_simulation(sector, spec_.seed + static_cast<std::uint64_t>(i), i, *instance, mine);
        } catch (const std::exception& e) {
          errors[static_cast<std::size_t>(i)] = e.what();
        }
        bar.advance(1, cell.name());
      }, &stop_);
      done.store(true);
      loop_.notify();
    });
    loop_.wait_until([&] { return done.load(); }, EventLoop::Clock::time_point::max());
  }
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error(cell.name() + ": " + e);
  }
  if (stop_.load()) return false;
  const RunDescription run{"atc_experiment " + spec_.name, cell.policy, policy.details,
                           describe(config.surveillance) + " (QoS " + display_path(qos) + ")", spec_.seed, spec_.simulations};
  write_run_outputs(cell_dir(cell), *sector, run, results);
  if (spec_.trajectories && !results.empty() && !results[0].tracks.empty()) {
    write_trajectory(out_dir_ + "/plots/trajectory_" + cell.name() + ".dat", *sector, results[0]);
  }
  return true;
}

void CellRunner::write_trajectory(const std::string& path, const Sector& sector, const SimulationResult& r) {
  std::string d = "# routes\n";
  const auto nm = [](double m) { return m / 1852.0; };
  char buf[128];
  for (const Route& route : sector.routes().routes()) {
    std::snprintf(buf, sizeof buf, "%.3f %.3f\n%.3f %.3f\n\n", nm(route.start_m.x()), nm(route.start_m.y()),
                  nm(route.exit_m.x()), nm(route.exit_m.y()));
    d += buf;
  }
  d += "\n# tracks: x_nm y_nm route_colour\n";
  std::map<AircraftId, std::vector<const TrackPoint*>> by_aircraft;
  for (const TrackPoint& p : r.tracks) by_aircraft[p.id].push_back(&p);
  for (const auto& [id, points] : by_aircraft) {
    for (const TrackPoint* p : points) {
      std::snprintf(buf, sizeof buf, "%.3f %.3f %d\n", nm(p->x_m), nm(p->y_m), p->route + 1);
      d += buf;
    }
    d += "\n";
  }
  d += "\n# losses of separation: x_nm y_nm\n";
  for (const SeparationEvent& e : r.violations) {
    for (const Eigen::Vector2d& p : {e.loss.position_a_m, e.loss.position_b_m}) {
      std::snprintf(buf, sizeof buf, "%.3f %.3f\n", nm(p.x()), nm(p.y()));
      d += buf;
    }
  }
  if (r.violations.empty()) d += "nan nan\n";  // gnuplot needs a non-empty block
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  write_file_atomically(path, d);
}

bool CellRunner::run_distributed(const Cell& cell, ProgressBar& bar) {
  PolicyOptions options = spec_.policy_options;
  options.name = cell.policy;
  const std::string supervisor = build_executable("supervisor/supervisor");
  std::vector<std::string> args{supervisor};
  for (const std::string& a : ScenarioChoice{cell.scenario, {cell.density, std::nullopt, std::nullopt}}.to_args()) {
    args.push_back(a);
  }
  for (const std::string& a : policy_args(options)) args.push_back(a);
  args.insert(args.end(), {"--sims", std::to_string(spec_.simulations), "--seed", std::to_string(spec_.seed),
                           "--domain", std::to_string(spec_.domain), "--qos", profile_path(cell.profile), "--out",
                           cell_dir(cell), "--quiet"});
  ChildProcess child(args, cell_dir(cell) + "/supervisor.log");
  // Its exit wakes the loop (SIGCHLD), as does a stop signal.
  if (!loop_.wait_until([&] { return child.poll(); }, EventLoop::Clock::time_point::max())) {
    child.stop(std::chrono::milliseconds(10000));
    return false;
  }
  if (!child.status()->ok()) {
    throw std::runtime_error(cell.name() + ": supervisor " + child.status()->describe() + " (see " + cell_dir(cell) +
                             "/supervisor.log)");
  }
  bar.advance(spec_.simulations, cell.name());
  return true;
}

CellRecord CellRunner::record_from_outputs(const Cell& cell) const {
  CellRecord r;
  r.cell = cell;
  std::ifstream in(cell_dir(cell) + "/simulations.csv");
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (line.rfind("# policy ", 0) == 0) r.policy_details = line.substr(9);
    if (line.rfind("# surveillance ", 0) == 0) r.surveillance = line.substr(15);
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const std::vector<std::string> v = split(line);
    const auto col = [&](const char* name) {
      const auto it = std::find(header.begin(), header.end(), name);
      if (it == header.end() || static_cast<std::size_t>(it - header.begin()) >= v.size()) {
        throw std::runtime_error(cell.name() + ": simulations.csv lacks column " + name);
      }
      return v[static_cast<std::size_t>(it - header.begin())];
    };
    r.seeds.push_back(std::stoull(col("seed")));
    r.score.push_back(std::stod(col("score")));
    r.los_events.push_back(std::stod(col("los_events")));
    r.speed_changes.push_back(std::stod(col("speed_changes")));
    r.flight_time_s.push_back(std::stod(col("mean_flight_time_s")));
  }
  if (static_cast<int>(r.score.size()) != spec_.simulations) {
    throw std::runtime_error(cell.name() + ": expected " + std::to_string(spec_.simulations) + " simulations, found " +
                             std::to_string(r.score.size()));
  }
  return r;
}

}  // namespace atc
