#include "airspace_sim/results/run_outputs.h"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "airspace_sim/geo/units.h"
#include "airspace_sim/util/atomic_file.h"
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

std::string header(const Sector& sector, const RunDescription& run) {
  const Scenario& s = sector.scenario();
  std::string h;
  h += "# ATC-DODA " + run.tool + ": scenario " + s.name + " (" + s.source + ")\n";
  h += fmt("# density %s (inter-arrival %.0f-%.0f s), %d aircraft per simulation\n", s.traffic.density.c_str(),
           s.traffic.interarrival.min_s, s.traffic.interarrival.max_s, s.traffic.total_aircraft);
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
  t += fmt("%s | %s | density %s (%.0f-%.0f s) | ", sc.name.c_str(), run.policy.c_str(), sc.traffic.density.c_str(),
           sc.traffic.interarrival.min_s, sc.traffic.interarrival.max_s);
  t += run.simulations == 1 ? fmt("1 simulation, seed %llu\n", first)
                            : fmt("%d simulations, seeds %llu..%llu\n", run.simulations, first, last);
  if (!run.policy_details.empty()) t += "policy: " + run.policy_details + "\n";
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
  log += "# sim time [s], sim, step, aircraft a, aircraft b, distance [nm], "
         "lat a [deg], lon a [deg], lat b [deg], lon b [deg]\n";
  for (const SimulationResult& r : results) {
    for (const SeparationEvent& e : r.violations) {
      const LatLon a = sector.projection().to_latlon(e.loss.position_a_m);
      const LatLon b = sector.projection().to_latlon(e.loss.position_b_m);
      log += fmt("%.2f, %d, %lld, %u, %u, %.4f, %.6f, %.6f, %.6f, %.6f\n", e.t_s, r.index,
                 static_cast<long long>(e.step), e.loss.a, e.loss.b, units::m_to_nm(e.loss.dist_m), a.lat_deg,
                 a.lon_deg, b.lat_deg, b.lon_deg);
    }
  }
  return log;
}

std::string write_run_outputs(const std::string& dir, const Sector& sector, const RunDescription& run,
                              std::span<const SimulationResult> results) {
  std::filesystem::create_directories(dir);
  const std::string h = header(sector, run);
  std::string written;  // "summary.json, ...": the names, in the order written
  const auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomically(dir + "/" + name, text);
    written += (written.empty() ? "" : ", ") + name;
  };

  std::string sims = h + "sim,seed,aircraft,score,lost_separation,los_events,speed_changes,holds_forced,"
                         "mean_flight_time_s,end_t_s,steps,reports_lost\n";
  std::string aircraft = h + "sim,aircraft,route,spawn_t_s,end_t_s,outcome,speed_changes,holds_forced\n";
  bool have_tracks = false;
  for (const SimulationResult& r : results) {
    sims += fmt("%d,%llu,%d,%d,%d,%d,%d,%d,%.2f,%.2f,%lld,%lld\n", r.index,
                static_cast<unsigned long long>(r.seed), r.aircraft, r.score, r.lost_separation, r.los_events,
                r.speed_changes, r.holds_forced, r.mean_flight_time_s, r.end_t_s,
                static_cast<long long>(r.steps), static_cast<long long>(r.reports_lost));
    for (const AircraftOutcome& o : r.outcomes) {
      aircraft += fmt("%d,%u,%s,%.2f,%.2f,%s,%d,%d\n", r.index, o.id,
                      sector.routes().route(o.route).name.c_str(), o.spawn_t_s, o.end_t_s, status_name(o.status),
                      o.speed_changes, o.holds_forced);
    }
    have_tracks = have_tracks || !r.tracks.empty();
  }
  write("simulations.csv", sims);
  write("aircraft.csv", aircraft);
  write("separation_violations.log", format_violation_log(sector, run, results));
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
    write("tracks.csv", tracks);
  } else {
    std::filesystem::remove(dir + "/tracks.csv");  // an earlier run's, which these results would seem to belong to
  }

  const RunSummary s = summarize_run(results);
  const Scenario& sc = sector.scenario();
  nlohmann::ordered_json j;
  j["tool"] = run.tool;
  j["scenario"] = {{"name", sc.name},
                   {"source", sc.source},
                   {"density", sc.traffic.density},
                   {"interarrival_min_s", sc.traffic.interarrival.min_s},
                   {"interarrival_max_s", sc.traffic.interarrival.max_s},
                   {"aircraft_per_simulation", sc.traffic.total_aircraft},
                   {"routes", sector.routes().size()},
                   {"crossings", sector.routes().crossing_count()}};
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
  write("summary.json", j.dump(2) + "\n");
  write("summary.txt", format_summary(sector, run, s));
  return written;
}

}  // namespace atc
