// The distributed runtime against the in-process runner, side by side:
//  1. wall time of one 30-aircraft simulation of case B, in process (one
//     thread) and distributed in lockstep (supervisor, airspace_sim, one
//     aircraft_agent per aircraft), for the plain policy and for DA+DO,
//     rounds interleaved; the ratio;
//  2. the CPU time of the whole distributed run, advisory round-trip
//     percentiles (sweep out -> advisory accepted), the peak RSS and CPU
//     time of the agent processes;
//  3. two floors of one process per aircraft: 30 processes that only start
//     and create an agent's DDS participant; and the agents' own CPU
//     clocks (their last log line), split into starting, flying and
//     deciding: their share of the DDS traffic alone, on 2 cores;
//  4. the step time with 10, 50, 100 and 200 aircraft processes in the air
//     at once (synthetic steady:N sector, plain policy), the cost per agent,
//     under each --discovery mode side by side and beside a --baseline file.
//
//   atc_runtime_bench [--rounds 3] [--scale 10,50,100,200] [--domain 80] [--keep-logs DIR]
//                     [--steady-only] [--discovery simple,hub] [--save FILE] [--baseline FILE]

#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/catalog/policy_catalog.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/qos_profile.h"
#include "supervisor/process/child_process.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in, nullptr, false);
}

/// The agents' own account of their CPU (their last log line), summed.
struct AgentCpu {
  int agents = 0;
  long decisions = 0;
  double start_ms = 0;     // exec to the first decision
  double flying_ms = 0;    // the first decision to the end
  double deciding_ms = 0;  // of flying: from a sweep to its advisory, the write excluded
};

AgentCpu read_agent_cpu(const fs::path& agents_log) {
  AgentCpu a;
  std::ifstream in(agents_log);
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(": cpu ");
    double total = 0, start = 0, flying = 0, deciding = 0;
    long decisions = 0;
    if (at == std::string::npos ||
        std::sscanf(line.c_str() + at, ": cpu %lf ms: %lf ms to the first decision, %lf ms over %ld decisions, %lf ms",
                    &total, &start, &flying, &decisions, &deciding) != 5) {
      continue;
    }
    ++a.agents;
    a.decisions += decisions;
    a.start_ms += start;
    a.flying_ms += flying;
    a.deciding_ms += deciding;
  }
  return a;
}

struct Distributed {
  double wall_s = 0;
  double cpu_s = 0;  // user + system CPU of every process of the run (supervisor and its children)
  double context_switches = 0;  // voluntary + involuntary, of the same processes
  nlohmann::json sim_stats, agent_stats;
  AgentCpu agent_cpu;
  bool ok = false;
};

struct TempDir {
  fs::path path;
  ~TempDir() { fs::remove_all(path); }
};

// SIGINT/SIGTERM: the running supervisor gets the signal too (same process
// group) and stops its run; the benchmark then removes its temp directory.
// So it does when its output is gone (`| head`: SIGPIPE is ignored, and the
// failed write marks stdout).
void stop_if_asked(const std::atomic<bool>& stop, const TempDir& tmp) {
  std::fflush(stdout);
  if (!stop.load() && !std::ferror(stdout)) return;
  std::fprintf(stderr, "runtime_bench: %s; removed %s\n", stop.load() ? "stopped" : "its output is closed",
               tmp.path.c_str());
  fs::remove_all(tmp.path);
  std::exit(stop.load() ? 130 : 141);  // 141: as a shell reports a SIGPIPE death
}

struct Usage {
  double cpu_s = 0;
  double context_switches = 0;
};

/// CPU time and context switches of every waited-for descendant so far: the
/// supervisor waits for its children, so a whole run lands here when
/// system() returns.
Usage children_usage() {
  struct rusage u {};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return {static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6,
          static_cast<double>(u.ru_nvcsw + u.ru_nivcsw)};
}

/// `env`: a shell prefix setting the run's environment ("" for none).
Distributed run_distributed(const std::string& args, int domain, const fs::path& out, const std::string& env = "") {
  fs::remove_all(out);
  const std::string cmd = env + atc::build_executable("supervisor/supervisor") + " " + args + " --sims 1 --domain " + std::to_string(domain) +
                          " --sim-stats --quiet --out '" + out.string() + "' >'" + out.string() + ".log' 2>&1";
  const Usage before = children_usage();
  const auto t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  Distributed d;
  d.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const Usage after = children_usage();
  d.cpu_s = after.cpu_s - before.cpu_s;
  d.context_switches = after.context_switches - before.context_switches;
  d.ok = rc == 0;
  d.sim_stats = read_json(out / "logs" / "sim_0000_stats.json");
  d.agent_stats = read_json(out / "logs" / "sim_0000_agents_stats.json");
  d.agent_cpu = read_agent_cpu(out / "logs" / "sim_0000_agents.log");
  return d;
}

/// The floor of one process and one participant per aircraft: `n`
/// atc_participant_floor processes started at once (each: exec, Fast DDS
/// loaded, an agent's participant created, the end an agent has), until all
/// have ended.
Usage participant_floor(int n, int domain, const fs::path& log, double& wall_s) {
  const std::string exe = atc::build_executable("supervisor/atc_participant_floor");
  const std::string qos = atc::wire::resolve_qos_profile("");
  const Usage before = children_usage();
  const auto t0 = Clock::now();
  bool ok = true;
  {
    std::vector<std::unique_ptr<atc::ChildProcess>> children;
    for (int i = 0; i < n; ++i) {
      children.push_back(std::make_unique<atc::ChildProcess>(
          std::vector<std::string>{exe, "--domain", std::to_string(domain), "--qos", qos, "--id-hint", std::to_string(i)},
          log.string()));
    }
    for (auto& c : children) {
      while (!c->poll()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      ok = ok && c->status()->ok();
    }
  }
  wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!ok) std::fprintf(stderr, "a participant floor process failed, see %s\n", log.c_str());
  const Usage after = children_usage();
  return {after.cpu_s - before.cpu_s, after.context_switches - before.context_switches};
}

double in_process_s(const std::string& policy, std::uint64_t seed) {
  const auto sector = std::make_shared<const atc::Sector>(atc::load_scenario("B"));
  atc::PolicyOptions options;
  options.name = policy;
  const atc::PolicyBundle bundle = atc::make_policy(options);
  const auto p = bundle.factory();
  atc::EpisodeConfig config;
  config.observation = bundle.observation;
  const auto t0 = Clock::now();
  atc::run_simulation(sector, seed, 0, *p, config);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The step-time table: N agent processes in the air at once (steady:N:180,
/// plain policy, lockstep), under each discovery mode asked for, each row
/// beside the first mode's row of the same N and beside a saved baseline.
struct SteadyTable {
  std::vector<int> scale{10, 50, 100, 200};
  std::vector<std::string> discovery;  // "simple", "hub"; empty: the supervisor's choice
  std::string save_path;               // write the rows here as JSON (empty: no)
  std::string baseline_path;           // rows of an earlier --save to compare with (empty: none)
};

/// The shell prefix that runs a supervisor under discovery `mode`.
std::string discovery_env(const std::string& mode) {
  if (mode == "simple") return "ATC_DDS_DISCOVERY=simple ";
  if (mode == "hub") return "ATC_DDS_DISCOVERY=hub ";  // the supervisor as discovery server (discovery.h)
  return "";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

/// `run(args, name, env)` runs one distributed simulation.
template <typename RunFn>
void steady_table(const SteadyTable& t, RunFn&& run) {
  const std::vector<std::string> modes = t.discovery.empty() ? std::vector<std::string>{"default"} : t.discovery;
  nlohmann::json baseline = nlohmann::json::array();
  if (!t.baseline_path.empty()) {
    const nlohmann::json b = read_json(t.baseline_path);
    if (!b.is_object() || !b.contains("steady")) {
      std::fprintf(stderr, "runtime_bench: --baseline %s: no \"steady\" rows (write one with --save)\n",
                   t.baseline_path.c_str());
      std::exit(2);
    }
    baseline = b["steady"];
    std::printf("baseline: %s (%s, %s)\n", t.baseline_path.c_str(), b.value("cpu", "?").c_str(),
                b.value("date", "?").c_str());
  }
  const auto before = [&](int n, const std::string& mode) -> const nlohmann::json* {
    for (const auto& row : baseline) {
      if (row.value("n", 0) == n && row.value("discovery", "") == mode) return &row;
    }
    return nullptr;
  };
  std::printf("\nstep time with N aircraft processes in the air at once (steady:N:180 sector, plain policy, lockstep)\n");
  std::printf("%-5s %-9s %7s %12s %12s %13s %8s %7s %9s %11s %9s %7s %7s | %8s %11s | %10s %8s\n", "N", "discovery",
              "in air", "step p50 ms", "step p90 ms", "ms per agent", "wall s", "CPU s", "RSS MB", "agent ms/adv",
              "start ms", "holds", "found", "x first", "per agent x", "before p50", "x before");
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, std::pair<double, double>> per_agent_range;  // mode -> (at the smallest N, at the largest)
  for (int n : t.scale) {
    double first_p50 = 0;
    for (const std::string& mode : modes) {
      const Distributed d = run("--case steady:" + std::to_string(n) +
                                    ":180 --policy baseline --seed 1 --launch-lead 5 --max-waiting-agents " +
                                    std::to_string(n),
                                "steady_" + std::to_string(n) + "_" + mode, discovery_env(mode));
      const auto& at = d.sim_stats.value("step_wall_us_at_max_active", nlohmann::json::object());
      const int in_air = d.sim_stats.value("max_active", 0);
      const double p50 = at.value("p50", 0.0) / 1e3, p90 = at.value("p90", 0.0) / 1e3;
      const double per_agent = p50 / std::max(1, in_air);
      const double rss = d.agent_stats.value("/agent_peak_rss_kb/median"_json_pointer, 0.0) / 1024.0;
      // The agents' own CPU clocks: flying per advisory, and exec to the first decision.
      const AgentCpu& a = d.agent_cpu;
      const double ms_per_adv = a.flying_ms / std::max(1.0, static_cast<double>(a.decisions));
      const double start_ms = a.start_ms / std::max(1, a.agents);
      if (first_p50 == 0) first_p50 = p50;
      auto& range = per_agent_range[mode];
      if (range.first == 0) range.first = per_agent;
      range.second = per_agent;
      std::string was;
      if (const nlohmann::json* b = before(n, mode)) {
        char text[64];
        const double b50 = b->value("p50_ms", 0.0);
        std::snprintf(text, sizeof text, "%10.2f %8.2f", b50, p50 / std::max(1e-9, b50));
        was = text;
      }
      std::printf("%-5d %-9s %7d %12.2f %12.2f %13.3f %8.1f %7.1f %9.1f %11.3f %9.0f %7d %7d | %8.2f %11.2f | %s%s\n", n,
                  mode.c_str(), in_air, p50, p90, per_agent, d.wall_s, d.cpu_s, rss, ms_per_adv, start_ms,
                  d.sim_stats.value("holds_forced", 0),
                  d.sim_stats.value("peers_found_again", 0), p50 / std::max(1e-9, first_p50),
                  per_agent / std::max(1e-9, range.first), was.c_str(), d.ok ? "" : "  (FAILED)");
      rows.push_back({{"n", n}, {"discovery", mode}, {"in_air", in_air}, {"p50_ms", p50}, {"p90_ms", p90},
                      {"per_agent_ms", per_agent}, {"wall_s", d.wall_s}, {"cpu_s", d.cpu_s}, {"agent_rss_mb", rss}, {"agent_ms_per_advisory", ms_per_adv}, {"agent_start_ms", start_ms},
                      {"holds_forced", d.sim_stats.value("holds_forced", 0)}, {"ok", d.ok}});
    }
  }
  for (const auto& [mode, range] : per_agent_range) {
    std::printf("per-agent step cost, %s discovery: %.3f ms at N = %d, %.3f ms at N = %d: %.2fx\n", mode.c_str(),
                range.first, t.scale.front(), range.second, t.scale.back(), range.second / std::max(1e-9, range.first));
  }
  std::printf("(ms per agent = step p50 / aircraft in the air; x first = p50 / the first discovery mode's p50 at that\n"
              " N; per agent x = ms per agent / its value at the smallest N; before = the --baseline file's row.\n"
              " agent ms/adv, start ms = the agents' CPU clocks: flying per advisory, exec to the first decision.\n"
              " Discovery: simple = the QoS profile's, hub = the supervisor as discovery server, idl/wire/discovery.h.)\n");
  if (!t.save_path.empty()) {
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    std::ofstream out(t.save_path);
    out << nlohmann::json{{"cpu", cpu_model()}, {"date", date}, {"steady", rows}}.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "runtime_bench: cannot write --save %s\n", t.save_path.c_str());
      std::exit(2);
    }
    std::printf("saved the step-time rows to %s (compare a later run with --baseline %s)\n", t.save_path.c_str(),
                t.save_path.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 3, domain = 80;
  SteadyTable steady;
  std::vector<int>& scale = steady.scale;
  bool steady_only = false;
  std::string keep_logs;  // copy every run's results and logs here (empty: none)
  CLI::App app{"atc_runtime_bench: the distributed runtime against the in-process runner, side by side."};
  app.add_option("--rounds", rounds, "Interleaved rounds of the 30-aircraft runs (the median is shown)")
      ->check(CLI::Range(1, 100));
  app.add_option("--scale", scale, "Aircraft processes in the air at once for the step-time table")
      ->delimiter(',')
      ->check(CLI::Range(1, 240));
  atc::wire::add_domain_option(app, domain, "DDS domain id of the runs");
  app.add_option("--keep-logs", keep_logs, "Copy every run's results and logs into this directory");
  app.add_option("--discovery", steady.discovery,
                 "Step-time table: discovery modes to run each N under, side by side (simple, hub; default: the "
                 "supervisor's choice)")
      ->delimiter(',')
      ->check(CLI::IsMember({"simple", "hub"}));
  app.add_option("--save", steady.save_path, "Write the step-time rows to this JSON file (a baseline for --baseline)");
  app.add_option("--baseline", steady.baseline_path, "Print each step-time row beside this earlier --save file's")
      ->check(CLI::ExistingFile);
  app.add_flag("--steady-only", steady_only, "Only the step-time table (skip the 30-aircraft runs and floors)");
  std::string keystore_script = "deploy/security/make_keystore.sh";
  app.add_option("--keystore-script", keystore_script,
                 "The keystore command for the secure rows (DDS-Security, SIGN and ENCRYPT); a missing one skips them");
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured, also in a file
  const std::atomic<bool>& stop = atc::stop_on_signals();
  std::signal(SIGPIPE, SIG_IGN);  // a closed output is noticed by stop_if_asked(), which cleans up
  const TempDir tmp_dir{fs::temp_directory_path() / ("atc_runtime_bench_" + std::to_string(::getpid()))};
  const fs::path& tmp = tmp_dir.path;
  fs::create_directories(tmp);
  const auto keep = [&](const fs::path& out) {
    if (keep_logs.empty()) return;
    const fs::path dir(keep_logs);
    fs::create_directories(dir);
    fs::remove_all(dir / out.filename());
    fs::copy(out, dir / out.filename(), fs::copy_options::recursive);
    const fs::path console = out.string() + ".log";  // the supervisor's own output
    if (fs::exists(console)) fs::copy_file(console, dir / console.filename(), fs::copy_options::overwrite_existing);
  };
  const auto run_steady = [&] {
    steady_table(steady, [&](const std::string& args, const std::string& name, const std::string& env) {
      const Distributed d = run_distributed(args, domain, tmp / name, env);
      stop_if_asked(stop, tmp_dir);
      keep(tmp / name);
      return d;
    });
  };
  if (steady_only) {
    run_steady();
    return 0;  // ~TempDir removes the directory
  }

  std::printf("ATC-DODA runtime: one 30-aircraft simulation of case B, in process vs distributed lockstep "
              "(median of %d interleaved rounds)\n", rounds);
  std::printf("%-9s %11s %13s %7s %9s %12s | %10s %10s %10s | %12s %12s %12s\n", "policy", "in-proc s", "distributed s",
              "ratio", "CPU s", "switches/adv", "rtt p50 ms", "rtt p90 ms", "rtt p99 ms", "agent RSS MB", "max RSS MB",
              "agent CPU ms");
  AgentCpu dado_agents;    // of the last DA+DO run
  double dado_sim_cpu_s = 0;  // airspace_sim's CPU in that run
  double dado_inproc_s = 0;  // median
  double dado_dist_s = 0, dado_cpu_s = 0, dado_rtt_p50_ms = 0, dado_start_ms = 0;  // medians / the last plain DA+DO run
  for (const std::string policy : {"baseline", "da+do"}) {
    std::vector<double> inproc, dist, cpu, switches;
    Distributed last;
    for (int r = 0; r < rounds; ++r) {
      const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(r);
      inproc.push_back(in_process_s(policy, seed));
      last = run_distributed("--case B --policy " + policy + " --seed " + std::to_string(seed), domain, tmp / policy);
      stop_if_asked(stop, tmp_dir);
      keep(tmp / policy);
      if (!last.ok) std::fprintf(stderr, "distributed run failed, see %s.log\n", (tmp / policy).c_str());
      dist.push_back(last.wall_s);
      cpu.push_back(last.cpu_s);
      switches.push_back(last.context_switches / std::max(1.0, last.sim_stats.value("advisories", 0.0)));
    }
    const auto ms = [&](const char* q) { return last.sim_stats.value("/round_trip_us"_json_pointer / q, 0.0) / 1e3; };
    const auto mb = [&](const char* q) {
      return last.agent_stats.value("/agent_peak_rss_kb"_json_pointer / q, 0.0) / 1024.0;
    };
    std::printf("%-9s %11.3f %13.2f %7.1f %9.2f %12.1f | %10.2f %10.2f %10.2f | %12.1f %12.1f %12.0f\n", policy.c_str(),
                median(inproc), median(dist), median(dist) / median(inproc), median(cpu), median(switches), ms("p50"),
                ms("p90"), ms("p99"),
                mb("median"), mb("max"), last.agent_stats.value("/agent_cpu_ms/median"_json_pointer, 0.0));
    if (policy == "da+do") {
      dado_dist_s = median(dist);
      dado_cpu_s = median(cpu);
      dado_rtt_p50_ms = ms("p50");
      dado_start_ms = last.agent_cpu.start_ms / std::max(1, last.agent_cpu.agents);
      dado_agents = last.agent_cpu;
      dado_sim_cpu_s = last.agent_stats.value("sim_cpu_ms", 0.0) / 1e3;
      dado_inproc_s = median(inproc);
    }
  }

  // DDS-Security: the DA+DO run with every process --secure (deploy/security),
  // submessages signed or encrypted; ratios to the plain DA+DO run above.
  std::printf("\nsecure (DA+DO, every process --secure; x = secure / plain distributed DA+DO)\n");
  std::printf("%-9s %13s %7s %9s %7s | %10s %10s %10s %7s | %16s %7s\n", "security", "distributed s", "x", "CPU s", "x",
              "rtt p50 ms", "rtt p90 ms", "rtt p99 ms", "x", "agent start ms", "x");
  for (const char* protection : {"SIGN", "ENCRYPT"}) {
    const fs::path ks = tmp / (std::string("keystore_") + protection);
    const std::string make = "bash '" + keystore_script + "' --out '" + ks.string() + "' --aircraft 30 --protection " +
                             protection + " >'" + ks.string() + ".log' 2>&1";
    if (!fs::exists(keystore_script) || std::system(make.c_str()) != 0) {
      std::printf("(skipped: %s could not make a keystore, see %s.log)\n", keystore_script.c_str(), ks.c_str());
      break;
    }
    std::vector<double> dist, cpu;
    Distributed last;
    for (int r = 0; r < rounds; ++r) {
      const std::string run = std::string("dado_") + protection;
      last = run_distributed("--case B --policy da+do --seed " + std::to_string(1000 + r) + " --secure '" + ks.string() + "'",
                             domain, tmp / run);
      stop_if_asked(stop, tmp_dir);
      keep(tmp / run);
      if (!last.ok) std::fprintf(stderr, "secure run failed, see %s.log\n", (tmp / run).c_str());
      dist.push_back(last.wall_s);
      cpu.push_back(last.cpu_s);
    }
    const auto ms = [&](const char* q) { return last.sim_stats.value("/round_trip_us"_json_pointer / q, 0.0) / 1e3; };
    const double start_ms = last.agent_cpu.start_ms / std::max(1, last.agent_cpu.agents);
    std::printf("%-9s %13.2f %7.2f %9.2f %7.2f | %10.2f %10.2f %10.2f %7.2f | %16.0f %7.2f\n", protection, median(dist),
                median(dist) / dado_dist_s, median(cpu), median(cpu) / dado_cpu_s, ms("p50"), ms("p90"), ms("p99"),
                ms("p50") / dado_rtt_p50_ms, start_ms, start_ms / std::max(1e-9, dado_start_ms));
  }
  std::printf("(agent start = the agents' CPU from exec to the first decision, mean; the handshakes are in it)\n");

  {
    std::vector<double> inproc, wall, cpu;
    for (int r = 0; r < rounds; ++r) {
      inproc.push_back(in_process_s("da+do", 1000 + static_cast<std::uint64_t>(r)));
      double wall_s = 0;
      cpu.push_back(participant_floor(30, domain, tmp / "participant_floor.log", wall_s).cpu_s);
      wall.push_back(wall_s);
      stop_if_asked(stop, tmp_dir);
    }
    std::printf("%-9s %11.3f %13.2f %7.1f %9.2f   (30 processes at once that only start, create an agent's DDS\n"
                "%-9s %11s %13s %7s %9s    participant and end as an agent ends: no endpoint, no message; in-proc = DA+DO)\n",
                "floor", median(inproc), median(wall), median(wall) / median(inproc), median(cpu), "", "", "", "", "");
  }
  if (dado_agents.agents > 0 && dado_agents.decisions > 0) {
    // The agents' DDS traffic while flying, on 2 cores, is a floor that no
    // cheaper way of starting processes would lower.
    const AgentCpu& a = dado_agents;
    const double n = static_cast<double>(a.decisions);
    const double traffic_s = (a.flying_ms - a.deciding_ms) / 1e3;
    std::printf("the agents of the last DA+DO run, by their own CPU clocks: %d agents, %ld advisories\n"
                "  starting (exec to the first decision): %.2f s in all, %.0f ms an agent\n"
                "  flying: %.2f s in all, %.2f ms an advisory, of it %.2f ms deciding\n"
                "  flying less deciding (the agents' side of the DDS traffic): %.2f s of CPU, so at least %.2f s of wall\n"
                "  on 2 cores: %.1fx the in-process run by itself; with airspace_sim's CPU (%.2f s, its start included)\n"
                "  at least %.2f s of wall: %.1fx\n",
                a.agents, a.decisions, a.start_ms / 1e3, a.start_ms / a.agents, a.flying_ms / 1e3, a.flying_ms / n,
                a.deciding_ms / n, traffic_s, traffic_s / 2.0, traffic_s / 2.0 / std::max(dado_inproc_s, 1e-9),
                dado_sim_cpu_s, (traffic_s + dado_sim_cpu_s) / 2.0,
                (traffic_s + dado_sim_cpu_s) / 2.0 / std::max(dado_inproc_s, 1e-9));
  }

  run_steady();
  std::printf("(in-proc = run_simulation in this process, one thread, model loaded beforehand; distributed = the\n"
              " supervisor command's wall time, process starts and DDS discovery included. CPU s = user + system\n"
              " CPU of all the run's processes (2 cores: at most twice the wall time); switches/adv = their context\n"
              " switches (voluntary and involuntary) per advisory the simulator received. rtt = advisory round\n"
              " trip seen by airspace_sim. RSS, agent CPU = peak resident set and CPU time of an aircraft_agent\n"
              " process (median); rtt, RSS and agent CPU are of the last round. holds forced = advisories that missed the 60 s lockstep timeout: the aircraft\n"
              " held speed, the run went on.\n"
              " found again = live agents airspace_sim had dropped for their DDS lease and then found again.)\n");
  return 0;  // ~TempDir removes the directory
}
