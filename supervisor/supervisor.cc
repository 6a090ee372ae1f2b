#include "supervisor/supervisor.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "airspace_sim/results/run_outputs.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/output_dir.h"
#include "airspace_sim/util/progress_bar.h"
#include "idl/wire/node.h"
#include "supervisor/process/child_process.h"
#include "supervisor/lan/launch_client.h"
#include "supervisor/run_state.h"
#include "supervisor/simulation_driver.h"

namespace atc {
namespace {

using Clock = std::chrono::steady_clock;


class Supervisor {
 public:
  Supervisor(const SupervisorOptions& o, const std::atomic<bool>& stop, RunHooks* hooks)
      : o_(o),
        stop_(stop),
        hooks_(hooks),
        sector_(std::make_shared<const Sector>(apply_overrides(load_scenario(o.scenario.scenario), o.scenario.overrides))),
        policy_(make_policy(o.policy)),
        surveillance_(wire::surveillance_from_profile(o.qos)),
        exe_{o.sim_binary.empty() ? build_executable("airspace_sim/airspace_sim") : o.sim_binary,
             o.agent_binary.empty() ? build_executable("aircraft_agent/aircraft_agent") : o.agent_binary} {
    for (const std::string& b : {exe_.sim, exe_.agent}) {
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
    SupervisorEndpoints dds;
    dds.lifecycle = node.reader<msg::AircraftLifecycle>();
    dds.separation = node.reader<msg::SeparationEvent>();
    dds.clock = node.reader<msg::SimClock>();
    // Watched for liveliness only, never read: keep one sample per aircraft,
    // not the profile's keep-all (which grew the supervisor by every advisory
    // of every run, ~0.7 MB a simulation, seen in a soak).
    dds.advisories = node.reader<msg::SpeedAdvisory>([](wire::dds::DataReaderQos& q) {
      q.history().kind = wire::dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      q.resource_limits().max_samples_per_instance = 1;
    });
    dds.roster = node.writer<msg::AgentRoster>();
    // --record-tracks: the radar sweeps, which carry every aircraft's true
    // state each step (the profile's reader: reliable, keep-all, and
    // transient-local, so the sweeps written before the match arrive too).
    if (o_.record_tracks) dds.sweeps = node.reader<msg::RadarSweep>();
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
    wire::Waiter waiter;
    waiter.attach(dds.lifecycle);
    waiter.attach(dds.separation);
    waiter.attach(dds.clock);
    if (o_.record_tracks) waiter.attach(dds.sweeps);
    dds.waiter = &waiter;
    SimulationDriver driver(o_, sector_, exe_, dds, launchers_.get(), stop_, hooks_);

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
    std::printf("agent processes started: %ld (replacements: %ld)\n", counters_.agents_started,
                counters_.replacements);
    std::printf("results: %s/ (%s); logs: %s/logs/\n", o_.out_dir.c_str(), files.c_str(), o_.out_dir.c_str());
    return 0;
  }

 private:
  void log(const std::string& m) const { log_line("supervisor", m); }

  const SupervisorOptions& o_;
  const std::atomic<bool>& stop_;
  RunHooks* hooks_;
  SupervisorCounters counters_;
  std::shared_ptr<const Sector> sector_;
  PolicyBundle policy_;
  SurveillanceModel surveillance_;
  Executables exe_;
  std::unique_ptr<LaunchClient> launchers_;  // with --hosts or --sim-host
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
