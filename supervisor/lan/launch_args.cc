#include "supervisor/lan/launch_args.h"

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <system_error>

#include "doda/catalog/policy_catalog.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

/// Bounds of the numbers a request carries: generous for any real run,
/// tight enough that nothing absurd reaches a program.
constexpr std::uint32_t kMaxSimulationIndex = 999999;
constexpr std::uint32_t kMaxAircraft = 10000;
constexpr std::uint32_t kMaxAircraftId = 1000000;
constexpr std::uint32_t kMaxIncarnation = 100000;
constexpr std::uint32_t kMaxPid = 4194304;  // Linux's pid_max limit
constexpr double kMaxSeconds = 86400.0;
// A supervisor sends its simulator's step timeout (up to kMaxSeconds) plus the first-sweep timeout.
constexpr double kMaxSweepGapS = kMaxSeconds + 3600.0;
constexpr double kMaxTimeScale = 10000.0;

std::string text(double v) {  // exact: the program reads back the supervisor's double
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Verdict refuse(Refusal r, std::string why) { return {r, std::move(why)}; }

/// A finite number in [lo, hi] (`lo_open`: in (lo, hi]).
bool in_range(double v, double lo, double hi, bool lo_open = false) {
  return std::isfinite(v) && v <= hi && (lo_open ? v > lo : v >= lo);
}

/// Whether `name` is a plain file name: no directory, no "..", no leading
/// dot, only letters, digits and ._- (so nothing a shell or a path could
/// read otherwise).
bool plain_name(const std::string& name) {
  static const std::regex kPlain("[A-Za-z0-9_][A-Za-z0-9._-]*");
  return !name.empty() && name.size() <= 128 && std::regex_match(name, kPlain) && name.find("..") == std::string::npos;
}

/// `name` in the first of `dirs` that holds it as a regular file whose real
/// path (links followed) stays inside that directory.
std::optional<fs::path> find_in(const std::string& name, const std::vector<fs::path>& dirs) {
  for (const fs::path& d : dirs) {
    std::error_code ec;
    const fs::path root = fs::canonical(d, ec);
    if (ec) continue;
    const fs::path file = fs::canonical(root / name, ec);
    if (ec || !fs::is_regular_file(file, ec)) continue;
    const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
    if (r == root.end()) return file;
  }
  return std::nullopt;
}

std::string list(const std::vector<fs::path>& dirs) {
  std::string s;
  for (const fs::path& d : dirs) s += (s.empty() ? "" : ", ") + d.string();
  return s.empty() ? "none" : s;
}

bool shipped_case(const std::string& c) {
  static const std::regex kShipped("[A-D]|steady:[0-9]{1,5}(:[0-9]{1,3})?");
  return std::regex_match(c, kShipped);
}

/// --case and the traffic options of the run, both programs' alike.
Verdict scenario_args(const msg::LaunchRun& run, const LauncherConfig& c, std::vector<std::string>& a) {
  const std::string scenario = run.scenario().to_string();
  if (shipped_case(scenario)) {
    a.insert(a.end(), {"--case", scenario});
  } else if (!plain_name(scenario)) {
    return refuse(Refusal::kBadField, "scenario '" + scenario +
                                          "' is neither a shipped case (A-D, steady:N) nor a plain file name");
  } else if (const auto file = find_in(scenario, c.scenario_dirs)) {
    a.insert(a.end(), {"--case", file->string()});
  } else {
    return refuse(Refusal::kNotAllowed, "scenario '" + scenario + "' is in none of the launcher's scenario directories (" +
                                            list(c.scenario_dirs) + "; atc_launcher --scenario-dir)");
  }
  switch (run.density()) {
    case msg::DENSITY_OF_SCENARIO: break;
    case msg::DENSITY_DEFAULT: a.insert(a.end(), {"--density", "default"}); break;
    case msg::DENSITY_HIGH: a.insert(a.end(), {"--density", "high"}); break;
    case msg::DENSITY_LOW: a.insert(a.end(), {"--density", "low"}); break;
    case msg::DENSITY_CUSTOM:
      if (!in_range(run.interarrival_min_s(), 0.0, kMaxSeconds, true) ||
          !in_range(run.interarrival_max_s(), run.interarrival_min_s(), kMaxSeconds)) {
        return refuse(Refusal::kBadField, "interarrival " + text(run.interarrival_min_s()) + ":" +
                                              text(run.interarrival_max_s()) + " s is not 0 < MIN <= MAX <= 86400");
      }
      a.insert(a.end(), {"--interarrival", text(run.interarrival_min_s()) + ":" + text(run.interarrival_max_s())});
      break;
    default: return refuse(Refusal::kBadField, "density " + std::to_string(run.density()) + " is no LaunchDensity");
  }
  if (run.aircraft() > kMaxAircraft) {
    return refuse(Refusal::kBadField, "aircraft " + std::to_string(run.aircraft()) + " is more than " +
                                          std::to_string(kMaxAircraft));
  }
  if (run.aircraft() > 0) a.insert(a.end(), {"--aircraft", std::to_string(run.aircraft())});
  switch (run.on_los()) {
    case msg::ON_LOS_OF_SCENARIO: break;
    case msg::ON_LOS_REMOVE: a.insert(a.end(), {"--on-los", "remove"}); break;
    case msg::ON_LOS_CONTINUE: a.insert(a.end(), {"--on-los", "continue"}); break;
    default: return refuse(Refusal::kBadField, "on_los " + std::to_string(run.on_los()) + " is no LaunchOnLos");
  }
  return {};
}

Verdict time_args(const msg::LaunchRun& run, std::vector<std::string>& a) {
  if (run.time_mode() == msg::TIME_LOCKSTEP) return {};
  if (run.time_mode() != msg::TIME_REALTIME) {
    return refuse(Refusal::kBadField, "time mode " + std::to_string(run.time_mode()) + " is no LaunchTimeMode");
  }
  if (!in_range(run.time_scale(), 0.0, kMaxTimeScale, true)) {
    return refuse(Refusal::kBadField, "time scale " + text(run.time_scale()) + " is not in (0, 10000]");
  }
  a.insert(a.end(), {"--realtime", "--time-scale", text(run.time_scale())});
  return {};
}

Verdict simulator_args(const msg::LaunchRequest& r, const LauncherConfig& c, std::vector<std::string>& a) {
  const msg::LaunchSimulator& s = r.simulator();
  if (r.process_key() != kSimProcessKey) {
    return refuse(Refusal::kBadField, "the simulator's process key is 4294967295, not " + std::to_string(r.process_key()));
  }
  if (!in_range(s.advisory_timeout_s(), 0.0, kMaxSeconds, true)) {
    return refuse(Refusal::kBadField, "advisory timeout " + text(s.advisory_timeout_s()) + " s is not in (0, 86400]");
  }
  if (s.supervisor_pid() > kMaxPid) {
    return refuse(Refusal::kBadField, "supervisor pid " + std::to_string(s.supervisor_pid()) + " is no process id");
  }
  a.insert(a.end(), {"--advisory-timeout", text(s.advisory_timeout_s()), "--supervisor-pid",
                     std::to_string(s.supervisor_pid())});
  if (s.write_stats()) a.insert(a.end(), {"--stats", (c.run_dir / (simulation_stem(r.run().simulation_index()) + "_stats.json")).string()});
  return {};
}

Verdict agent_args(const msg::LaunchRequest& r, const LauncherConfig& c, std::vector<std::string>& a) {
  const msg::LaunchAgent& g = r.agent();
  if (r.process_key() > kMaxAircraftId) {
    return refuse(Refusal::kBadField, "aircraft id " + std::to_string(r.process_key()) + " is more than " +
                                          std::to_string(kMaxAircraftId));
  }
  if (g.sim_pid() > kMaxPid) return refuse(Refusal::kBadField, "sim pid " + std::to_string(g.sim_pid()) + " is no process id");
  a.insert(a.end(), {"--aircraft-id", std::to_string(r.process_key()), "--incarnation", std::to_string(r.incarnation()),
                     "--sim-pid", std::to_string(g.sim_pid())});
  const std::string policy = g.policy().to_string();
  const std::vector<std::string> known = policy_names();
  if (std::find(known.begin(), known.end(), policy) == known.end()) {
    return refuse(Refusal::kNotAllowed, "policy '" + policy + "' is not a known policy");
  }
  a.insert(a.end(), {"--policy", policy});
  const std::string model = g.model().to_string();
  if (!model.empty()) {
    if (!plain_name(model)) {
      return refuse(Refusal::kBadField, "model '" + model + "' is not a plain file name (no directory, no '..')");
    }
    const auto file = find_in(model, c.model_dirs);
    if (!file) {
      return refuse(Refusal::kNotAllowed, "model '" + model + "' is in none of the launcher's model directories (" +
                                              list(c.model_dirs) + "; atc_launcher --model-dir)");
    }
    a.insert(a.end(), {"--model", file->string()});
  }
  // DodaConfig::check()'s bounds (doda/voting/doda_config.h).
  if (g.doda_n() < 1 || g.doda_n() > 1000 || g.doda_m() < 1 || g.doda_m() > 1000) {
    return refuse(Refusal::kBadField, "DODA n " + std::to_string(g.doda_n()) + ", m " + std::to_string(g.doda_m()) +
                                          ": each must be in [1, 1000]");
  }
  if (!in_range(g.doda_p(), 0.0, 0.9) || !in_range(g.doda_a(), 0.0, 1.0)) {
    return refuse(Refusal::kBadField, "DODA p " + text(g.doda_p()) + ", a " + text(g.doda_a()) +
                                          ": p must be in [0, 0.9], a in [0, 1]");
  }
  const char* action = g.doda_action() == msg::DODA_ACTION_SAMPLE   ? "sample"
                       : g.doda_action() == msg::DODA_ACTION_ARGMAX ? "argmax"
                                                                    : nullptr;
  const char* vote = g.doda_vote() == msg::DODA_VOTE_HARD ? "hard" : g.doda_vote() == msg::DODA_VOTE_SOFT ? "soft" : nullptr;
  if (action == nullptr || vote == nullptr) return refuse(Refusal::kBadField, "DODA action or vote is out of its enum");
  a.insert(a.end(), {"--doda-n", std::to_string(g.doda_n()), "--doda-m", std::to_string(g.doda_m()), "--doda-p",
                     text(g.doda_p()), "--doda-a", text(g.doda_a()), "--doda-action", action, "--doda-vote", vote});
  if (g.deadline_s() != 0.0) {
    if (!in_range(g.deadline_s(), 0.0, 3600.0, true)) {
      return refuse(Refusal::kBadField, "deadline " + text(g.deadline_s()) + " s is not 0 (none) or in (0, 3600]");
    }
    a.insert(a.end(), {"--deadline", text(g.deadline_s())});
  }
  if (g.first_sweep_timeout_s() != 0.0) {
    if (!in_range(g.first_sweep_timeout_s(), 0.0, 3600.0, true)) {
      return refuse(Refusal::kBadField, "first-sweep timeout " + text(g.first_sweep_timeout_s()) +
                                            " s is not 0 (the agent's default) or in (0, 3600]");
    }
    a.insert(a.end(), {"--first-sweep-timeout", text(g.first_sweep_timeout_s())});
  }
  if (g.sweep_gap_timeout_s() != 0.0) {
    if (!in_range(g.sweep_gap_timeout_s(), 0.0, kMaxSweepGapS, true)) {
      return refuse(Refusal::kBadField, "sweep-gap timeout " + text(g.sweep_gap_timeout_s()) +
                                            " s is not 0 (the agent's default) or in (0, " + text(kMaxSweepGapS) + "]");
    }
    a.insert(a.end(), {"--sweep-gap-timeout", text(g.sweep_gap_timeout_s())});
  }
  if (g.write_trace()) {
    char name[96];
    std::snprintf(name, sizeof name, "_aircraft_%03u.%u.trace.csv", r.process_key(), r.incarnation());
    a.insert(a.end(), {"--trace", (c.run_dir / (simulation_stem(r.run().simulation_index()) + name)).string()});
  }
  return {};
}

}  // namespace

const char* refusal_name(Refusal r) {
  switch (r) {
    case Refusal::kNone: return "accepted";
    case Refusal::kBadField: return "bad field";
    case Refusal::kNotAllowed: return "not allowed";
    case Refusal::kNotYours: return "not the requester's process";
    case Refusal::kOverQuota: return "over the requester's quota";
    case Refusal::kAtCapacity: return "at capacity";
    case Refusal::kStartFailed: return "start failed";
  }
  return "?";
}

std::string simulation_stem(std::uint32_t simulation_index) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "sim_%04u", simulation_index);
  return buf;
}

std::optional<int> signal_number(msg::LaunchSignal kind) {
  switch (kind) {
    case msg::SIGNAL_TERM: return SIGTERM;
    case msg::SIGNAL_KILL: return SIGKILL;
    case msg::SIGNAL_INT: return SIGINT;
    case msg::SIGNAL_STOP: return SIGSTOP;
    case msg::SIGNAL_CONT: return SIGCONT;
  }
  return std::nullopt;
}

std::optional<msg::LaunchSignal> signal_kind(int signal_number) {
  switch (signal_number) {
    case SIGTERM: return msg::SIGNAL_TERM;
    case SIGKILL: return msg::SIGNAL_KILL;
    case SIGINT: return msg::SIGNAL_INT;
    case SIGSTOP: return msg::SIGNAL_STOP;
    case SIGCONT: return msg::SIGNAL_CONT;
    default: return std::nullopt;
  }
}

Verdict build_launch_command(const msg::LaunchRequest& r, const LauncherConfig& c, LaunchCommand& out) {
  out = {};
  const msg::LaunchRun& run = r.run();
  if (run.simulation_index() > kMaxSimulationIndex) {
    return refuse(Refusal::kBadField, "simulation index " + std::to_string(run.simulation_index()) + " is more than " +
                                          std::to_string(kMaxSimulationIndex));
  }
  if (r.incarnation() > kMaxIncarnation) {
    return refuse(Refusal::kBadField, "incarnation " + std::to_string(r.incarnation()) + " is more than " +
                                          std::to_string(kMaxIncarnation));
  }
  const bool sim = r.program() == msg::AIRSPACE_SIM;
  if (!sim && r.program() != msg::AIRCRAFT_AGENT) {
    return refuse(Refusal::kBadField, "program " + std::to_string(r.program()) + " is no LaunchProgram");
  }
  std::vector<std::string> a{sim ? c.sim_binary : c.agent_binary};
  if (Verdict v = scenario_args(run, c, a); !v.accepted()) return v;
  a.insert(a.end(), {"--seed", std::to_string(run.seed()), "--run-id", std::to_string(r.run_id())});
  if (sim) {  // the agent follows the simulator's clock; in real time it has a deadline instead
    if (Verdict v = time_args(run, a); !v.accepted()) return v;
  }
  if (Verdict v = sim ? simulator_args(r, c, a) : agent_args(r, c, a); !v.accepted()) return v;
  a.insert(a.end(), {"--qos", c.qos, "--domain", std::to_string(c.domain)});
  if (!c.keystore.empty()) a.insert(a.end(), {"--secure", c.keystore});
  out.argv = std::move(a);
  const std::string stem = simulation_stem(run.simulation_index());
  out.log_file = (c.run_dir / (stem + (sim ? ".log" : "_agents.log"))).string();
  return {};
}

}  // namespace atc
