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
//  4. the step time with 10, 50, 100, 200 and 500 aircraft processes in the
//     air at once (synthetic steady:N sector, plain policy), the cost per
//     agent, the agents' RSS and PSS (sampled from /proc while they fly),
//     under each --discovery mode side by side, and the same fan-out over
//     UDP without DDS (atc_fanout_floor), the floor of its per-agent cost;
//  5. with --baseline FILE (an earlier --save), every row beside its former
//     self: the ratios of a change, before / after, in one table.
//
//   atc_runtime_bench [--rounds 3] [--scale 10,50,100,200,500] [--domain 40] [--keep-logs DIR]
//                     [--steady-only] [--discovery hub,simple] [--run-limit 600] [--save FILE] [--baseline FILE]

#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <sstream>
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

/// The agents' memory while they fly: every 0.4 s (2 s past 100 agents) the bench reads
/// /proc/PID/smaps_rollup of its descendants that are aircraft_agent
/// processes (exec'd or forked from the spawner: "--aircraft-id" in their
/// command line) and keeps the sample with the most of them. RSS counts
/// every page an agent maps; PSS divides shared pages among their sharers,
/// so a forked agent's copy-on-write pages, still shared with the spawner
/// and its siblings, count a fraction each.
struct AgentMemory {
  int agents = 0;          // in the kept sample
  double rss_mb = 0;       // median
  double pss_mb = 0;       // median
  double pss_total_mb = 0;  // all the agents' PSS: what they cost together
};

class AgentMemorySampler {
 public:
  AgentMemorySampler() : thread_([this] { loop(); }) {}
  ~AgentMemorySampler() { stop(); }
  AgentMemorySampler(const AgentMemorySampler&) = delete;
  AgentMemorySampler& operator=(const AgentMemorySampler&) = delete;
  /// Ends sampling; the best sample so far.
  AgentMemory stop() {
    if (thread_.joinable()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
      }
      wake_.notify_all();
      thread_.join();
    }
    return best_;
  }

 private:
  /// A /proc file's text; "" if the process ended meanwhile (a read then
  /// fails with ESRCH, which a std::ifstream would throw from).
  static std::string read_proc(long pid, const char* file) {
    const std::string path = "/proc/" + std::to_string(pid) + "/" + file;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return "";
    std::string text;
    char buf[4096];
    for (ssize_t got; (got = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(got));
    ::close(fd);
    return text;
  }
  static long parent_of(long pid) {
    const std::string text = read_proc(pid, "stat");
    const auto close = text.rfind(')');  // the command name may hold spaces
    long ppid = 0;
    if (close == std::string::npos || std::sscanf(text.c_str() + close + 1, " %*c %ld", &ppid) != 1) return 0;
    return ppid;
  }
  static bool descends_from(long pid, long ancestor) {
    for (int hops = 0; pid > 1 && hops < 16; ++hops) {
      pid = parent_of(pid);
      if (pid == ancestor) return true;
    }
    return false;
  }
  static bool is_agent(long pid) {
    const std::string args = read_proc(pid, "cmdline");
    return args.find("aircraft_agent") != std::string::npos && args.find("--aircraft-id") != std::string::npos;
  }
  /// Rss and Pss of one process in kB; false if it ended meanwhile.
  static bool rollup(long pid, double& rss_kb, double& pss_kb) {
    std::istringstream in(read_proc(pid, "smaps_rollup"));
    int found = 0;
    for (std::string line; std::getline(in, line) && found < 2;) {
      if (line.rfind("Rss:", 0) == 0) rss_kb = std::atof(line.c_str() + 4), ++found;
      else if (line.rfind("Pss:", 0) == 0) pss_kb = std::atof(line.c_str() + 4), ++found;
    }
    return found == 2;
  }
  void sample() {
    const long self = ::getpid();
    std::vector<double> rss, pss;
    double total = 0;
    std::error_code ec;  // a process ending while /proc is listed is no error
    for (const auto& e : fs::directory_iterator("/proc", fs::directory_options::skip_permission_denied, ec)) {
      const std::string name = e.path().filename().string();
      if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
      const long pid = std::atol(name.c_str());
      if (!is_agent(pid) || !descends_from(pid, self)) continue;
      double r = 0, p = 0;
      if (!rollup(pid, r, p)) continue;
      rss.push_back(r / 1024.0);
      pss.push_back(p / 1024.0);
      total += p / 1024.0;
    }
    if (static_cast<int>(rss.size()) > best_.agents) best_ = {static_cast<int>(rss.size()), median(rss), median(pss), total};
  }
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done_) {
      lock.unlock();
      try {
        sample();
      } catch (const std::exception&) {
        // /proc changed under the listing (a process ended): the next sample counts.
      }
      lock.lock();
      // Often while a run is small (a 10-agent run lasts 2 s), rarely once
      // hundreds of agents are read each time (~50 us a process).
      const auto period = std::chrono::milliseconds(best_.agents > 100 ? 2000 : 400);
      wake_.wait_for(lock, period, [this] { return done_; });
    }
  }

  AgentMemory best_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;  // last: started once the rest is made
};

struct Distributed {
  double wall_s = 0;
  double cpu_s = 0;  // user + system CPU of every process of the run (supervisor and its children)
  double context_switches = 0;  // voluntary + involuntary, of the same processes
  nlohmann::json sim_stats, agent_stats;
  AgentCpu agent_cpu;
  AgentMemory memory;  // sampled while the agents flew
  bool ok = false;
  bool cut = false;  // stopped at the run limit (--run-limit)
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

/// `env`: a shell prefix setting the run's environment ("" for none);
/// `limit_s`: wall seconds before the run is stopped (SIGINT, as a user would).
Distributed run_distributed(const std::string& args, int domain, const fs::path& out, double limit_s,
                            const std::string& env = "") {
  fs::remove_all(out);
  // timeout(1) ends only the supervisor it started, which ends its own run;
  // --foreground keeps it in this process group, so a Ctrl-C still reaches
  // the supervisor (system() ignores it here).
  const std::string cmd = env + "timeout --foreground -s INT -k 60 " + std::to_string(static_cast<long>(limit_s)) + " " +
                          atc::build_executable("supervisor/supervisor") + " " + args + " --sims 1 --domain " + std::to_string(domain) +
                          " --sim-stats --quiet --out '" + out.string() + "' >'" + out.string() + ".log' 2>&1";
  const Usage before = children_usage();
  const auto t0 = Clock::now();
  AgentMemorySampler sampler;
  const int rc = std::system(cmd.c_str());
  Distributed d;
  d.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  d.memory = sampler.stop();
  const Usage after = children_usage();
  d.cpu_s = after.cpu_s - before.cpu_s;
  d.context_switches = after.context_switches - before.context_switches;
  d.ok = rc == 0;
  d.cut = WIFEXITED(rc) && WEXITSTATUS(rc) == 124;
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

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

/// /proc/loadavg's first three figures: how busy the shared machine was.
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

/// An earlier run's rows (--baseline) and this run's (--save), one JSON
/// file: {"cpu", "date", "runtime": [30-aircraft rows], "floors": {...},
/// "steady": [step-time rows]}. A row is found again by its key fields.
class Rows {
 public:
  /// Reads `baseline_path` (empty: no baseline). Exits 2 on a file that is
  /// not an earlier --save.
  explicit Rows(const std::string& baseline_path) {
    if (baseline_path.empty()) return;
    before_ = read_json(baseline_path);
    if (!before_.is_object() || !(before_.contains("steady") || before_.contains("runtime"))) {
      std::fprintf(stderr, "runtime_bench: --baseline %s: no \"steady\" or \"runtime\" rows (write one with --save)\n",
                   baseline_path.c_str());
      std::exit(2);
    }
    std::printf("baseline: %s (%s, %s)\n", baseline_path.c_str(), before_.value("cpu", "?").c_str(),
                before_.value("date", "?").c_str());
  }
  bool has_baseline() const { return !before_.is_null(); }
  /// The baseline's row of `table` whose fields equal `key`'s, or null.
  const nlohmann::json* before(const std::string& table, const nlohmann::json& key) const {
    if (!before_.is_object() || !before_.contains(table)) return nullptr;
    for (const auto& row : before_[table]) {
      bool same = true;
      for (const auto& [k, v] : key.items()) same = same && row.contains(k) && row[k] == v;
      if (same) return &row;
    }
    return nullptr;
  }
  /// "  before / x before" for a value and its baseline row's field, or "".
  std::string beside(const std::string& table, const nlohmann::json& key, const char* field, double now) const {
    const nlohmann::json* b = before(table, key);
    if (b == nullptr || !b->contains(field)) return "";
    const double was = b->value(field, 0.0);
    char text[64];
    std::snprintf(text, sizeof text, " %10.2f %8.2f", was, now / std::max(1e-9, was));
    return text;
  }
  void add(const std::string& table, nlohmann::json row) { now_[table].push_back(std::move(row)); }
  void set(const std::string& table, nlohmann::json value) { now_[table] = std::move(value); }
  void save(const std::string& path) const {
    if (path.empty()) return;
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    nlohmann::json out_json = now_;
    out_json["cpu"] = cpu_model();
    out_json["date"] = date;
    std::ofstream out(path);
    out << out_json.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "runtime_bench: cannot write --save %s\n", path.c_str());
      std::exit(2);
    }
    std::printf("saved this run's rows to %s (compare a later run with --baseline %s)\n", path.c_str(), path.c_str());
  }

 private:
  nlohmann::json before_;
  nlohmann::json now_ = nlohmann::json::object();
};

/// The steps of a steady:N run with at least 90% of its most aircraft in
/// the air: ~30 steps at every N, where the steps at the very most are 3-6
/// and include the last wave's arrival (a tenth of the agents discovered
/// at once, which the lockstep step waits for).
struct Plateau {
  int steps = 0;
  int in_air = 0;  // median over those steps
  double p50_ms = 0, p90_ms = 0;
};

Plateau plateau_of(const nlohmann::json& sim_stats) {
  Plateau p;
  const auto& per_step = sim_stats.value("per_step", nlohmann::json::object());
  const auto active = per_step.value("active", std::vector<int>{});
  const auto wall_us = per_step.value("wall_us", std::vector<double>{});
  const int most = active.empty() ? 0 : *std::max_element(active.begin(), active.end());
  std::vector<double> walls, counts;
  for (std::size_t i = 0; i < active.size() && i < wall_us.size(); ++i) {
    if (active[i] * 10 < most * 9) continue;
    walls.push_back(wall_us[i] / 1e3);
    counts.push_back(active[i]);
  }
  if (walls.empty()) return p;
  p.steps = static_cast<int>(walls.size());
  p.in_air = static_cast<int>(median(counts));
  p.p50_ms = median(walls);
  std::sort(walls.begin(), walls.end());
  p.p90_ms = walls[std::min(walls.size() - 1, walls.size() * 9 / 10)];
  return p;
}

/// The step-time table: N agent processes in the air at once (steady:N:180,
/// plain policy, lockstep), under each discovery mode asked for, each row
/// beside the first mode's row of the same N and beside a saved baseline.
struct SteadyTable {
  std::vector<int> scale{10, 50, 100, 200, 500};
  std::vector<std::string> discovery;  // "simple", "hub"; empty: the supervisor's choice
};

/// The shell prefix that runs a supervisor under discovery `mode`.
std::string discovery_env(const std::string& mode) {
  if (mode == "simple") return "ATC_DDS_DISCOVERY=simple ";
  if (mode == "hub") return "ATC_DDS_DISCOVERY=hub ";  // the supervisor as discovery server (discovery.h)
  return "";
}

/// `run(args, name, env)` runs one distributed simulation.
template <typename RunFn>
void steady_table(const SteadyTable& t, Rows& rows, RunFn&& run) {
  const std::vector<std::string> modes = t.discovery.empty() ? std::vector<std::string>{"default"} : t.discovery;
  std::printf("\nstep time with N aircraft processes in the air at once (steady:N:180 sector, plain policy, lockstep)\n");
  std::printf("%-5s %-9s %7s %12s %12s %9s %13s %8s %7s %7s %8s %8s %11s %9s %7s %7s | %8s %11s |%s\n", "N", "discovery",
              "in air", "step p50 ms", "step p90 ms", "@max p50", "ms per agent", "wall s", "CPU s", "sw/adv", "RSS MB", "PSS MB",
              "agent ms/adv", "start ms", "holds", "found", "x first", "per agent x",
              rows.has_baseline() ? " before p50 x before | before ms/agent x before" : "");
  std::map<std::string, std::pair<double, double>> per_agent_range;  // mode -> (at the smallest N, at the largest)
  std::map<std::string, std::map<int, double>> per_agent_at;         // mode -> N -> ms per agent
  for (int n : t.scale) {
    double first_p50 = 0;
    for (const std::string& mode : modes) {
      // One wave of arrivals (a tenth of the aircraft, one per route) started
      // ahead at most: 500 agents starting at once on 2 cores starve the
      // discovery of every one of them past the first-sweep timeout.
      const int waiting = std::max(6, n / 10);
      const Distributed d = run("--case steady:" + std::to_string(n) +
                                    ":180 --policy baseline --seed 1 --launch-lead 5 --max-waiting-agents " +
                                    std::to_string(waiting),
                                "steady_" + std::to_string(n) + "_" + mode, discovery_env(mode));
      const Plateau plateau = plateau_of(d.sim_stats);
      const int in_air = plateau.in_air;
      const double p50 = plateau.p50_ms, p90 = plateau.p90_ms;
      const double at_max_p50 =
          d.sim_stats.value("/step_wall_us_at_max_active/p50"_json_pointer, 0.0) / 1e3;  // the sim's own, few steps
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
      per_agent_at[mode][n] = per_agent;
      const nlohmann::json key = {{"n", n}, {"discovery", mode}};
      const std::string was = rows.beside("steady", key, "p50_ms", p50) +
                              (rows.before("steady", key) ? " |" + rows.beside("steady", key, "per_agent_ms", per_agent) : "");
      const double switches = d.context_switches / std::max(1.0, d.sim_stats.value("advisories", 0.0));
      std::printf("%-5d %-9s %7d %12.2f %12.2f %9.1f %13.3f %8.1f %7.1f %7.1f %8.1f %8.1f %11.3f %9.0f %7d %7d | %8.2f %11.2f |%s%s\n",
                  n, mode.c_str(), in_air, p50, p90, at_max_p50, per_agent, d.wall_s, d.cpu_s, switches, rss, d.memory.pss_mb, ms_per_adv,
                  start_ms, d.sim_stats.value("holds_forced", 0), d.sim_stats.value("peers_found_again", 0),
                  p50 / std::max(1e-9, first_p50), per_agent / std::max(1e-9, range.first), was.c_str(),
                  d.ok ? "" : d.cut ? "  (DID NOT FINISH: stopped at the run limit)" : "  (FAILED)");
      rows.add("steady", {{"n", n}, {"discovery", mode}, {"in_air", in_air}, {"p50_ms", p50}, {"p90_ms", p90}, {"plateau_steps", plateau.steps}, {"at_max_p50_ms", at_max_p50},
                          {"per_agent_ms", per_agent}, {"wall_s", d.wall_s}, {"cpu_s", d.cpu_s},
                          {"switches_per_advisory", switches}, {"agent_rss_mb", rss},
                          {"agent_pss_mb", d.memory.pss_mb}, {"agent_rss_sampled_mb", d.memory.rss_mb},
                          {"agents_sampled", d.memory.agents}, {"agent_ms_per_advisory", ms_per_adv},
                          {"agent_start_ms", start_ms}, {"holds_forced", d.sim_stats.value("holds_forced", 0)},
                          {"ok", d.ok}});
    }
  }
  for (const auto& [mode, range] : per_agent_range) {
    std::printf("per-agent step cost, %s discovery: %.3f ms at N = %d, %.3f ms at N = %d: %.2fx\n", mode.c_str(),
                range.first, t.scale.front(), range.second, t.scale.back(), range.second / std::max(1e-9, range.first));
    const auto& at = per_agent_at[mode];
    if (at.count(10) != 0 && at.count(200) != 0) {
      const double x = at.at(200) / std::max(1e-9, at.at(10));
      std::printf("  at N = 200 over N = 10: %.2fx (target: within 2x)%s\n", x, x <= 2.0 ? ": met" : ": not met");
    }
  }
  // The same lockstep fan-out without DDS: what the kernel alone costs per
  // agent as the processes grow (atc_fanout_floor).
  std::string counts;
  for (int n : t.scale) counts += (counts.empty() ? "" : ",") + std::to_string(n);
  std::printf("\nfloor: the same lockstep with N processes over UDP loopback and no DDS (atc_fanout_floor)\n");
  std::fflush(stdout);
  const std::string floor = atc::build_executable("supervisor/atc_fanout_floor") + " --agents " + counts;
  if (std::system(floor.c_str()) != 0) std::printf("(atc_fanout_floor failed)\n");
  std::printf("(step p50, p90, in air: over the steps with at least 90%% of the run's most aircraft in the air (~30);\n"
              " @max p50 = over the few steps at the very most (the simulator's figure, with the last arrivals).\n"
              " ms per agent = step p50 / aircraft in the air; x first = p50 / the first discovery mode's p50 at that\n"
              " N; per agent x = ms per agent / its value at the smallest N; before = the --baseline file's row.\n"
              " sw/adv = context switches of all the run's processes per advisory. RSS MB = the agents' peak resident set (median, their own count); PSS MB = their proportional set\n"
              " size (median, /proc/PID/smaps_rollup, sampled while most flew): shared pages counted once among all.\n"
              " agent ms/adv, start ms = the agents' CPU clocks: flying per advisory, exec to the first decision.\n"
              " Discovery: simple = the QoS profile's, hub = the supervisor as discovery server, idl/wire/discovery.h;\n"
              " default = the supervisor's choice. At most max(6, N/10) agents are started ahead of their aircraft.)\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Domain 40: the vast port mapping that steady:500 takes has domains 0..45 (port_mapping.h).
  int rounds = 3, domain = 40;
  SteadyTable steady;
  std::string save_path, baseline_path;
  std::vector<int>& scale = steady.scale;
  bool steady_only = false;
  double run_limit_s = 600;  // steady:500 takes ~4 min; the hub there never finished
  std::string keep_logs;  // copy every run's results and logs here (empty: none)
  CLI::App app{"atc_runtime_bench: the distributed runtime against the in-process runner, side by side."};
  app.add_option("--rounds", rounds, "Interleaved rounds of the 30-aircraft runs (the median is shown)")
      ->check(CLI::Range(1, 100));
  app.add_option("--scale", scale, "Aircraft processes in the air at once for the step-time table")
      ->delimiter(',')
      ->check(CLI::Range(1, 600));
  atc::wire::add_domain_option(app, domain, "DDS domain id of the runs");
  app.add_option("--keep-logs", keep_logs, "Copy every run's results and logs into this directory");
  app.add_option("--discovery", steady.discovery,
                 "Step-time table: discovery modes to run each N under, side by side (hub, simple; default: the "
                 "supervisor's choice, hub on one host)")
      ->delimiter(',')
      ->check(CLI::IsMember({"simple", "hub"}));
  app.add_option("--save", save_path, "Write this run's rows to this JSON file (a baseline for --baseline)");
  app.add_option("--baseline", baseline_path, "Print each row beside this earlier --save file's, with the ratio")
      ->check(CLI::ExistingFile);
  app.add_option("--run-limit", run_limit_s, "Wall seconds a distributed run may take before it is stopped")
      ->check(CLI::Range(10.0, 86400.0));
  app.add_flag("--steady-only", steady_only, "Only the step-time table (skip the 30-aircraft runs and floors)");
  std::string keystore_script = "deploy/security/make_keystore.sh";
  app.add_option("--keystore-script", keystore_script,
                 "The keystore command for the secure rows (DDS-Security, SIGN and ENCRYPT); a missing one skips them");
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured, also in a file
  std::printf("CPU: %s, %u logical CPUs; load average at the start: %s\n", cpu_model().c_str(),
              std::thread::hardware_concurrency(), load_average().c_str());
  Rows rows(baseline_path);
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
    steady_table(steady, rows, [&](const std::string& args, const std::string& name, const std::string& env) {
      const Distributed d = run_distributed(args, domain, tmp / name, run_limit_s, env);
      stop_if_asked(stop, tmp_dir);
      keep(tmp / name);
      return d;
    });
  };
  if (steady_only) {
    run_steady();
    rows.save(save_path);
    std::printf("load average at the end: %s\n", load_average().c_str());
    return 0;  // ~TempDir removes the directory
  }

  std::printf("ATC-DODA runtime: one 30-aircraft simulation of case B, in process vs distributed lockstep "
              "(median of %d interleaved rounds)\n", rounds);
  std::printf("%-9s %11s %13s %7s %9s %12s | %10s %10s %10s | %12s %12s %8s %12s %9s |%s\n", "policy", "in-proc s",
              "distributed s", "ratio", "CPU s", "switches/adv", "rtt p50 ms", "rtt p90 ms", "rtt p99 ms", "agent RSS MB",
              "max RSS MB", "PSS MB", "agent CPU ms", "start ms", rows.has_baseline() ? " before ratio x before" : "");
  AgentCpu dado_agents;    // of the last DA+DO run
  double dado_sim_cpu_s = 0;  // airspace_sim's CPU in that run
  double dado_inproc_s = 0;  // median
  double dado_dist_s = 0, dado_cpu_s = 0, dado_rtt_p50_ms = 0, dado_start_ms = 0;  // medians / the last plain DA+DO run
  for (const std::string policy : {"baseline", "da+do"}) {
    std::vector<double> inproc, dist, cpu, switches, pss;
    Distributed last;
    for (int r = 0; r < rounds; ++r) {
      const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(r);
      inproc.push_back(in_process_s(policy, seed));
      last = run_distributed("--case B --policy " + policy + " --seed " + std::to_string(seed), domain, tmp / policy,
                             run_limit_s);
      stop_if_asked(stop, tmp_dir);
      keep(tmp / policy);
      if (!last.ok) std::fprintf(stderr, "distributed run failed, see %s.log\n", (tmp / policy).c_str());
      dist.push_back(last.wall_s);
      cpu.push_back(last.cpu_s);
      pss.push_back(last.memory.pss_mb);
      switches.push_back(last.context_switches / std::max(1.0, last.sim_stats.value("advisories", 0.0)));
    }
    const auto ms = [&](const char* q) { return last.sim_stats.value("/round_trip_us"_json_pointer / q, 0.0) / 1e3; };
    const auto mb = [&](const char* q) {
      return last.agent_stats.value("/agent_peak_rss_kb"_json_pointer / q, 0.0) / 1024.0;
    };
    const double ratio = median(dist) / median(inproc);
    const double start_ms = last.agent_cpu.start_ms / std::max(1, last.agent_cpu.agents);
    const nlohmann::json key = {{"policy", policy}};
    std::printf("%-9s %11.3f %13.2f %7.1f %9.2f %12.1f | %10.2f %10.2f %10.2f | %12.1f %12.1f %8.1f %12.0f %9.0f |%s%s\n",
                policy.c_str(), median(inproc), median(dist), ratio, median(cpu), median(switches), ms("p50"), ms("p90"),
                ms("p99"), mb("median"), mb("max"), median(pss),
                last.agent_stats.value("/agent_cpu_ms/median"_json_pointer, 0.0), start_ms,
                rows.beside("runtime", key, "ratio", ratio).c_str(), last.ok ? "" : "  (FAILED)");
    rows.add("runtime", {{"policy", policy}, {"inproc_s", median(inproc)}, {"distributed_s", median(dist)},
                         {"ratio", ratio}, {"cpu_s", median(cpu)}, {"rtt_p50_ms", ms("p50")},
                         {"agent_rss_mb", mb("median")}, {"agent_pss_mb", median(pss)}, {"agent_start_ms", start_ms},
                         {"ok", last.ok}});
    if (policy == "da+do") {
      dado_dist_s = median(dist);
      dado_cpu_s = median(cpu);
      dado_rtt_p50_ms = ms("p50");
      dado_start_ms = start_ms;
      dado_agents = last.agent_cpu;
      dado_sim_cpu_s = last.agent_stats.value("sim_cpu_ms", 0.0) / 1e3;
      dado_inproc_s = median(inproc);
    }
  }
  std::printf("distributed DA+DO / in process: %.1fx (target on 2 cores: within 10x)%s\n",
              dado_dist_s / std::max(1e-9, dado_inproc_s), dado_dist_s <= 10 * dado_inproc_s ? ": met" : ": not met");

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
                             domain, tmp / run, run_limit_s);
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
    rows.set("floors", {{"participants_30_wall_s", median(wall)}, {"participants_30_cpu_s", median(cpu)},
                        {"participants_30_ratio", median(wall) / median(inproc)}});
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
  rows.save(save_path);
  std::printf("load average at the end: %s\n", load_average().c_str());
  std::printf("(in-proc = run_simulation in this process, one thread, model loaded beforehand; distributed = the\n"
              " supervisor command's wall time, process starts and DDS discovery included. CPU s = user + system\n"
              " CPU of all the run's processes (2 cores: at most twice the wall time); switches/adv = their context\n"
              " switches (voluntary and involuntary) per advisory the simulator received. rtt = advisory round\n"
              " trip seen by airspace_sim. RSS, agent CPU = peak resident set and CPU time of an aircraft_agent\n"
              " process (median); rtt, RSS and agent CPU are of the last round; PSS = proportional set size of the\n"
              " agents (median of the sample with the most alive, median of the rounds); start ms = an agent's CPU\n"
              " from its start to its first decision (mean). holds forced = advisories that missed the 60 s lockstep\n"
              " timeout: the aircraft held speed, the run went on.\n"
              " found again = live agents airspace_sim had dropped for their DDS lease and then found again.)\n");
  return 0;  // ~TempDir removes the directory
}
