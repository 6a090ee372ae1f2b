#include "airspace_sim/results/run_outputs.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>
#include <utility>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/display_path.h"
#include "airspace_sim/util/format.h"

namespace atc {
namespace {


const char* status_name(FlightStatus s) {
  switch (s) {
    case FlightStatus::kActive: return "active";
    case FlightStatus::kExited: return "exited";
    case FlightStatus::kLostSeparation: return "lost_separation";
  }
  return "?";
}

/// The schedule's callsign of aircraft `id`, empty if none was given.
std::string callsign(const Scenario& s, AircraftId id) {
  return id < s.traffic.schedule.size() ? s.traffic.schedule[id].callsign : std::string();
}

std::string header(const Sector& sector, const RunDescription& run) {
  const Scenario& s = sector.scenario();
  std::string h;
  h += "# ATC-DODA " + run.tool + ": scenario " + s.name + " (" + display_path(s.source) + ")\n";
  if (s.traffic.schedule.empty()) {
    h += fmt("# density %s (inter-arrival %.0f-%.0f s), %d aircraft per simulation\n", s.traffic.density.c_str(),
             s.traffic.interarrival.min_s, s.traffic.interarrival.max_s, s.traffic.total_aircraft);
  } else {
    h += fmt("# explicit schedule: %d aircraft per simulation, the same in every one\n", s.traffic.total_aircraft);
  }
  // Only a choice other than the paper's is recorded, so default outputs stay as they were.
  if (s.separation.on_los == OnLos::kContinue) {
    h += "# on LoS: continue (both aircraft fly on; each LoS episode is counted once, as BlueSky counts them)\n";
  }
  h += "# policy " + run.policy + (run.policy_details.empty() ? "" : " (" + run.policy_details + ")") + "\n";
  h += "# surveillance " + run.surveillance + "\n";
  h += fmt("# simulations %d, seeds %llu..%llu\n", run.simulations,
           static_cast<unsigned long long>(run.first_seed),
           static_cast<unsigned long long>(run.first_seed + static_cast<std::uint64_t>(run.simulations) - 1));
  return h;
}

std::vector<double> column(std::span<const SimulationResult> rs, auto field) {
  std::vector<double> v;
  for (const SimulationResult& r : rs) v.push_back(static_cast<double>(field(r)));
  return v;
}

nlohmann::json to_json(const MeanCi& m) {
  return {{"mean", m.mean}, {"ci95_half_width", m.half_width}, {"sd", m.sd}, {"n", m.n},
          {"min", m.min}, {"max", m.max}};
}

namespace fs = std::filesystem;

using NamedText = std::pair<std::string, std::string>;  // file name, content

constexpr std::string_view kStagingPrefix = ".results.staging.";

/// Removes staging directories left by writers that no longer run (killed
/// during a commit, see below). Best effort.
void remove_stale_staging(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(kStagingPrefix)) continue;
    const long pid = std::strtol(name.c_str() + kStagingPrefix.size(), nullptr, 10);
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

/// Writes a result set into `dir` so that a failure leaves the previous set
/// as it was. The last `marks` files (the summaries) mark a set as whole.
///  1. Staging: every file goes into dir/.results.staging.PID/, flushed to
///     disk. Any error (a full disk, EFBIG, EIO) removes that directory and
///     throws: nothing outside it has changed.
///  2. Commit, which writes no data and needs no space: the old marks and the
///     `obsolete` files are removed, then each staged file is renamed over its
///     name, the marks last. Each rename is atomic (a file is wholly old or
///     wholly new); the set is not: a crash in this phase (power, SIGKILL)
///     leaves files of both runs but no summary, so the set shows it is
///     incomplete and never looks whole. The staged rest stays in the
///     staging directory until the next write into `dir` removes it.
/// Returns the names written ("simulations.csv, ..."); throws
/// std::runtime_error naming the file.
std::string commit_result_set(const std::string& dir, const std::vector<NamedText>& files, std::size_t marks,
                              const std::vector<std::string>& obsolete) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the result directory (" + ec.message() + ")");
  remove_stale_staging(dir);
  const fs::path staging = fs::path(dir) / (std::string(kStagingPrefix) + std::to_string(::getpid()));
  const auto discard_staging = [&] {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
  };
  discard_staging();  // this process's own, from an earlier call that failed to clean it
  fs::create_directory(staging, ec);
  if (ec) {
    throw std::runtime_error(staging.string() + ": cannot create the staging directory (" + ec.message() +
                             "); the results in " + dir + " are unchanged");
  }
  for (const auto& [name, text] : files) {
    try {
      write_file_synced((staging / name).string(), text);
    } catch (const std::system_error& e) {
      discard_staging();
      throw std::runtime_error(dir + "/" + name + ": cannot write it (" + e.code().message() +
                               "); nothing in " + dir + " was replaced");
    }
  }
  sync_directory(staging.string());

  const auto remove_old = [&](const std::string& name) {
    std::error_code error;
    fs::remove(fs::path(dir) / name, error);  // absent is fine
    if (error) {
      discard_staging();
      throw std::runtime_error(dir + "/" + name + ": cannot remove the earlier run's file (" + error.message() +
                               "); the result set in " + dir + " may be incomplete");
    }
  };
  for (std::size_t i = files.size() - marks; i < files.size(); ++i) remove_old(files[i].first);
  for (const std::string& name : obsolete) remove_old(name);
  std::string written;
  for (const auto& [name, text] : files) {
    if (::rename((staging / name).c_str(), (fs::path(dir) / name).c_str()) != 0) {
      const std::error_code error(errno, std::generic_category());
      discard_staging();
      throw std::runtime_error(dir + "/" + name + ": cannot move it into place (" + error.message() +
                               "); the result set in " + dir + " is incomplete (no summary.json)");
    }
    written += (written.empty() ? "" : ", ") + name;
  }
  sync_directory(dir);
  discard_staging();
  return written;
}

}  // namespace

RunSummary summarize_run(std::span<const SimulationResult> rs) {
  RunSummary s;
  s.score = mean_ci95(column(rs, [](const SimulationResult& r) { return r.score; }));
  s.los_events = mean_ci95(column(rs, [](const SimulationResult& r) { return r.los_events; }));
  s.lost_separation = mean_ci95(column(rs, [](const SimulationResult& r) { return r.lost_separation; }));
  s.speed_changes = mean_ci95(column(rs, [](const SimulationResult& r) { return r.speed_changes; }));
  s.flight_time_s = mean_ci95(column(rs, [](const SimulationResult& r) { return r.mean_flight_time_s; }));
  s.holds_forced = mean_ci95(column(rs, [](const SimulationResult& r) { return r.holds_forced; }));
  for (const SimulationResult& r : rs) {
    s.total_aircraft += r.aircraft;
    s.total_score += r.score;
    s.total_los_events += r.los_events;
    s.total_speed_changes += r.speed_changes;
    s.total_samples_rejected += r.samples_rejected;
  }
  s.aircraft_per_sim = rs.empty() ? 0.0 : static_cast<double>(s.total_aircraft) / static_cast<double>(rs.size());
  return s;
}

std::string format_summary(const Sector& sector, const RunDescription& run, const RunSummary& s) {
  const Scenario& sc = sector.scenario();
  std::string t;
  const auto first = static_cast<unsigned long long>(run.first_seed);
  const auto last = static_cast<unsigned long long>(run.first_seed + static_cast<std::uint64_t>(run.simulations) - 1);
  if (sc.traffic.schedule.empty()) {
    t += fmt("%s | %s | density %s (%.0f-%.0f s) | ", sc.name.c_str(), run.policy.c_str(), sc.traffic.density.c_str(),
             sc.traffic.interarrival.min_s, sc.traffic.interarrival.max_s);
  } else {
    t += fmt("%s | %s | schedule (%d aircraft) | ", sc.name.c_str(), run.policy.c_str(), sc.traffic.total_aircraft);
  }
  t += run.simulations == 1 ? fmt("1 simulation, seed %llu\n", first)
                            : fmt("%d simulations, seeds %llu..%llu\n", run.simulations, first, last);
  if (!run.policy_details.empty()) t += "policy: " + run.policy_details + "\n";
  if (sc.separation.on_los == OnLos::kContinue) t += "on LoS: continue (aircraft fly on; LoS events are episodes)\n";
  t += "surveillance: " + run.surveillance + "\n";
  t += fmt("  %-26s %8s %10s %8s %8s\n", "", "mean", "95% CI +-", "min", "max");
  const auto row = [&](const char* name, const MeanCi& m, const char* extra) {
    t += fmt("  %-26s %8.2f %10.2f %8.1f %8.1f  %s\n", name, m.mean, m.half_width, m.min, m.max, extra);
  };
  row(fmt("score (of %.0f aircraft)", s.aircraft_per_sim).c_str(), s.score, "");
  row("LoS events", s.los_events, fmt("total %ld", s.total_los_events).c_str());
  row("aircraft lost separation", s.lost_separation, "");
  row("aircraft exited", s.score, fmt("total %ld of %ld", s.total_score, s.total_aircraft).c_str());
  row("speed changes", s.speed_changes, fmt("total %ld", s.total_speed_changes).c_str());
  row("mean flight time (min)", MeanCi{s.flight_time_s.mean / 60, s.flight_time_s.sd / 60,
                                       s.flight_time_s.half_width / 60, s.flight_time_s.n,
                                       s.flight_time_s.min / 60, s.flight_time_s.max / 60}, "");
  if (s.holds_forced.max > 0) row("holds forced (no advisory)", s.holds_forced, "");
  if (s.total_samples_rejected > 0) t += fmt("  samples rejected (malformed, stale, foreign): %ld\n", s.total_samples_rejected);
  return t;
}

std::string format_violation_log(const Sector& sector, const RunDescription& run,
                                 std::span<const SimulationResult> results) {
  std::string log = "# Separation violation log\n" + header(sector, run);
  const Scenario& sc = sector.scenario();
  const bool episodes = sc.separation.on_los == OnLos::kContinue;
  const bool callsigns = !sc.traffic.schedule.empty();
  if (episodes) {
    log += "# one line per LoS episode: its start, and the two aircraft at its closest approach\n";
    log += "# start time [s], sim, step, aircraft a, aircraft b, closest distance [nm], "
           "lat a [deg], lon a [deg], lat b [deg], lon b [deg]";
  } else {
    log += "# sim time [s], sim, step, aircraft a, aircraft b, distance [nm], "
           "lat a [deg], lon a [deg], lat b [deg], lon b [deg]";
  }
  log += callsigns ? ", callsign a, callsign b\n" : "\n";
  for (const SimulationResult& r : results) {
    for (const SeparationEvent& e : r.violations) {
      const LatLon a = sector.projection().to_latlon(e.loss.position_a_m);
      const LatLon b = sector.projection().to_latlon(e.loss.position_b_m);
      log += fmt("%.2f, %d, %lld, %u, %u, %.4f, %.6f, %.6f, %.6f, %.6f", e.t_s, r.index,
                 static_cast<long long>(e.step), e.loss.a, e.loss.b, units::m_to_nm(e.loss.dist_m), a.lat_deg,
                 a.lon_deg, b.lat_deg, b.lon_deg);
      log += callsigns ? ", " + callsign(sc, e.loss.a) + ", " + callsign(sc, e.loss.b) + "\n" : "\n";
    }
  }
  return log;
}

std::string write_run_outputs(const std::string& dir, const Sector& sector, const RunDescription& run,
                              std::span<const SimulationResult> results) {
  const std::string h = header(sector, run);
  std::vector<std::pair<std::string, std::string>> files;  // name, content: in the order committed

  std::string sims = h + "sim,seed,aircraft,score,lost_separation,los_events,speed_changes,holds_forced,"
                         "mean_flight_time_s,end_t_s,steps,reports_lost\n";
  const bool callsigns = !sector.scenario().traffic.schedule.empty();
  std::string aircraft = h + "sim,aircraft,route,spawn_t_s,end_t_s,outcome,speed_changes,holds_forced" +
                         (callsigns ? ",callsign\n" : "\n");
  bool have_tracks = false;
  for (const SimulationResult& r : results) {
    sims += fmt("%d,%llu,%d,%d,%d,%d,%d,%d,%.2f,%.2f,%lld,%lld\n", r.index,
                static_cast<unsigned long long>(r.seed), r.aircraft, r.score, r.lost_separation, r.los_events,
                r.speed_changes, r.holds_forced, r.mean_flight_time_s, r.end_t_s,
                static_cast<long long>(r.steps), static_cast<long long>(r.reports_lost));
    for (const AircraftOutcome& o : r.outcomes) {
      aircraft += fmt("%d,%u,%s,%.2f,%.2f,%s,%d,%d", r.index, o.id,
                      sector.routes().route(o.route).name.c_str(), o.spawn_t_s, o.end_t_s, status_name(o.status),
                      o.speed_changes, o.holds_forced);
      aircraft += callsigns ? "," + callsign(sector.scenario(), o.id) + "\n" : "\n";
    }
    have_tracks = have_tracks || !r.tracks.empty();
  }
  files.emplace_back("simulations.csv", std::move(sims));
  files.emplace_back("aircraft.csv", std::move(aircraft));
  files.emplace_back("separation_violations.log", format_violation_log(sector, run, results));
  if (have_tracks) {
    std::string tracks = h + "sim,step,aircraft,route,x_nm,y_nm,lat_deg,lon_deg,tas_kts\n";
    for (const SimulationResult& r : results) {
      for (const TrackPoint& p : r.tracks) {
        const LatLon ll = sector.projection().to_latlon({p.x_m, p.y_m});
        tracks += fmt("%d,%lld,%u,%d,%.4f,%.4f,%.6f,%.6f,%.2f\n", r.index, static_cast<long long>(p.step), p.id,
                      p.route, units::m_to_nm(p.x_m), units::m_to_nm(p.y_m), ll.lat_deg, ll.lon_deg,
                      units::mps_to_kts(p.tas_mps));
      }
    }
    files.emplace_back("tracks.csv", std::move(tracks));
  }

  const RunSummary s = summarize_run(results);
  const Scenario& sc = sector.scenario();
  nlohmann::ordered_json j;
  j["tool"] = run.tool;
  j["scenario"] = {{"name", sc.name},
                   {"source", display_path(sc.source)},
                   {"density", sc.traffic.density},
                   {"interarrival_min_s", sc.traffic.interarrival.min_s},
                   {"interarrival_max_s", sc.traffic.interarrival.max_s},
                   {"aircraft_per_simulation", sc.traffic.total_aircraft},
                   {"routes", sector.routes().size()},
                   {"crossings", sector.routes().crossing_count()}};
  if (!sc.traffic.schedule.empty()) j["scenario"]["density"] = "schedule";
  if (sc.separation.on_los == OnLos::kContinue) j["scenario"]["on_los"] = "continue";
  j["policy"] = {{"name", run.policy}, {"details", run.policy_details}};
  j["surveillance"] = run.surveillance;
  j["simulations"] = run.simulations;
  j["first_seed"] = run.first_seed;
  j["build_isa"] = ATC_ISA_LEVEL;
  j["score"] = to_json(s.score);
  j["los_events"] = to_json(s.los_events);
  j["lost_separation"] = to_json(s.lost_separation);
  j["speed_changes"] = to_json(s.speed_changes);
  j["mean_flight_time_s"] = to_json(s.flight_time_s);
  j["holds_forced"] = to_json(s.holds_forced);
  j["totals"] = {{"aircraft", s.total_aircraft},
                 {"score", s.total_score},
                 {"los_events", s.total_los_events},
                 {"speed_changes", s.total_speed_changes},
                 {"samples_rejected", s.total_samples_rejected}};
  files.emplace_back("summary.txt", format_summary(sector, run, s));
  files.emplace_back("summary.json", j.dump(2) + "\n");  // last: its presence marks a whole set
  // An earlier run's tracks.csv, which these results would seem to belong to.
  return commit_result_set(dir, files, 2, have_tracks ? std::vector<std::string>{} : std::vector<std::string>{"tracks.csv"});
}

}  // namespace atc
