#include "supervisor/supervisor.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "airspace_sim/util/display_path.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/progress_bar.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/discovery.h"
#include "idl/wire/node.h"
#include "idl/wire/port_mapping.h"
#include "idl/wire/qos_profile.h"
#include "idl/wire/reader_events.h"
#include "supervisor/process/child_process.h"
#include "supervisor/process/event_loop.h"
#include "supervisor/process/spawner_client.h"
#include "supervisor/lan/launch_client.h"
#include "supervisor/run_state.h"
#include "supervisor/simulation_driver.h"
#include "supervisor/view_child.h"

namespace atc {
namespace {

using Clock = std::chrono::steady_clock;


class Supervisor {
 public:
  Supervisor(const SupervisorOptions& o, std::atomic<bool>& stop, RunHooks* hooks)
      : o_(o),
        stop_(stop),
        hooks_(hooks),
        sector_(std::make_shared<const Sector>(apply_overrides(load_scenario(o.scenario.scenario), o.scenario.overrides))),
        policy_(make_policy(o.policy)),
        surveillance_(wire::surveillance_from_profile(o.qos)),
        exe_{o.sim_binary.empty() ? build_executable("airspace_sim/airspace_sim") : o.sim_binary,
             o.agent_binary.empty() ? build_executable("aircraft_agent/aircraft_agent") : o.agent_binary, nullptr} {
    for (const std::string& b : {exe_.sim, exe_.agent}) {
      if (::access(b.c_str(), X_OK) != 0) throw std::invalid_argument("cannot execute " + b);
    }
    check_seed_span(o.seed, o.simulations);
    for (const std::string& note : sector_->scenario().import_notes) std::fprintf(stderr, "supervisor: %s\n", note.c_str());
    wire::load_qos_profile(o.qos);  // Fast DDS's own reading of it, which the surveillance check above does not do
    prepare_output_dir(o.out_dir, "--out");
  }

  int run() {
    // Declared before the node: they outlive its readers (reader_events.h).
    EventLoop loop(stop_);
    wire::ReaderEvents events([&loop] { loop.notify(); });
    // This host's participants at most: the supervisor, airspace_sim, the
    // agents unless launchers run them, two observers. They fit the RTPS
    // standard ports but in big runs (port_mapping.h); the children inherit it.
    const int agents_here = o_.hosts > 0 ? 0 : static_cast<int>(make_spawn_schedule(sector_->scenario(), o_.seed).size());
    ports_ = wire::choose_port_mapping(2 + agents_here + 2);
    log("DDS ports: " + wire::describe(ports_));
    // ATC_DDS_DISCOVERY=hub: the supervisor is the discovery server of a run
    // whose processes all start here (discovery.h; not with DDS-Security).
    log("DDS discovery: " +
        wire::describe_discovery(wire::choose_discovery(o_.hosts == 0 && o_.sim_host.empty() && o_.keystore.empty())));
    // --view: the live view, a child stopped when the run ends (view_child.h);
    // started after the port mapping is chosen, which it inherits.
    std::unique_ptr<ChildProcess> viewer;
    if (!o_.view.empty()) {
      viewer = start_viewer(o_);
      log("live view: " + view_url(o_.view) + " (atc_view, pid " + std::to_string(viewer->pid()) + "; log " +
          o_.out_dir + "/logs/view.log)");
    }
    // The agent spawner, started once for the run and after the port mapping
    // and discovery, whose environment it passes on to the agents it forks.
    std::unique_ptr<SpawnerClient> spawner;
    Executables exe = exe_;
    if (o_.agent_start == "fork" && agents_here > 0) {
      std::vector<std::string> preload = o_.scenario.to_args();
      for (const std::string& a : policy_args(o_.policy)) preload.push_back(a);
      spawner = std::make_unique<SpawnerClient>(SpawnerConfig{
          .agent_binary = exe_.agent,
          .preload_args = preload,
          .shown_args = {"--domain", std::to_string(o_.domain)},
          .log_path = o_.out_dir + "/logs/spawner.log"});
      exe.spawner = spawner.get();
      log("agent start: fork, from a spawner with the scenario and model loaded (--agent-start exec to exec each)");
    } else {
      log(std::string("agent start: exec") + (o_.agent_binary.empty() ? "" : " (--agent-binary " + o_.agent_binary + ")"));
    }
    wire::Node node({.domain_id = o_.domain,
                     .qos_profile = o_.qos,
                     .name = "supervisor",
                     .participant_id = wire::kSupervisorParticipantId,
                     .on_peer_event = wire::log_peers_found_again("supervisor"),
                     .answer_new_peers_after = wire::kAnswerNewPeersAfter,
                     .security = {o_.keystore, "supervisor"}});
    SupervisorEndpoints dds;
    dds.lifecycle = node.reader<msg::AircraftLifecycle>();
    dds.separation = node.reader<msg::SeparationEvent>();
    dds.clock = node.reader<msg::SimClock>();
    // No reader of the agents' advisories: Fast DDS 2.9 keeps, in every
    // reader, a record of each matched writer that leaves with its
    // participant's lease (agents end without a goodbye, node.h), never
    // freed: 0.3-0.4 KB per agent, most of the hour-long soak's growth
    // (heaptrack). A frozen agent is told by the simulator's advisory
    // timeout, a dead one by its exit.
    dds.roster = node.writer<msg::AgentRoster>();
    // --record-tracks: the radar sweeps, which carry every aircraft's true
    // state each step (the profile's reader: reliable, keep-all, and
    // transient-local, so the sweeps written before the match arrive too).
    if (o_.record_tracks) dds.sweeps = node.reader<msg::RadarSweep>();
    std::unique_ptr<LaunchClient> launchers;  // with --hosts or --sim-host; uses the loop and the node
    if (o_.hosts > 0 || !o_.sim_host.empty()) {
      launchers = std::make_unique<LaunchClient>(
          node, std::chrono::milliseconds(static_cast<long>(o_.host_timeout_s * 1000)), loop, events);
      const int wanted = std::max(o_.hosts, 1);
      if (!launchers->wait_for_hosts(wanted, std::chrono::milliseconds(static_cast<long>(o_.wait_hosts_s * 1000)))) {
        if (stop_.load()) return 130;
        std::string heard;
        for (const std::string& h : launchers->hosts().alive()) heard += " " + h;
        return fail(2, fmt("configuration: %d host launchers wanted, %zu answered within %g s:%s", wanted,
                           launchers->hosts().alive().size(), o_.wait_hosts_s, heard.empty() ? " none" : heard.c_str()));
      }
      if (!o_.sim_host.empty() && launchers->hosts().find(o_.sim_host) == nullptr) {
        return fail(2, "configuration: --sim-host " + o_.sim_host + ": no launcher of that name answered");
      }
      std::string names;
      for (const std::string& h : launchers->hosts().alive()) {
        names += fmt(" %s(capacity %u)", h.c_str(), launchers->hosts().find(h)->capacity);
      }
      log("host launchers:" + names);
    }
    events.watch_data(dds.lifecycle.raw());
    events.watch_data(dds.separation.raw());
    events.watch_data(dds.clock.raw());
    if (o_.record_tracks) events.watch_data(dds.sweeps.raw());
    dds.loop = &loop;
    SimulationDriver driver(o_, sector_, exe, dds, launchers.get(), stop_, hooks_);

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
      SimulationCounts counts;
      std::optional<SimulationResult> r = driver.run(i, bar, counts);
      counters_.agents_started += counts.agents_started;
      counters_.replacements += counts.replacements;
      if (r) {
        r->samples_rejected += counts.foreign_samples;
        ++counters_.simulations;
        counters_.aircraft += r->aircraft;
        counters_.violations += r->los_events;
      }
      if (hooks_) hooks_->on_simulation_end(i, r ? &*r : nullptr, counters_);
      if (stop_.load()) {
        bar.finish();
        log("interrupted: every process started was stopped; nothing written");
        return 130;
      }
      if (!r) {
        bar.finish();
        return fail(1, fmt("simulation %d failed; nothing written (see %s/logs)", i, o_.out_dir.c_str()));
      }
      // A result short of aircraft would pass for a whole one (a run of 0 aircraft scores 0 of 0).
      const std::size_t scheduled = make_spawn_schedule(sector_->scenario(), o_.seed + static_cast<std::uint64_t>(i)).size();
      if (static_cast<std::size_t>(r->aircraft) != scheduled) {
        bar.finish();
        return fail(1, fmt("simulation %d failed: its result has %d of its %zu aircraft (the others' lifecycle events "
                           "had not reached the supervisor when the simulator ended); nothing written (see %s/logs)",
                           i, r->aircraft, scheduled, o_.out_dir.c_str()));
      }
      results.push_back(std::move(*r));
      bar.advance(1);
    }
    bar.finish();
    const RunDescription run{"supervisor (distributed, " + std::string(o_.realtime ? "real time" : "lockstep") + ")",
                             o_.policy.name, policy_.details, describe(surveillance_) + " (QoS " + display_path(o_.qos) + ")",
                             o_.seed, static_cast<int>(results.size())};
    const std::string files = write_run_outputs(o_.out_dir, *sector_, run, results);
    std::printf("%s", format_summary(*sector_, run, summarize_run(results)).c_str());
    std::printf("agent processes started: %ld (replacements: %ld)\n", counters_.agents_started,
                counters_.replacements);
    std::printf("DDS ports: %s\n", wire::describe(ports_).c_str());
    std::printf("results: %s/ (%s); logs: %s/logs/\n", o_.out_dir.c_str(), files.c_str(), o_.out_dir.c_str());
    std::fflush(stdout);  // before the verdict below, on stderr
    if (const std::string why = forced_holds_verdict(results); !why.empty()) return fail(3, why);
    return 0;
  }

  /// Why the run failed ("" if it did not), for run_state.json.
  const std::string& failure() const { return failure_; }

 private:
  void log(const std::string& m) const { log_line("supervisor", m); }
  int fail(int code, const std::string& why) {
    log(why);
    failure_ = why;
    return code;
  }

  /// A run whose aircraft mostly held speed for want of an advisory measured
  /// the runtime, not the policy: "" if the results are the policy's, else why not.
  std::string forced_holds_verdict(const std::vector<SimulationResult>& results) const {
    std::int64_t held = 0;
    std::int64_t steps = 0;
    for (const SimulationResult& r : results) {
      held += r.holds_forced;
      for (const AircraftOutcome& a : r.outcomes) steps += decision_steps(a, sector_->decision_interval_s());
    }
    if (steps == 0) return {};
    const double share = static_cast<double>(held) / static_cast<double>(steps);
    const std::string what = fmt("%.1f%% of aircraft-steps (%lld of %lld) were forced holds (no advisory in time)",
                                 100.0 * share, static_cast<long long>(held), static_cast<long long>(steps));
    const std::string not_policy = fmt("; the results in %s are those of aircraft holding speed, not of policy %s",
                                       o_.out_dir.c_str(), o_.policy.name.c_str());
    if (held >= steps) {
      return "run failed: no agent ever answered: " + what + " (see " + o_.out_dir + "/logs)" + not_policy;
    }
    if (share > o_.max_forced_holds) {
      return fmt("run failed: %s, more than --max-forced-holds %g (see %s/logs)", what.c_str(), o_.max_forced_holds,
                 o_.out_dir.c_str()) + not_policy;
    }
    return {};
  }

  const SupervisorOptions& o_;
  std::atomic<bool>& stop_;
  RunHooks* hooks_;
  SupervisorCounters counters_;
  std::string failure_;
  std::shared_ptr<const Sector> sector_;
  wire::PortMapping ports_ = wire::PortMapping::kStandard;
  PolicyBundle policy_;
  SurveillanceModel surveillance_;
  Executables exe_;
};

}  // namespace

int run_supervisor(const SupervisorOptions& options, std::atomic<bool>& stop, RunHooks* hooks) {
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
  // Whatever ends the run (a full disk, a profile Fast DDS refuses, any
  // error) ends its state too: a "running" left behind would make the next
  // run in this directory report an interrupted run and move its logs.
  int code = 1;
  std::string why;
  try {
    code = s->run();
    why = s->failure();
  } catch (const std::exception& e) {
    why = std::string("error: ") + e.what();
    log_line("supervisor", why);
  } catch (...) {
    why = "error: an unknown exception";
    log_line("supervisor", why);
  }
  if (code == 130) why = "interrupted by a signal";
  state->finish(code, why);
  return code;
}

}  // namespace atc
