#include "supervisor/supervisor.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <memory>
#include <thread>

#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/progress_bar.h"
#include "idl/wire/node.h"
#include "supervisor/child_process.h"
#include "supervisor/lan/launch_client.h"
#include "supervisor/launch_plan.h"
#include "supervisor/result_collector.h"
#include "supervisor/run_state.h"

namespace atc {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string fmt(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

/// One aircraft's agent process and how many came before it.
struct AgentSlot {
  std::unique_ptr<ManagedProcess> process;
  std::uint32_t incarnation = 0;
  bool listed = false;  // on the roster (a remote agent once its launcher gave the pid)
  bool end_seen = false;
};

class Supervisor {
 public:
  Supervisor(const SupervisorOptions& o, const std::atomic<bool>& stop, RunHooks* hooks)
      : o_(o),
        stop_(stop),
        hooks_(hooks),
        sector_(std::make_shared<const Sector>(apply_overrides(load_scenario(o.scenario.scenario), o.scenario.overrides))),
        policy_(make_policy(o.policy)),
        surveillance_(wire::surveillance_from_profile(o.qos)),
        sim_binary_(o.sim_binary.empty() ? build_executable("airspace_sim/airspace_sim") : o.sim_binary),
        agent_binary_(o.agent_binary.empty() ? build_executable("aircraft_agent/aircraft_agent") : o.agent_binary) {
    for (const std::string& b : {sim_binary_, agent_binary_}) {
      if (::access(b.c_str(), X_OK) != 0) throw std::invalid_argument("cannot execute " + b);
    }
    check_seed_span(o.seed, o.simulations);
    prepare_output_dir(o.out_dir, "--out");
  }

  int run() {
    wire::Node node({.domain_id = o_.domain,
                     .qos_profile = o_.qos,
                     .name = "supervisor",
                     .participant_id = wire::kSupervisorParticipantId,
                     .on_peer_event = wire::log_peers_found_again("supervisor")});
    lifecycle_ = node.reader<msg::AircraftLifecycle>();
    separation_ = node.reader<msg::SeparationEvent>();
    clock_ = node.reader<msg::SimClock>();
    // Watched for liveliness only, never read: keep one sample per aircraft,
    // not the profile's keep-all (which grew the supervisor by every advisory
    // of every run, ~0.7 MB a simulation, seen in a soak).
    advisories_ = node.reader<msg::SpeedAdvisory>([](wire::dds::DataReaderQos& q) {
      q.history().kind = wire::dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      q.resource_limits().max_samples_per_instance = 1;
    });
    roster_ = node.writer<msg::AgentRoster>();
    // --record-tracks: the radar sweeps, which carry every aircraft's true
    // state each step (the profile's reader: reliable, keep-all, and
    // transient-local, so the sweeps written before the match arrive too).
    if (o_.record_tracks) sweeps_ = node.reader<msg::RadarSweep>();
    if (o_.hosts > 0 || !o_.sim_host.empty()) {
      launchers_ = std::make_unique<LaunchClient>(node, std::chrono::milliseconds(static_cast<long>(o_.host_timeout_s * 1000)));
      const int wanted = std::max(o_.hosts, 1);
      if (!launchers_->wait_for_hosts(wanted, std::chrono::milliseconds(static_cast<long>(o_.wait_hosts_s * 1000)), stop_)) {
        if (stop_.load()) return 130;
        std::string heard;
        for (const std::string& h : launchers_->hosts().alive()) heard += " " + h;
        log(fmt("configuration: %d host launchers wanted, %zu answered within %g s:%s", wanted,
                launchers_->hosts().alive().size(), o_.wait_hosts_s, heard.empty() ? " none" : heard.c_str()));
        return 2;
      }
      if (!o_.sim_host.empty() && launchers_->hosts().find(o_.sim_host) == nullptr) {
        log("configuration: --sim-host " + o_.sim_host + ": no launcher of that name answered");
        return 2;
      }
      std::string names;
      for (const std::string& h : launchers_->hosts().alive()) {
        names += fmt(" %s(capacity %u)", h.c_str(), launchers_->hosts().find(h)->capacity);
      }
      log("host launchers:" + names);
    }
    waiter_.attach(lifecycle_);
    waiter_.attach(separation_);
    waiter_.attach(clock_);
    if (o_.record_tracks) waiter_.attach(sweeps_);

    log(fmt("%d simulation%s of %s, policy %s, %s, domain %d, QoS %s; logs in %s/logs", o_.simulations,
            o_.simulations == 1 ? "" : "s",
            sector_->scenario().name.c_str(), o_.policy.name.c_str(),
            o_.realtime ? fmt("real time x%g", o_.time_scale).c_str() : "lockstep", o_.domain, o_.qos.c_str(),
            o_.out_dir.c_str()));
    ProgressBar bar("simulations", o_.simulations, !o_.quiet);
    std::vector<SimulationResult> results;
    const auto started = Clock::now();
    for (int i = 0; i < o_.simulations; ++i) {
      if (o_.stop_after_s > 0.0 && std::chrono::duration<double>(Clock::now() - started).count() > o_.stop_after_s) {
        break;  // soak: the time is up, write what is done
      }
      std::optional<SimulationResult> r = run_simulation(i, bar);
      if (r) {
        r->samples_rejected += foreign_;
        ++counters_.simulations;
        counters_.aircraft += r->aircraft;
        counters_.violations += r->los_events;
      }
      foreign_ = 0;
      counters_.agents_started = agents_started_;
      counters_.replacements = replacements_;
      if (hooks_) hooks_->on_simulation_end(i, r ? &*r : nullptr, counters_);
      if (stop_.load()) {
        bar.finish();
        log("interrupted: every process started was stopped; nothing written");
        return 130;
      }
      if (!r) {
        bar.finish();
        log(fmt("simulation %d failed; nothing written (see %s/logs)", i, o_.out_dir.c_str()));
        return 1;
      }
      results.push_back(std::move(*r));
      bar.advance(1);
    }
    bar.finish();
    const RunDescription run{"supervisor (distributed, " + std::string(o_.realtime ? "real time" : "lockstep") + ")",
                             o_.policy.name, policy_.details, describe(surveillance_) + " (QoS " + o_.qos + ")",
                             o_.seed, static_cast<int>(results.size())};
    const std::string files = write_run_outputs(o_.out_dir, *sector_, run, results);
    std::printf("%s", format_summary(*sector_, run, summarize_run(results)).c_str());
    std::printf("agent processes started: %ld (replacements: %ld)\n", agents_started_, replacements_);
    std::printf("results: %s/ (%s); logs: %s/logs/\n", o_.out_dir.c_str(), files.c_str(), o_.out_dir.c_str());
    return 0;
  }

 private:
  void log(const std::string& m) const { log_line("supervisor", m); }

  std::vector<std::string> common_args(std::uint64_t seed, std::uint64_t run_id) const {
    std::vector<std::string> a = o_.scenario.to_args();
    a.insert(a.end(), {"--seed", std::to_string(seed), "--run-id", std::to_string(run_id), "--domain",
                       std::to_string(o_.domain), "--qos", o_.qos});
    return a;
  }

  void publish_roster(AircraftId id, std::uint64_t run_id, std::uint32_t pid, std::uint32_t incarnation,
                      const std::string& host) {
    msg::AgentRoster r;
    r.aircraft_id(id);
    r.run_id(run_id);
    r.agent_pid(pid);
    r.agent_incarnation(incarnation);
    r.host(host.empty() ? host_name() : host);
    roster_.write(r);
  }

  void launch_agent(AircraftId id, std::uint32_t incarnation, std::uint64_t seed, std::uint64_t run_id,
                    const std::string& log_path, std::map<AircraftId, AgentSlot>& agents, pid_t sim_pid) {
    std::vector<std::string> args{agent_binary_, "--aircraft-id", std::to_string(id), "--incarnation",
                                  std::to_string(incarnation), "--sim-pid", std::to_string(sim_pid)};
    for (const std::string& a : common_args(seed, run_id)) args.push_back(a);
    for (const std::string& a : policy_args(o_.policy)) args.push_back(a);
    if (o_.realtime) {  // the DDS deadline: one step plus half a step of jitter (as airspace_sim requests)
      args.insert(args.end(), {"--deadline", fmt("%.17g", 1.5 * sector_->decision_interval_s() / o_.time_scale)});
    }
    if (o_.agent_traces) {
      args.push_back("--trace");
      args.push_back(log_path.substr(0, log_path.size() - std::string("_agents.log").size()) +
                     fmt("_aircraft_%03u.%u.trace.csv", id, incarnation));
    }
    AgentSlot& slot = agents[id];
    slot.process = start_process(msg::AIRCRAFT_AGENT, id, incarnation, run_id, args, log_path, o_.hosts > 0 ? "" : "local");
    slot.incarnation = incarnation;
    slot.listed = false;
    slot.end_seen = false;
    list_if_started(id, run_id, slot);
    ++agents_started_;
  }

  /// The roster names an agent once its process id is known.
  void list_if_started(AircraftId id, std::uint64_t run_id, AgentSlot& slot) {
    if (slot.listed || slot.process->pid() == 0) return;
    publish_roster(id, run_id, static_cast<std::uint32_t>(slot.process->pid()), slot.incarnation, slot.process->host());
    slot.listed = true;
  }

  /// Starts argv here (`host` "local") or through a host launcher: `host`,
  /// or "" for the placement rule (host_directory.h).
  std::unique_ptr<ManagedProcess> start_process(msg::LaunchProgram program, std::uint32_t key, std::uint32_t incarnation,
                                                std::uint64_t run_id, const std::vector<std::string>& argv,
                                                const std::string& log_path, std::string host) {
    if (host == "local") return std::make_unique<ChildProcess>(argv, log_path);
    if (host.empty()) {
      const std::optional<std::string> h = launchers_->hosts().place();
      if (!h) throw std::runtime_error("no host launcher has room for another process");
      host = *h;
    }
    RemoteStart r{host, run_id, key, incarnation, program, {argv.begin() + 1, argv.end()},
                  fs::path(log_path).filename().string()};
    return launchers_->start(r);
  }

  std::optional<SimulationResult> run_simulation(int index, ProgressBar& bar) {
    const std::uint64_t seed = o_.seed + static_cast<std::uint64_t>(index);
    // Unique on the wire across runs of this machine; results never depend on it.
    const std::uint64_t run_id =
        CounterRng::derive_key(static_cast<std::uint64_t>(::getpid()), RngPurpose::kSeedDerivation, seed,
                               static_cast<std::uint64_t>(index)) >> 12;
    const std::string stem = (fs::path(o_.out_dir) / "logs" / fmt("sim_%04d", index)).string();
    LaunchPlan plan(make_spawn_schedule(sector_->scenario(), seed), sector_->decision_interval_s(), o_.launch_lead_s,
                    o_.max_waiting_agents);
    ResultCollector collector(run_id);
    std::map<AircraftId, AgentSlot> agents;

    std::vector<std::string> sim_args{sim_binary_};
    for (const std::string& a : common_args(seed, run_id)) sim_args.push_back(a);
    sim_args.insert(sim_args.end(), {"--advisory-timeout", fmt("%g", o_.advisory_timeout_s), "--supervisor-pid",
                                     std::to_string(::getpid())});
    if (o_.realtime) sim_args.insert(sim_args.end(), {"--realtime", "--time-scale", fmt("%g", o_.time_scale)});
    if (o_.sim_stats) sim_args.insert(sim_args.end(), {"--stats", stem + "_stats.json"});
    std::unique_ptr<ManagedProcess> sim_process;
    try {
      sim_process = start_process(msg::AIRSPACE_SIM, kSimProcessKey, 0, run_id, sim_args, stem + ".log",
                                  o_.sim_host.empty() ? "local" : o_.sim_host);
    } catch (const std::exception& e) {
      log(fmt("simulation %d: cannot start airspace_sim: %s", index, e.what()));
      return std::nullopt;
    }
    ManagedProcess& sim = *sim_process;
    // Agents are told the simulator's pid: a remote one must report it first.
    for (const auto until = Clock::now() + std::chrono::seconds(15); sim.pid() == 0 && !sim.poll() && Clock::now() < until;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (sim.pid() == 0) {
      log(fmt("simulation %d: airspace_sim on %s did not start: %s", index, sim.host().c_str(),
              sim.status() ? sim.status()->describe().c_str() : "no answer from its launcher"));
      return std::nullopt;
    }

    const auto start = Clock::now();
    std::optional<Clock::time_point> sim_exit;
    int lost_liveliness = 0;
    bool cannot_replace = false;
    std::vector<wire::Received<msg::AircraftLifecycle>> lifecycle;
    std::vector<wire::Received<msg::SeparationEvent>> separation;
    std::vector<wire::Received<msg::SimClock>> clock;
    // Only the simulator this supervisor started may report events.
    const auto from_sim = [&](const auto& r) {
      const bool ok = wire::written_by(r.writer, static_cast<std::uint32_t>(sim.pid()));
      foreign_ += ok ? 0 : 1;
      return ok;
    };
    // --record-tracks in lockstep: no agent starts before the first sweep
    // has arrived here. The simulator keeps only its last 8 sweeps for a
    // reader that matches late, and it cannot pass step 0 without agents; a
    // reader that matched after 9 steps (seen on a LAN with 5% loss) missed
    // steps 0-8. Not for ever: after 30 s agents start and a gap is logged.
    bool sweep_wait_logged = false;
    const auto holding_agents_for_sweeps = [&] {
      if (!o_.record_tracks || o_.realtime || collector.has_sweeps()) return false;
      if (Clock::now() - start < std::chrono::seconds(30)) return true;
      if (!sweep_wait_logged) log(fmt("simulation %d: no radar sweep after 30 s; agents start, tracks.csv may lack steps", index));
      sweep_wait_logged = true;
      return false;
    };
    const auto take_sweeps = [&] {
      if (!o_.record_tracks) return;
      std::vector<wire::Received<msg::RadarSweep>> sweeps;
      sweeps_.take(sweeps);
      for (const auto& w : sweeps) {
        if (from_sim(w)) collector.on_sweep(w.data);
      }
    };
    while (!stop_.load()) {
      lifecycle.clear();
      separation.clear();
      clock.clear();
      lifecycle_.take(lifecycle);
      separation_.take(separation);
      clock_.take(clock);
      take_sweeps();
      for (const auto& e : lifecycle) {
        if (from_sim(e)) collector.on_lifecycle(e.data);
      }
      for (const auto& e : separation) {
        if (from_sim(e) && collector.on_separation(e.data)) {
          log(fmt("simulation %d: loss of separation at t=%.0f s between aircraft %u and %u, %.2f nm", index, e.data.t_s(),
                  e.data.aircraft_a(), e.data.aircraft_b(), e.data.dist_m() / 1852.0));
        }
      }
      const double wall = std::chrono::duration<double>(Clock::now() - start).count();
      for (const auto& c : clock) {
        if (from_sim(c) && collector.on_clock(c.data)) plan.observe_clock(c.data.t_s(), wall);
      }

      // Start the agents whose aircraft enter soon.
      int waiting = 0;
      for (const auto& [id, slot] : agents) {
        waiting += slot.process->running() && !collector.is_active(id) && !collector.has_ended(id) ? 1 : 0;
      }
      if (launchers_) {
        for (const std::string& h : launchers_->pump()) log(fmt("simulation %d: host %s lost (silent for %g s)", index, h.c_str(), o_.host_timeout_s));
      }
      try {
        if (sim.running() && !holding_agents_for_sweeps()) {
          for (AircraftId id : plan.due(collector.t_s(), waiting)) launch_agent(id, 0, seed, run_id, stem + "_agents.log", agents, sim.pid());
        }
        for (auto& [id, slot] : agents) list_if_started(id, run_id, slot);
      } catch (const std::exception& e) {
        log(fmt("simulation %d: cannot start an agent: %s", index, e.what()));
        break;
      }

      // An agent that fails (non-zero exit, signal) while its aircraft has not
      // ended died: its aircraft holds, a replacement starts. Exit 0 means
      // the agent saw its aircraft leave the sweeps: its
      // lifecycle event may simply not have arrived here yet.
      for (auto& [id, slot] : agents) {
        if (slot.end_seen || !slot.process->poll()) continue;
        slot.end_seen = true;  // a remote end may have been noted by pump() already
        const ExitStatus st = *slot.process->status();
        if (st.ok() || collector.has_ended(id) || !sim.running()) continue;
        const bool flying = collector.is_active(id);
        log(fmt("simulation %d: agent of aircraft %u (pid %d%s%s) ended %s: %s; %sreplacement %u starting", index, id,
                slot.process->pid(), slot.process->host().empty() ? "" : " on ", slot.process->host().c_str(),
                flying ? "while its aircraft flies" : "before its aircraft entered", st.describe().c_str(),
                flying ? "it holds speed, " : "", slot.incarnation + 1));
        publish_roster(id, run_id, 0, slot.incarnation, slot.process->host());
        try {
          launch_agent(id, slot.incarnation + 1, seed, run_id, stem + "_agents.log", agents, sim.pid());
        } catch (const std::exception& e) {
          log(fmt("simulation %d: cannot start a replacement agent: %s", index, e.what()));
          cannot_replace = true;
          break;
        }
        ++replacements_;
      }
      if (cannot_replace) break;
      eprosima::fastdds::dds::LivelinessChangedStatus live;
      advisories_.raw()->get_liveliness_changed_status(live);
      if (static_cast<int>(live.not_alive_count) > lost_liveliness) {
        lost_liveliness = live.not_alive_count;
        log(fmt("simulation %d: an agent's advisory writer lost DDS liveliness (%d not alive)", index, lost_liveliness));
      }

      if (hooks_) {
        std::map<AircraftId, ManagedProcess*> processes;
        for (auto& [id, slot] : agents) {
          if (slot.process->running()) processes[id] = slot.process.get();
        }
        hooks_->on_tick(index, processes);
      }
      bar.advance(0, fmt("sim %d: t=%.0f min, %d flying, %d ended", index, collector.t_s() / 60, collector.active_count(),
                         collector.ended_count()));
      if (collector.finished() || collector.aborted()) break;
      if (sim.poll()) {
        // It lingers until told (SIGTERM below) or 30 s: gone before the
        // result is complete, it crashed or nothing more will come.
        if (!sim_exit) sim_exit = Clock::now();
        if (!sim.status()->ok() || Clock::now() - *sim_exit > std::chrono::seconds(2)) break;
      }
      waiter_.wait(std::chrono::milliseconds(20));
    }

    // A sweep may arrive after the final clock (another topic, or a repair):
    // the simulator keeps resending it until acknowledged, so wait for it.
    if (o_.record_tracks && collector.finished()) {
      for (const auto until = Clock::now() + std::chrono::seconds(5);
           !collector.missing_sweeps().empty() && Clock::now() < until && !stop_.load();) {
        waiter_.wait(std::chrono::milliseconds(20));
        take_sweeps();
      }
    }
    // The result is in hand: the simulator may stop lingering. The agents end
    // by themselves on RUN_FINISHED; stop any that do not.
    if (collector.finished()) sim.signal(SIGTERM);
    const auto grace = Clock::now() + std::chrono::seconds(5);
    for (auto& [id, slot] : agents) {
      while (slot.process->running() && !slot.process->poll() && Clock::now() < grace) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      slot.process->stop();
    }
    sim.stop();
    if (o_.sim_stats) write_agent_stats(stem + "_agents_stats.json", agents, sim);
    if (stop_.load()) return std::nullopt;
    if (!collector.finished() || collector.aborted()) {
      log(fmt("simulation %d: airspace_sim %s before the simulation finished", index, sim.status()->describe().c_str()));
      return std::nullopt;
    }
    SimulationResult result = collector.result(index, seed);
    if (o_.record_tracks) {
      if (const auto missing = collector.missing_sweeps(); !missing.empty()) {
        log(fmt("simulation %d: tracks.csv lacks %zu of %lld steps (first: %lld): their radar sweeps did not reach "
                "the supervisor",
                index, missing.size(), static_cast<long long>(result.steps), static_cast<long long>(missing.front())));
      }
    }
    return result;
  }

  /// Peak RSS and CPU time of every agent process of a simulation, and the simulator's.
  static void write_agent_stats(const std::string& path, const std::map<AircraftId, AgentSlot>& agents,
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

  const SupervisorOptions& o_;
  const std::atomic<bool>& stop_;
  RunHooks* hooks_;
  SupervisorCounters counters_;
  std::shared_ptr<const Sector> sector_;
  PolicyBundle policy_;
  SurveillanceModel surveillance_;
  std::string sim_binary_, agent_binary_;
  wire::Reader<msg::AircraftLifecycle> lifecycle_;
  wire::Reader<msg::SeparationEvent> separation_;
  wire::Reader<msg::SimClock> clock_;
  wire::Reader<msg::SpeedAdvisory> advisories_;
  wire::Reader<msg::RadarSweep> sweeps_;  // with --record-tracks only
  wire::Writer<msg::AgentRoster> roster_;
  std::unique_ptr<LaunchClient> launchers_;  // with --hosts or --sim-host
  wire::Waiter waiter_;
  long agents_started_ = 0;
  long replacements_ = 0;
  long foreign_ = 0;  // event samples from processes other than the simulator
};

}  // namespace

int run_supervisor(const SupervisorOptions& options, const std::atomic<bool>& stop, RunHooks* hooks) {
  std::unique_ptr<Supervisor> s;
  std::unique_ptr<RunStateFile> state;
  try {
    s = std::make_unique<Supervisor>(options, stop, hooks);  // every check before anything starts
    state = std::make_unique<RunStateFile>(options.out_dir);
  } catch (const ScenarioError& e) {
    log_line("supervisor", std::string("configuration: ") + e.what());
    return 2;
  } catch (const std::exception& e) {
    log_line("supervisor", std::string("configuration: ") + e.what());
    return 2;
  }
  if (!state->recovered().empty()) log_line("supervisor", "earlier " + state->recovered());
  const int code = s->run();
  state->finish(code);
  return code;
}

}  // namespace atc
