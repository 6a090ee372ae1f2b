#include "supervisor/simulation_driver.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "aircraft_agent/exit_codes.h"
#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/lockstep.h"
#include "supervisor/process/child_process.h"
#include "supervisor/remote_launch.h"

namespace atc {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Replacements of agents no sweep reached that lockstep waits for, per aircraft.
constexpr std::uint32_t kSweepRetriesAwaited = 2;

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}


}  // namespace

struct SimulationDriver::Simulation {
  int index;
  std::uint64_t seed;
  std::uint64_t run_id;  // unique on the wire across runs of this machine; results never depend on it
  std::string stem;      // logs/sim_NNNN
  SimulationCounts& counts;
  LaunchPlan plan;
  ResultCollector collector;
  std::map<AircraftId, AgentSlot> agents{};
  std::unique_ptr<ManagedProcess> sim{};
  Clock::time_point start{};
  std::optional<Clock::time_point> sim_exit{};  // when the simulator was first seen gone
  bool sweep_wait_logged = false;
  bool secure = false;  // DDS-Security on (--secure)

  std::string agents_log() const { return stem + "_agents.log"; }
  /// Only the simulator this supervisor started may report events.
  bool from_sim(const eprosima::fastrtps::rtps::GUID_t& writer) {
    // Secure: access control lets only airspace_sim write events (no pid in its GUID then).
    const bool ok = secure || wire::written_by(writer, static_cast<std::uint32_t>(sim->pid()));
    counts.foreign_samples += ok ? 0 : 1;
    return ok;
  }
};

SimulationDriver::SimulationDriver(const SupervisorOptions& options, std::shared_ptr<const Sector> sector,
                                   Executables executables, const SupervisorEndpoints& endpoints,
                                   LaunchClient* launchers, const std::atomic<bool>& stop, RunHooks* hooks)
    : o_(options),
      sector_(std::move(sector)),
      exe_(std::move(executables)),
      dds_(endpoints),
      launchers_(launchers),
      stop_(stop),
      hooks_(hooks),
      // Agents started here (no --hosts) get identities minted in OUT/identities;
      // a launcher mints for the agents it starts.
      minter_(o_.hosts > 0 ? std::string() : o_.keystore, "supervisor", fs::path(o_.out_dir) / "identities") {}

void SimulationDriver::log(const std::string& m) const { log_line("supervisor", m); }

std::optional<SimulationResult> SimulationDriver::run(int index, ProgressBar& bar, SimulationCounts& counts) {
  const std::uint64_t seed = o_.seed + static_cast<std::uint64_t>(index);
  const std::uint64_t run_id = CounterRng::derive_key(static_cast<std::uint64_t>(::getpid()),
                                                      RngPurpose::kSeedDerivation, seed,
                                                      static_cast<std::uint64_t>(index)) >> 12;
  std::vector<SpawnEvent> schedule = make_spawn_schedule(sector_->scenario(), seed);
  const std::size_t scheduled = schedule.size();
  Simulation s{.index = index,
               .seed = seed,
               .run_id = run_id,
               .stem = (fs::path(o_.out_dir) / "logs" / fmt("sim_%04d", index)).string(),
               .counts = counts,
               .plan = LaunchPlan(std::move(schedule), sector_->decision_interval_s(), o_.launch_lead_s,
                                  o_.max_waiting_agents),
               .collector = ResultCollector(run_id, scheduled)};
  s.secure = !o_.keystore.empty();
  if (!start_simulator(s)) return std::nullopt;

  s.start = Clock::now();
  while (!stop_.load()) {
    take_events(s);
    if (launchers_) {
      for (const std::string& h : launchers_->pump()) {
        log(fmt("simulation %d: host %s lost (silent for %g s)", index, h.c_str(), o_.host_timeout_s));
      }
    }
    if (!launch_due_agents(s) || !replace_dead_agents(s)) break;
    report(s, bar);
    if (s.collector.finished() || s.collector.aborted()) break;
    if (s.sim->poll()) {
      // It lingers until told (SIGTERM at the end) or 30 s: gone before the
      // result is complete, it crashed or nothing more will come.
      if (!s.sim_exit) s.sim_exit = Clock::now();
      if (!s.sim->status()->ok() || Clock::now() - *s.sim_exit > std::chrono::seconds(2)) break;
    }
    dds_.loop->wait(next_deadline(s));
  }
  wait_for_last_sweeps(s);
  stop_processes(s);
  return result_of(s);
}

std::vector<std::string> SimulationDriver::common_args(std::uint64_t seed, std::uint64_t run_id) const {
  std::vector<std::string> a = o_.scenario.to_args();
  a.insert(a.end(), {"--seed", std::to_string(seed), "--run-id", std::to_string(run_id), "--domain",
                     std::to_string(o_.domain), "--qos", o_.qos});
  if (!o_.keystore.empty()) a.insert(a.end(), {"--secure", o_.keystore});
  return a;
}

EventLoop::Clock::time_point SimulationDriver::next_deadline(const Simulation& s) const {
  Clock::time_point next = Clock::now() + std::chrono::seconds(1);
  const auto earlier = [&](Clock::time_point t) { next = std::min(next, t); };
  if (s.sim_exit) earlier(*s.sim_exit + std::chrono::milliseconds(2001));
  if (o_.record_tracks && !o_.realtime && !s.collector.has_sweeps()) earlier(s.start + std::chrono::milliseconds(30001));
  if (launchers_) {
    if (const auto t = launchers_->hosts().next_expiry()) earlier(*t);
  }
  if (hooks_) {
    if (const auto t = hooks_->next_tick()) earlier(*t);
  }
  return next;
}

/// Starts argv here (`host` "local") or through a host launcher: `host`,
/// or "" for the placement rule (host_directory.h).
std::unique_ptr<ManagedProcess> SimulationDriver::start_process(msg::LaunchProgram program, std::uint32_t key,
                                                                std::uint32_t incarnation, std::uint64_t run_id,
                                                                const std::vector<std::string>& argv,
                                                                const std::string& log_path, std::string host,
                                                                const std::function<RemoteParameters()>& remote) {
  if (host == "local") {
    if (program == msg::AIRCRAFT_AGENT && exe_.spawner != nullptr) return exe_.spawner->start(argv, log_path);
    return std::make_unique<ChildProcess>(argv, log_path);
  }
  if (host.empty()) {
    const std::optional<std::string> h = launchers_->hosts().place();
    if (!h) throw std::runtime_error("no host launcher has room for another process");
    host = *h;
  }
  // Typed: the launcher builds the command line itself (remote_launch.h).
  return launchers_->start(RemoteStart{host, run_id, key, incarnation, program, remote()});
}

bool SimulationDriver::start_simulator(Simulation& s) {
  std::vector<std::string> args{exe_.sim};
  for (const std::string& a : common_args(s.seed, s.run_id)) args.push_back(a);
  args.insert(args.end(), {"--advisory-timeout", fmt("%g", step_timeout_s()), "--supervisor-pid",
                           std::to_string(::getpid())});
  if (o_.realtime) args.insert(args.end(), {"--realtime", "--time-scale", fmt("%g", o_.time_scale)});
  if (o_.sim_stats) args.insert(args.end(), {"--stats", s.stem + "_stats.json"});
  try {
    s.sim = start_process(msg::AIRSPACE_SIM, kSimProcessKey, 0, s.run_id, args, s.stem + ".log",
                          o_.sim_host.empty() ? "local" : o_.sim_host,
                          [&] { return remote_simulator_parameters(o_, s.index, s.seed, step_timeout_s()); });
  } catch (const std::exception& e) {
    log(fmt("simulation %d: cannot start airspace_sim: %s", s.index, e.what()));
    return false;
  }
  // Agents are told the simulator's pid: a remote one must report it first.
  ManagedProcess& sim = *s.sim;
  dds_.loop->wait_until([&] { return sim.pid() != 0 || sim.poll(); }, Clock::now() + std::chrono::seconds(15));
  if (sim.pid() == 0) {
    log(fmt("simulation %d: airspace_sim on %s did not start: %s", s.index, sim.host().c_str(),
            sim.status() ? sim.status()->describe().c_str() : "no answer from its launcher"));
    return false;
  }
  return true;
}

void SimulationDriver::publish_roster(AircraftId id, std::uint64_t run_id, std::uint32_t pid, std::uint32_t incarnation,
                                      const std::string& host, bool retry_of_first) {
  msg::AgentRoster r;
  r.aircraft_id(id);
  r.run_id(run_id);
  r.agent_pid(pid);
  r.agent_incarnation(incarnation);
  r.host(host.empty() ? host_name() : host);
  r.retry_of_first(retry_of_first);
  dds_.roster.write(r);
}

// Discovery slows with the processes on the host: with ~500 on 2 cores a new
// agent could wait past 30 s for its first sweep, leave, and its aircraft
// held until a replacement came. So 0.15 s per aircraft, never under 30 s.
double SimulationDriver::first_sweep_timeout_s() const {
  return std::max(30.0, 0.15 * sector_->scenario().traffic.total_aircraft);
}

// A first agent that discovery never joined leaves after its first-sweep
// timeout and is retried; the step waits for the retry (retry_of_first) only
// while it still waits at all. At 60 s a steady:500 run (first-sweep
// timeout 75 s) held such an aircraft for a step before its retry came.
double SimulationDriver::step_timeout_s() const {
  return o_.advisory_timeout_s > 0.0 ? o_.advisory_timeout_s : std::max(wire::kDefaultStepTimeoutS, first_sweep_timeout_s() + 15.0);
}

void SimulationDriver::launch_agent(Simulation& s, AircraftId id, std::uint32_t incarnation, bool retry_of_first) {
  std::vector<std::string> args{exe_.agent, "--aircraft-id", std::to_string(id), "--incarnation",
                                std::to_string(incarnation), "--sim-pid", std::to_string(s.sim->pid())};
  for (const std::string& a : common_args(s.seed, s.run_id)) args.push_back(a);
  for (const std::string& a : policy_args(o_.policy)) args.push_back(a);
  // The DDS deadline in real time: one step plus half a step of jitter (as airspace_sim requests).
  const double deadline_s = o_.realtime ? 1.5 * sector_->decision_interval_s() / o_.time_scale : 0.0;
  if (o_.realtime) args.insert(args.end(), {"--deadline", fmt("%.17g", deadline_s)});
  if (o_.agent_traces) args.insert(args.end(), {"--trace", s.stem + fmt("_aircraft_%03u.%u.trace.csv", id, incarnation)});
  const double first_sweep_timeout_s = this->first_sweep_timeout_s();
  args.insert(args.end(), {"--first-sweep-timeout", fmt("%.17g", first_sweep_timeout_s)});
  // A healthy run sends a sweep at least every simulator step timeout; an
  // agent that waited that long plus the first-sweep timeout is cut off.
  const double sweep_gap_timeout_s = wire::sweep_gap_timeout_s(step_timeout_s(), first_sweep_timeout_s);
  args.insert(args.end(), {"--sweep-gap-timeout", fmt("%.17g", sweep_gap_timeout_s)});
  // DDS-Security: this agent's own identity, minted now; its --secure points at it (agent_minting.h).
  minter_.use_for_agent(args, {.aircraft = id, .run_id = s.run_id, .incarnation = incarnation});
  AgentSlot& slot = s.agents[id];
  slot.process = start_process(msg::AIRCRAFT_AGENT, id, incarnation, s.run_id, args, s.agents_log(),
                               o_.hosts > 0 ? "" : "local", [&] {
                                 return remote_agent_parameters(o_, s.index, s.seed,
                                                                static_cast<std::uint32_t>(s.sim->pid()), deadline_s,
                                                                first_sweep_timeout_s, sweep_gap_timeout_s);
                               });
  slot.incarnation = incarnation;
  slot.retry_of_first = retry_of_first;
  slot.listed = false;
  slot.end_seen = false;
  list_if_started(s, id, slot);
  ++s.counts.agents_started;
}

/// The roster names an agent once its process id is known.
void SimulationDriver::list_if_started(const Simulation& s, AircraftId id, AgentSlot& slot) {
  if (slot.listed || slot.process->pid() == 0) return;
  publish_roster(id, s.run_id, static_cast<std::uint32_t>(slot.process->pid()), slot.incarnation, slot.process->host(),
                 slot.retry_of_first);
  slot.listed = true;
}

void SimulationDriver::take_events(Simulation& s) {
  std::vector<wire::Received<msg::AircraftLifecycle>> lifecycle;
  std::vector<wire::Received<msg::SeparationEvent>> separation;
  std::vector<wire::Received<msg::SimClock>> clock;
  dds_.lifecycle.take(lifecycle);
  dds_.separation.take(separation);
  dds_.clock.take(clock);
  take_sweeps(s);
  for (const auto& e : lifecycle) {
    if (s.from_sim(e.writer)) s.collector.on_lifecycle(e.data);
  }
  for (const auto& e : separation) {
    if (s.from_sim(e.writer) && s.collector.on_separation(e.data)) {
      log(fmt("simulation %d: loss of separation at t=%.0f s between aircraft %u and %u, %.2f nm", s.index, e.data.t_s(),
              e.data.aircraft_a(), e.data.aircraft_b(), e.data.dist_m() / 1852.0));
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - s.start).count();
  for (const auto& c : clock) {
    if (s.from_sim(c.writer) && s.collector.on_clock(c.data)) s.plan.observe_clock(c.data.t_s(), wall);
  }
}

void SimulationDriver::take_sweeps(Simulation& s) {
  if (!o_.record_tracks) return;
  std::vector<wire::Received<msg::RadarSweep>> sweeps;
  dds_.sweeps.take(sweeps);
  for (const auto& w : sweeps) {
    if (s.from_sim(w.writer)) s.collector.on_sweep(w.data);
  }
}

// --record-tracks in lockstep: no agent starts before the first sweep has
// arrived here. The simulator keeps only its last 8 sweeps for a reader that
// matches late, and it cannot pass step 0 without agents; a reader that
// matched after 9 steps (seen on a LAN with 5% loss) missed steps 0-8. Not
// for ever: after 30 s agents start and a gap is logged.
bool SimulationDriver::holding_agents_for_sweeps(Simulation& s) {
  if (!o_.record_tracks || o_.realtime || s.collector.has_sweeps()) return false;
  if (Clock::now() - s.start < std::chrono::seconds(30)) return true;
  if (!s.sweep_wait_logged) {
    log(fmt("simulation %d: no radar sweep after 30 s; agents start, tracks.csv may lack steps", s.index));
  }
  s.sweep_wait_logged = true;
  return false;
}

/// Starts the agents whose aircraft enter soon. False if one cannot start.
bool SimulationDriver::launch_due_agents(Simulation& s) {
  if (exe_.spawner != nullptr) exe_.spawner->check();  // a dead spawner is said when it is seen, and restarted
  int waiting = 0;
  for (const auto& [id, slot] : s.agents) {
    waiting += slot.process->running() && !s.collector.is_active(id) && !s.collector.has_ended(id) ? 1 : 0;
  }
  try {
    if (s.sim->running() && !holding_agents_for_sweeps(s)) {
      for (AircraftId id : s.plan.due(s.collector.t_s(), waiting)) launch_agent(s, id, 0);
    }
    for (auto& [id, slot] : s.agents) list_if_started(s, id, slot);
  } catch (const std::exception& e) {
    log(fmt("simulation %d: cannot start an agent: %s", s.index, e.what()));
    return false;
  }
  return true;
}

// An agent that fails (non-zero exit, signal) while its aircraft has not
// ended died: its aircraft holds, a replacement starts. Exit 0 means the
// agent saw its aircraft leave the sweeps: its lifecycle event may simply
// not have arrived here yet. False if a replacement cannot start.
bool SimulationDriver::replace_dead_agents(Simulation& s) {
  for (auto& [id, slot] : s.agents) {
    if (slot.end_seen || !slot.process->poll()) continue;
    slot.end_seen = true;  // a remote end may have been noted by pump() already
    const ExitStatus st = *slot.process->status();
    if (st.ok() || s.collector.has_ended(id) || !s.sim->running()) continue;
    // An agent no sweep reached (or none for its sweep-gap timeout) cannot
    // be counted on to answer: its replacement is a second
    // try at a first agent, and lockstep waits for it (its aircraft does not
    // hold, the run stays the in-process one), so the roster goes from one
    // to the other with no "no agent" between. Twice at most, so a host
    // where sweeps never arrive cannot hold a step up for ever.
    const bool retry = st.signal == 0 && st.code == kAgentExitNoSweep && (slot.incarnation == 0 || slot.retry_of_first) &&
                       slot.incarnation < kSweepRetriesAwaited;
    const bool flying = s.collector.is_active(id);
    log(fmt("simulation %d: agent of aircraft %u (pid %d%s%s) ended %s: %s; %sreplacement %u starting", s.index, id,
            slot.process->pid(), slot.process->host().empty() ? "" : " on ", slot.process->host().c_str(),
            flying ? "while its aircraft flies" : "before its aircraft entered", st.describe().c_str(),
            retry ? "sweeps did not reach it, so the step waits for its " : flying ? "it holds speed, " : "", slot.incarnation + 1));
    if (!retry) publish_roster(id, s.run_id, 0, slot.incarnation, slot.process->host());
    try {
      launch_agent(s, id, slot.incarnation + 1, retry);
    } catch (const std::exception& e) {
      if (retry) publish_roster(id, s.run_id, 0, slot.incarnation, slot.process->host());
      log(fmt("simulation %d: cannot start a replacement agent: %s", s.index, e.what()));
      return false;
    }
    ++s.counts.replacements;
  }
  return true;
}

void SimulationDriver::report(Simulation& s, ProgressBar& bar) {
  if (hooks_) {
    std::map<AircraftId, ManagedProcess*> processes;
    for (auto& [id, slot] : s.agents) {
      if (slot.process->running()) processes[id] = slot.process.get();
    }
    hooks_->on_tick(s.index, processes);
  }
  bar.advance(0, fmt("sim %d: t=%.0f min, %d flying, %d ended", s.index, s.collector.t_s() / 60,
                     s.collector.active_count(), s.collector.ended_count()));
}

// A sweep may arrive after the final clock (another topic, or a repair): the
// simulator keeps resending it until acknowledged, so wait for it.
void SimulationDriver::wait_for_last_sweeps(Simulation& s) {
  if (!o_.record_tracks || !s.collector.finished()) return;
  dds_.loop->wait_until([&] {
    take_sweeps(s);
    return s.collector.missing_sweeps().empty();
  }, Clock::now() + std::chrono::seconds(5));
}

// The result is in hand: the simulator may stop lingering. The agents end by
// themselves on RUN_FINISHED; stop any that do not.
void SimulationDriver::stop_processes(Simulation& s) {
  if (s.collector.finished()) s.sim->signal(SIGTERM);
  const auto grace = Clock::now() + std::chrono::seconds(5);
  for (auto& [id, slot] : s.agents) {
    dds_.loop->wait_until([&] { return !slot.process->running() || slot.process->poll(); }, grace);  // SIGCHLD wakes
    slot.process->stop();
  }
  s.sim->stop();
  if (o_.sim_stats) write_agent_stats(s.stem + "_agents_stats.json", s.agents, *s.sim);
}

std::optional<SimulationResult> SimulationDriver::result_of(Simulation& s) {
  if (stop_.load()) return std::nullopt;
  if (!s.collector.finished() || s.collector.aborted()) {
    log(fmt("simulation %d: airspace_sim %s before the simulation finished", s.index,
            s.sim->status()->describe().c_str()));
    return std::nullopt;
  }
  SimulationResult result = s.collector.result(s.index, s.seed);
  if (o_.record_tracks) {
    if (const auto missing = s.collector.missing_sweeps(); !missing.empty()) {
      log(fmt("simulation %d: tracks.csv lacks %zu of %lld steps (first: %lld): their radar sweeps did not reach "
              "the supervisor",
              s.index, missing.size(), static_cast<long long>(result.steps), static_cast<long long>(missing.front())));
    }
  }
  return result;
}

/// Peak RSS and CPU time of every agent process of a simulation, and the simulator's.
void SimulationDriver::write_agent_stats(const std::string& path, const std::map<AircraftId, AgentSlot>& agents,
                                         const ManagedProcess& sim) {
  std::vector<long> rss;
  std::vector<double> cpu;
  for (const auto& [id, slot] : agents) {
    if (const auto& st = slot.process->status()) {
      rss.push_back(st->max_rss_kb);
      cpu.push_back(st->cpu_ms);
    }
  }
  std::sort(rss.begin(), rss.end());
  std::sort(cpu.begin(), cpu.end());
  const auto median_max = [](const auto& v) {
    return nlohmann::ordered_json{{"median", v.empty() ? 0 : v[v.size() / 2]}, {"max", v.empty() ? 0 : v.back()}};
  };
  nlohmann::ordered_json j;
  j["agents"] = rss.size();
  j["agent_peak_rss_kb"] = median_max(rss);
  j["agent_cpu_ms"] = median_max(cpu);
  j["sim_peak_rss_kb"] = sim.status() ? sim.status()->max_rss_kb : 0;
  j["sim_cpu_ms"] = sim.status() ? sim.status()->cpu_ms : 0.0;
  write_file_atomically(path, j.dump(2) + "\n");
}

}  // namespace atc
