#include "aircraft_agent/agent_process.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>

#include "aircraft_agent/exit_codes.h"
#include "aircraft_agent/state_inbox.h"
#include "aircraft_agent/sweep_gap.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/surveillance/traffic_picture.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/lockstep.h"
#include "idl/wire/mapping.h"
#include "idl/wire/node.h"

namespace atc {
namespace {

using Clock = std::chrono::steady_clock;

/// CPU time (user + system) of `clock`: this process (all its threads, the
/// DDS ones too) or the calling thread, in ms.
double cpu_ms(clockid_t clock) {
  timespec t{};
  ::clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

std::vector<std::pair<std::string, std::string>> properties_of(const wire::dds::DataReader* reader) {
  std::vector<std::pair<std::string, std::string>> props;
  for (const auto& p : reader->get_qos().properties().properties()) props.emplace_back(p.name(), p.value());
  return props;
}

class Agent {
 public:
  Agent(const AgentOptions& o, const std::atomic<bool>& stop, const AgentPreload& preload)
      : o_(o),
        stop_(stop),
        name_("aircraft_agent " + std::to_string(o.aircraft) + "." + std::to_string(o.incarnation)),
        sector_(preload.sector),
        policy_bundle_(preload.policy),
        policy_(policy_bundle_.factory()),
        node_({.domain_id = o.domain, .qos_profile = o.qos, .name = "aircraft_agent_" + std::to_string(o.aircraft),
                .id_search_start = o.aircraft,
                .announce_only_to = wire::kSimParticipantId,  // the supervisor has nothing for an agent
                .on_peer_event =
                    [this](wire::PeerEvent e, const std::string& peer) {
                      log("peer " + peer + (e == wire::PeerEvent::kDropped ? " dropped: nothing heard from it for its lease"
                                                                           : " found again after its lease had expired"));
                    },
                .security = {o.keystore, wire::agent_identity(o.aircraft)}}),
        sweeps_(node_.reader<msg::RadarSweep>()),
        advisories_(node_.writer<msg::SpeedAdvisory>([&](wire::dds::DataWriterQos& q) {
          if (o.deadline_s > 0.0) q.deadline().period = eprosima::fastrtps::Duration_t(o.deadline_s);
        }, {wire::advisory_partition(o.aircraft)})),  // what binds it to its aircraft (security.h)
        // The surveillance model is a property of this agent's own sweep reader (its QoS profile).
        picture_(sector_->routes(), surveillance_from_properties(properties_of(sweeps_.raw())), o.seed,
                 sector_->decision_interval_s()),
        inbox_(*sector_, o.run_id) {
    waiter_.attach(sweeps_);
    if (!o.trace_path.empty()) {
      trace_.reset(std::fopen(o.trace_path.c_str(), "w"));
      if (!trace_) throw std::runtime_error("cannot write the trace " + o.trace_path);
      std::fputs("step,aircraft,action,intruders,features...\n", trace_.get());
    }
  }

  int run() {
    const double gap_s = o_.sweep_gap_timeout_s > 0.0 ? o_.sweep_gap_timeout_s
                                                     : wire::sweep_gap_timeout_s(wire::kDefaultStepTimeoutS, o_.first_sweep_timeout_s);
    log("started (pid " + std::to_string(::getpid()) + ", policy " + o_.policy.name + ", surveillance " +
        describe(picture_.model()) + fmt(", first-sweep timeout %g s, sweep-gap timeout %g s)", o_.first_sweep_timeout_s, gap_s));
    const auto start = Clock::now();
    SweepGap gap(start, seconds(o_.first_sweep_timeout_s), seconds(gap_s));
    while (!stop_.load()) {
      if (take_sweeps()) return finish("run ended", true);
      switch (gap.check(inbox_.latest_step(), decisions_ > 0, Clock::now())) {
        case SweepGap::kStall:
          log_stall(o_.first_sweep_timeout_s, "");
          break;
        case SweepGap::kCutOff:
          log_stall(gap_s, "; leaving for a replacement (the sweep-gap timeout)");
          return kAgentExitNoSweep;
        case SweepGap::kFine:
          break;
      }
      // The newest sweep asks for this step's advisory, if the aircraft is in it.
      const std::int64_t k = inbox_.latest_step();
      if (k > decided_step_) {
        if (inbox_.has(k, o_.aircraft)) {
          decide(k);
        } else if (decisions_ > 0) {
          return finish("aircraft ended", false);
        }
      }
      if (inbox_.latest_step() < 0 && Clock::now() - start > std::chrono::duration<double>(o_.first_sweep_timeout_s)) {
        eprosima::fastdds::dds::SubscriptionMatchedStatus matched;
        sweeps_.raw()->get_subscription_matched_status(matched);
        eprosima::fastdds::dds::SampleLostStatus lost;
        sweeps_.raw()->get_sample_lost_status(lost);
        eprosima::fastdds::dds::SampleRejectedStatus rejected;
        sweeps_.raw()->get_sample_rejected_status(rejected);
        log("no radar sweep from the simulator within " + std::to_string(o_.first_sweep_timeout_s) +
            " s (the sweep reader is matched with " + std::to_string(matched.current_count) + " writers; samples lost " +
            std::to_string(lost.total_count) + ", rejected " + std::to_string(rejected.total_count) +
            "; sweeps from other processes dropped " + std::to_string(foreign_) + "; the simulator's participant: " +
            simulator_state() + "); leaving for a replacement");
        return kAgentExitNoSweep;
      }
      if (decisions_ == 0 && Clock::now() - start > std::chrono::duration<double>(o_.start_timeout_s)) {
        log("aircraft never appeared within " + std::to_string(o_.start_timeout_s) + " s");
        return kAgentExitNeverAppeared;
      }
      waiter_.wait(std::chrono::milliseconds(100));
    }
    return kAgentExitStopped;
  }

 private:
  void log(const std::string& m) const { log_line(name_, m); }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  /// Where the answer may be stuck: the writer's and the reader's matches.
  void log_stall(double waited_s, const std::string& then) {
    eprosima::fastdds::dds::PublicationMatchedStatus pub;
    advisories_.raw()->get_publication_matched_status(pub);
    eprosima::fastdds::dds::SubscriptionMatchedStatus sub;
    sweeps_.raw()->get_subscription_matched_status(sub);
    const bool acked = advisories_.raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 0)) == ReturnCode_t::RETCODE_OK;
    const std::string answered = decided_step_ >= 0 ? fmt("it answered step %lld", static_cast<long long>(decided_step_))
                                                    : std::string("it has not answered");
    log(fmt("no sweep after step %lld for %.0f s (%s): the advisory writer is matched with %d readers "
            "(%s acknowledged), the sweep reader with %d writers%s",
            static_cast<long long>(inbox_.latest_step()), waited_s, answered.c_str(), pub.current_count,
            acked ? "all" : "not all", sub.current_count, then.c_str()));
  }

  /// Takes the sweeps that arrived: the simulator's go to the inbox, others
  /// are dropped and counted. True when one of them ends the run.
  bool take_sweeps() {
    sweeps_buffer_.clear();
    sweeps_.take(sweeps_buffer_);
    bool ended = false;
    for (const auto& s : sweeps_buffer_) {
      std::string why;
      if (!from_simulator(s.writer)) {
        ++foreign_;
        why = "not from the simulator's process";
      } else if (s.data.phase() == msg::RunPhase::RUN_FINISHED || s.data.phase() == msg::RunPhase::RUN_ABORTED) {
        ended = ended || s.data.run_id() == o_.run_id;
        continue;
      } else {
        why = inbox_.offer(s.data);
      }
      if (!why.empty() && ++state_rejections_logged_ <= 5) {
        log("rejected the sweep of step " + std::to_string(s.data.step()) + ": " + why);
      }
    }
    return ended;
  }

  bool from_simulator(const eprosima::fastrtps::rtps::GUID_t& writer) const { return node_.written_by(writer, o_.sim_pid); }
  /// What discovery knows of airspace_sim: where a missing sweep got stuck.
  std::string simulator_state() const {
    const wire::PeerState s = node_.peer_state("airspace_sim");
    if (s == wire::PeerState::kDiscovered && node_.options().security.enabled()) return "discovered, its handshake not completed";
    return wire::describe(s);
  }

  /// `run_over`: the simulator has finished (and is being stopped), so
  /// nobody needs the instance's end, and waiting for its acknowledgement
  /// would only wait out the 2 s (it held a run's end up by 2 s).
  int finish(const std::string& why, bool run_over) {
    if (!run_over) {
      // The aircraft is gone: end its instance, so no deadline is watched for it.
      if (decisions_ > 0) {
        msg::SpeedAdvisory key;
        key.aircraft_id(o_.aircraft);
        advisories_.unregister(key);
      }
      // Up to 2 s for the acknowledgements, less if the run ends or a stop
      // signal comes meanwhile (a killed supervisor's SIGTERM must end us at once).
      const auto until = Clock::now() + std::chrono::seconds(2);
      while (Clock::now() < until && !stop_.load() && !take_sweeps()) {
        if (advisories_.raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0.05)) == ReturnCode_t::RETCODE_OK) break;
      }
    }
    log(why + " after " + std::to_string(decisions_) + " decisions; sweeps rejected " +
        std::to_string(inbox_.rejected()) + ", samples from other processes dropped " + std::to_string(foreign_));
    // Where this process's CPU went: starting (exec, libraries, model,
    // participant, discovery, the wait for its aircraft) and flying (DDS
    // traffic and deciding). atc_runtime_bench reads this line.
    const double total = cpu_ms(CLOCK_PROCESS_CPUTIME_ID);
    const double start = decisions_ > 0 ? cpu_at_first_decision_ms_ : total;
    log(fmt("cpu %.1f ms: %.1f ms to the first decision, %.1f ms over %ld decisions, %.1f ms of it deciding", total,
            start, total - start, decisions_, deciding_cpu_ms_));
    return kAgentExitDone;
  }

  void decide(std::int64_t k) {
    if (decisions_ == 0) cpu_at_first_decision_ms_ = cpu_ms(CLOCK_PROCESS_CPUTIME_ID);
    const double cpu0 = cpu_ms(CLOCK_THREAD_CPUTIME_ID);
    const auto t0 = Clock::now();
    // Feed the picture every step received since the last one, in order.
    const TrackReport* own = nullptr;
    std::vector<TrackReport> current;
    for (auto& [step, reports] : inbox_.take_steps(fed_step_, k)) {
      picture_.update(step, reports);
      fed_step_ = step;
      if (step == k) current = std::move(reports);
    }
    for (const TrackReport& r : current) {
      if (r.id == o_.aircraft) own = &r;
    }
    if (own == nullptr) return;  // cannot happen: has() saw it
    observe(*sector_, policy_bundle_.observation, *own, picture_.tracks(), obs_);
    const Decision d = policy_->decide({*sector_, o_.seed, o_.aircraft, k, *own, picture_.tracks(), obs_});
    msg::SpeedAdvisory a;
    a.aircraft_id(o_.aircraft);
    a.run_id(o_.run_id);
    a.step(k);
    a.action(wire::to_msg(d.action));
    a.share_slow_down(d.shares[0]);
    a.share_hold(d.shares[1]);
    a.share_speed_up(d.shares[2]);
    a.agent_pid(static_cast<std::uint32_t>(::getpid()));
    a.agent_incarnation(o_.incarnation);
    a.decide_us(std::chrono::duration<float, std::micro>(Clock::now() - t0).count());
    deciding_cpu_ms_ += cpu_ms(CLOCK_THREAD_CPUTIME_ID) - cpu0;
    advisories_.write(a);
    if (trace_) trace(k, d);
    decided_step_ = k;
    ++decisions_;
  }

  /// One CSV line: step, aircraft, action, then the 5 ownship and 7 x K
  /// intruder features (nearest first), full float precision.
  void trace(std::int64_t step, const Decision& d) {
    std::string line = std::to_string(step) + "," + std::to_string(o_.aircraft) + "," +
                       std::to_string(index_of(d.action)) + "," + std::to_string(obs_.intruder_count());
    char buf[32];
    const auto put = [&](float v) {
      std::snprintf(buf, sizeof buf, ",%.9g", static_cast<double>(v));
      line += buf;
    };
    for (int i = 0; i < kOwnshipFeatures; ++i) put(obs_.ownship(i));
    for (Eigen::Index i = 0; i < obs_.intruders.size(); ++i) put(obs_.intruders.data()[i]);
    line += "\n";
    std::fputs(line.c_str(), trace_.get());
  }

  const AgentOptions& o_;
  const std::atomic<bool>& stop_;
  std::string name_;
  std::shared_ptr<const Sector> sector_;
  PolicyBundle policy_bundle_;
  std::unique_ptr<Policy> policy_;
  wire::Node node_;
  wire::Reader<msg::RadarSweep> sweeps_;
  wire::Writer<msg::SpeedAdvisory> advisories_;
  wire::Waiter waiter_;
  std::vector<wire::Received<msg::RadarSweep>> sweeps_buffer_;
  TrafficPicture picture_;
  StateInbox inbox_;
  Observation obs_;
  std::int64_t decided_step_ = -1;
  std::int64_t fed_step_ = -1;
  long decisions_ = 0;
  double cpu_at_first_decision_ms_ = 0.0;
  double deciding_cpu_ms_ = 0.0;  // this thread's, from the sweep to the advisory (not its write)
  long foreign_ = 0;
  int state_rejections_logged_ = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> trace_{nullptr, &std::fclose};
};

}  // namespace

std::string preload_key(const ScenarioChoice& scenario, const PolicyOptions& policy) {
  std::string key;
  for (const std::string& a : scenario.to_args()) key += a + '\0';
  for (const std::string& a : policy_args(policy)) key += a + '\0';
  return key;
}

AgentPreload load_agent_preload(const ScenarioChoice& scenario, const PolicyOptions& policy) {
  return {preload_key(scenario, policy),
          std::make_shared<const Sector>(apply_overrides(load_scenario(scenario.scenario), scenario.overrides)),
          make_policy(policy)};
}

int run_aircraft_agent(const AgentOptions& options, const std::atomic<bool>& stop, const AgentPreload* preload) {
  if (preload != nullptr && preload->key != preload_key(options.scenario, options.policy)) {
    throw std::invalid_argument("the pre-loaded scenario and policy are not this agent's");
  }
  // Never destroyed: the process ends through wire::exit_without_goodbye,
  // which must not delete the participant (see there).
  auto* agent = new Agent(options, stop, preload != nullptr ? *preload : load_agent_preload(options.scenario, options.policy));
  return agent->run();
}

}  // namespace atc
