#include "airspace_sim/app/sim_process.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "airspace_sim/app/advisory_inbox.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/surveillance/traffic_picture.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/log.h"
#include "idl/wire/mapping.h"
#include "idl/wire/node.h"

namespace atc {
namespace {

using Clock = std::chrono::steady_clock;
using wire::Received;

/// p50, p90, p99 and max of `v` (all 0 when empty).
nlohmann::ordered_json percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&v](double q) {
    if (v.empty()) return 0.0;
    return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size())))];
  };
  return {{"p50", at(0.5)}, {"p90", at(0.9)}, {"p99", at(0.99)}, {"max", at(1.0)}};
}

class SimProcess {
 public:
  SimProcess(const SimOptions& o, const std::atomic<bool>& stop)
      : o_(o),
        stop_(stop),
        sector_(std::make_shared<const Sector>(apply_overrides(load_scenario(o.scenario.scenario), o.scenario.overrides))),
        world_(sector_, o.seed),
        node_({.domain_id = o.domain, .qos_profile = o.qos, .name = "airspace_sim", .participant_id = wire::kSimParticipantId,
               .on_peer_event = wire::log_peers_found_again("airspace_sim"),
               .answer_new_peers_after = wire::kAnswerNewPeersAfter,
               .security = {o.keystore, "airspace_sim"}}),
        sweeps_(node_.writer<msg::RadarSweep>([&](wire::dds::DataWriterQos& q) {
          q.reliable_writer_qos().times.heartbeatPeriod =
              eprosima::fastrtps::Duration_t(wire::sweep_heartbeat_period_s(sector_->scenario().traffic.total_aircraft));
        })),
        states_(node_.writer<msg::AircraftState>()),
        clock_(node_.writer<msg::SimClock>()),
        lifecycle_(node_.writer<msg::AircraftLifecycle>()),
        separation_(node_.writer<msg::SeparationEvent>()),
        advisories_(node_.reader<msg::SpeedAdvisory>([&](wire::dds::DataReaderQos& q) {
          // Real time: an advisory is due every decision interval / time scale.
          // The DDS deadline allows half a step of jitter, so it counts the
          // advisories that really went missing (holding is decided at the
          // step's end regardless).
          if (o.realtime) q.deadline().period = eprosima::fastrtps::Duration_t(1.5 * 12.0 / o.time_scale);
        }, {wire::kAllAdvisoryPartitions})),
        roster_(node_.reader<msg::AgentRoster>()),
        // The same surveillance model the agents apply, to count its losses.
        picture_(sector_->routes(), wire::surveillance_from_profile(o.qos), o.seed, sector_->decision_interval_s()),
        inbox_(o.run_id, o.use_roster) {
    waiter_.attach(advisories_);
    waiter_.attach(roster_);
    if (o.realtime && sector_->decision_interval_s() != 12.0) {
      auto q = advisories_.raw()->get_qos();  // the scenario's own interval
      q.deadline().period = eprosima::fastrtps::Duration_t(1.5 * sector_->decision_interval_s() / o.time_scale);
      advisories_.raw()->set_qos(q);
    }
  }

  int run() {
    log("run " + std::to_string(o_.run_id) + ": " + sector_->scenario().name + ", seed " + std::to_string(o_.seed) +
        ", " + (o_.realtime ? "real time x" + std::to_string(o_.time_scale) : std::string("lockstep")));
    wait_for_event_readers();
    for (const AircraftState& a : world_.active()) publish_lifecycle(a, msg::LifecycleEvent::SPAWNED, 0, 0.0);
    while (!world_.finished() && !stop_.load()) step();
    const bool finished = world_.finished();
    const msg::RunPhase end = finished ? msg::RunPhase::RUN_FINISHED : msg::RunPhase::RUN_ABORTED;
    // The final clock ends the supervisor's view of the simulation: every
    // event must be in its reader first (see wait_for_event_readers).
    if (!acknowledged({lifecycle_.raw(), separation_.raw()}, std::chrono::seconds(10)) && !stop_.load()) {
      log("events not acknowledged by every reader within 10 s; ending anyway");
    }
    msg::RadarSweep last = wire::to_sweep(world_.step(), {}, *sector_, o_.run_id);  // no reports: nobody to answer
    last.phase(end);
    sweeps_.write(last);
    publish_clock(end);
    write_stats();
    log("run " + std::to_string(o_.run_id) + (finished ? " finished" : " stopped") + " after " +
        std::to_string(world_.step()) + " steps; advisories rejected " + std::to_string(inbox_.rejected()) +
        ", holds forced " + std::to_string(holds_forced_));
    linger();
    return finished ? 0 : 130;
  }

 private:
  void log(const std::string& m) const { log_line("airspace_sim", m); }

  void step() {
    const std::int64_t k = world_.step();
    const std::vector<TrackReport> truth = world_.truth_reports();
    picture_.update(k, truth);
    active_.clear();
    for (const TrackReport& r : truth) active_.push_back(r.id);
    inbox_.begin_step(k, active_);
    // The sweep asks the agents for their advisories (they do not read the clock).
    const msg::RadarSweep sweep = wire::to_sweep(k, truth, *sector_, o_.run_id);
    const auto start = Clock::now();
    sweeps_.write(sweep);
    publish_clock(msg::RunPhase::RUN_STEP);
    for (const msg::AircraftState& s : sweep.reports()) states_.write(s);  // observers: after the clock
    collect(start);
    for (AircraftId id : active_) {
      if (const msg::SpeedAdvisory* a = inbox_.advisory(id)) {
        world_.apply(id, *wire::from_msg(a->action()));
      } else {
        world_.force_hold(id);
        ++holds_forced_;
      }
    }
    if (o_.realtime) std::this_thread::sleep_until(start + step_period());
    step_wall_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    step_active_.push_back(static_cast<int>(active_.size()));
    publish_events(world_.advance());
  }

  Clock::duration step_period() const {
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(sector_->decision_interval_s() / o_.time_scale));
  }

  /// Takes advisories and roster updates until every awaited aircraft has
  /// answered (lockstep) or the step's time is up.
  void collect(Clock::time_point start) {
    const auto timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.advisory_timeout_s));
    Clock::time_point deadline = start + (o_.realtime ? step_period() : timeout);
    std::vector<Received<msg::SpeedAdvisory>> got;
    std::vector<Received<msg::AgentRoster>> roster;
    std::set<AircraftId> timed;  // aircraft whose advisory of this step has its round trip recorded
    while (!stop_.load()) {
      roster.clear();
      roster_.take(roster);
      for (const auto& r : roster) {
        if (!node_.written_by(r.writer, o_.supervisor_pid)) {
          log_rejection_text("roster entry from a process that is not the supervisor");
        } else if (r.data.run_id() == o_.run_id &&
                   inbox_.set_agent(r.data.aircraft_id(), r.data.agent_pid(), r.data.agent_incarnation(),
                                    r.data.retry_of_first()) &&
                   r.data.retry_of_first() && !o_.realtime) {
          // Lockstep: the retry of an agent that no sweep reached gets the
          // whole timeout (the first one used part of it up leaving).
          deadline = std::max(deadline, Clock::now() + timeout);
        }
      }
      got.swap(unbound_);  // advisories whose writer discovery had not told of yet: again
      unbound_.clear();
      advisories_.take(got);
      for (const auto& g : got) {
        // The writer's binding: the aircraft of its one advisory partition.
        const auto partitions = node_.writer_partitions(g.writer);
        if (!partitions && Clock::now() < deadline) {
          unbound_.push_back(g);  // its discovery is being processed on another thread
          continue;
        }
        const std::string why = inbox_.offer(g.data, partitions ? wire::aircraft_of_partitions(*partitions) : std::nullopt);
        if (!why.empty()) log_rejection(g.data, why);
      }
      got.clear();
      // Timed when usable: an advisory that waited for its agent's roster
      // entry is accepted with the roster, not when it arrived.
      for (AircraftId id : active_) {
        const msg::SpeedAdvisory* a = inbox_.advisory(id);
        if (a == nullptr || !timed.insert(id).second) continue;
        round_trip_us_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
        decide_us_.push_back(a->decide_us());
      }
      if (!o_.realtime && inbox_.complete()) return;
      const auto now = Clock::now();
      if (now >= deadline) break;
      waiter_.wait(std::chrono::duration_cast<std::chrono::microseconds>(
          std::min<Clock::duration>(deadline - now, std::chrono::milliseconds(50))));
    }
    for (AircraftId id : inbox_.awaited()) {
      log("step " + std::to_string(world_.step()) + ": no advisory from aircraft " + std::to_string(id) +
          (o_.realtime ? " before the deadline" : " within the timeout") + " (" + inbox_.why_awaited(id) +
          "); it holds speed");
    }
  }

  void log_rejection_text(const std::string& why) {
    if (logged_rejections_.insert({0xFFFFFFFFu, why}).second) log("rejected " + why + " (further ones are not logged)");
  }

  void log_rejection(const msg::SpeedAdvisory& a, const std::string& why) {
    // One line per (aircraft, reason) per run keeps a flood readable.
    if (logged_rejections_.insert({a.aircraft_id(), why}).second) {
      log("rejected advisory for aircraft " + std::to_string(a.aircraft_id()) + " (step " + std::to_string(a.step()) +
          "): " + why + " (further ones of this kind are counted, not logged)");
    }
  }

  void publish_clock(msg::RunPhase phase) {
    msg::SimClock c;
    c.run_id(o_.run_id);
    c.step(world_.step());
    c.t_s(world_.t_s());
    c.phase(phase);
    c.deadline_s(o_.realtime ? sector_->decision_interval_s() / o_.time_scale : 0.0);
    c.active_ids(active_);
    c.reports_lost(picture_.reports_lost());
    c.advisories_rejected(inbox_.rejected());
    if (phase != msg::RunPhase::RUN_STEP) c.active_ids({});
    clock_.write(c);
  }

  void publish_lifecycle(const AircraftState& a, msg::LifecycleEvent e, std::int64_t step, double t_s) {
    lifecycle_.write(wire::lifecycle_msg(a, e, step, t_s, o_.run_id));
  }

  const AircraftState& find_any(AircraftId id) const {
    if (const AircraftState* a = world_.find_active(id)) return *a;
    for (const AircraftState& a : world_.ended()) {
      if (a.id == id) return a;
    }
    throw std::logic_error("unknown aircraft " + std::to_string(id));
  }

  void publish_events(const StepEvents& e) {
    const std::int64_t step = world_.step() - 1;  // the interval just flown
    for (AircraftId id : e.spawned) {
      const AircraftState& a = find_any(id);
      publish_lifecycle(a, msg::LifecycleEvent::SPAWNED, step, a.spawn_t_s);
    }
    for (const SeparationEvent& s : e.separation_losses) separation_.write(wire::to_msg(s, *sector_, o_.run_id));
    for (AircraftId id : e.lost) {
      const AircraftState& a = find_any(id);
      publish_lifecycle(a, msg::LifecycleEvent::LOST_SEPARATION, step, a.end_t_s);
      end_state_instance(id);
    }
    for (AircraftId id : e.exited) {
      const AircraftState& a = find_any(id);
      publish_lifecycle(a, msg::LifecycleEvent::EXITED, step, a.end_t_s);
      end_state_instance(id);
    }
  }

  void end_state_instance(AircraftId id) {
    msg::AircraftState key;
    key.aircraft_id(id);
    states_.dispose(key);
  }

  /// Waits (10 s at most) until the lifecycle and clock writers have matched
  /// a reader, the supervisor's (it started this process), so that the
  /// acknowledgments awaited at the end include it. A run whose agents all
  /// die is over in milliseconds, before discovery ends: the supervisor then
  /// got the events only as history, the final clock (keep last 1) ahead of
  /// the lifecycle events, and ended the simulation with aircraft missing
  /// (6 runs in 10 gave a result of 0 aircraft).
  void wait_for_event_readers() {
    const auto until = Clock::now() + std::chrono::seconds(10);
    // Woken by the writers' publication-matched status; the 0.1 s slices
    // only bound how late a stop signal is seen.
    wire::dds::WaitSet matches;
    const std::initializer_list<wire::dds::DataWriter*> writers{lifecycle_.raw(), clock_.raw()};
    for (auto* w : writers) {
      wire::dds::StatusCondition& c = w->get_statuscondition();
      c.set_enabled_statuses(wire::dds::StatusMask::publication_matched());
      matches.attach_condition(c);
    }
    while (!stop_.load()) {
      bool matched = true;
      for (auto* w : writers) {
        eprosima::fastdds::dds::PublicationMatchedStatus status;
        w->get_publication_matched_status(status);
        matched = matched && status.current_count > 0;
      }
      if (matched) break;
      if (Clock::now() > until) {
        log("no reader of the lifecycle and clock events after 10 s (no supervisor?); running anyway");
        break;
      }
      wire::dds::ConditionSeq active;
      matches.wait(active, eprosima::fastrtps::Duration_t(0.1));
    }
    for (auto* w : writers) matches.detach_condition(w->get_statuscondition());
  }

  /// Whether every matched reader of `writers` acknowledged all their
  /// samples within `timeout` (false also on a stop signal).
  bool acknowledged(std::initializer_list<wire::dds::DataWriter*> writers, std::chrono::seconds timeout) const {
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until && !stop_.load()) {
      if (all_acknowledged(writers)) return true;
    }
    return false;
  }

  /// Whether every matched reader of `writers` has acknowledged all their
  /// samples, each waited for a few milliseconds at most: a stop signal is
  /// seen within one slice a writer (with 50 ms slices the supervisor's
  /// SIGTERM took ~55 ms to end a lingering simulator, every simulation).
  bool all_acknowledged(std::initializer_list<wire::dds::DataWriter*> writers) const {
    const eprosima::fastrtps::Duration_t slice(0.005);
    bool all = true;
    for (auto* w : writers) {
      if (stop_.load()) return false;
      all = w->wait_for_acknowledgments(slice) == ReturnCode_t::RETCODE_OK && all;
    }
    return all;
  }

  /// Keeps the writers alive until every reader acknowledged the last
  /// samples, or linger_s passed, or a stop signal came (the supervisor ends
  /// it once it holds the result). Agents that already left stay matched
  /// until their lease expires and never acknowledge, hence the signal.
  void linger() {
    const auto until = Clock::now() + std::chrono::duration<double>(o_.linger_s);
    while (Clock::now() < until && !stop_.load()) {
      if (all_acknowledged({lifecycle_.raw(), separation_.raw(), clock_.raw(), sweeps_.raw()})) return;
    }
  }

  void write_stats() const {
    if (o_.stats_path.empty()) return;
    nlohmann::ordered_json j;
    j["run_id"] = o_.run_id;
    j["steps"] = world_.step();
    j["advisories"] = round_trip_us_.size();
    j["round_trip_us"] = percentiles(round_trip_us_);
    // The agents' own time for a decision (observation, policy), as they report it.
    j["decide_us"] = percentiles(decide_us_);
    j["step_wall_us"] = percentiles(step_wall_us_);
    double total = 0;
    for (double v : step_wall_us_) total += v;
    j["step_wall_us_mean"] = step_wall_us_.empty() ? 0.0 : total / static_cast<double>(step_wall_us_.size());
    // Step time with the most aircraft in the air (benchmarks of N processes).
    const int most = step_active_.empty() ? 0 : *std::max_element(step_active_.begin(), step_active_.end());
    std::vector<double> at_most;
    for (std::size_t i = 0; i < step_active_.size(); ++i) {
      if (step_active_[i] == most) at_most.push_back(step_wall_us_[i]);
    }
    j["max_active"] = most;
    j["steps_at_max_active"] = at_most.size();
    j["step_wall_us_at_max_active"] = percentiles(std::move(at_most));
    j["advisories_rejected"] = inbox_.rejected();
    j["holds_forced"] = holds_forced_;
    eprosima::fastdds::dds::RequestedDeadlineMissedStatus missed;
    advisories_.raw()->get_requested_deadline_missed_status(missed);
    j["deadline_misses"] = missed.total_count;
    j["peers_dropped"] = node_.peers_dropped();
    j["peers_found_again"] = node_.peers_found_again();
    j["peers_discovered"] = node_.peers_discovered();
    j["answers_held"] = node_.answers_held();
    j["lifetime_s"] = std::chrono::duration<double>(Clock::now() - created_).count();
    // Every step, for plots of step time against traffic: aircraft in the
    // air and wall time, step 0 first (rounded to the microsecond).
    std::vector<long long> wall_us(step_wall_us_.size());
    for (std::size_t i = 0; i < wall_us.size(); ++i) wall_us[i] = std::llround(step_wall_us_[i]);
    j["per_step"] = {{"active", step_active_}, {"wall_us", wall_us}};
    write_file_atomically(o_.stats_path, j.dump(2) + "\n");
  }

  const SimOptions& o_;
  const std::atomic<bool>& stop_;
  std::shared_ptr<const Sector> sector_;
  World world_;
  Clock::time_point created_ = Clock::now();  // before the participant, so lifetime_s spans its hold budget's refills
  wire::Node node_;
  wire::Writer<msg::RadarSweep> sweeps_;       // to the agents
  wire::Writer<msg::AircraftState> states_;    // the same reports by aircraft, to observers
  wire::Writer<msg::SimClock> clock_;
  wire::Writer<msg::AircraftLifecycle> lifecycle_;
  wire::Writer<msg::SeparationEvent> separation_;
  wire::Reader<msg::SpeedAdvisory> advisories_;
  wire::Reader<msg::AgentRoster> roster_;
  std::vector<Received<msg::SpeedAdvisory>> unbound_;  // writer not yet known from discovery
  wire::Waiter waiter_;
  TrafficPicture picture_;
  AdvisoryInbox inbox_;
  std::vector<AircraftId> active_;
  long holds_forced_ = 0;
  std::set<std::pair<AircraftId, std::string>> logged_rejections_;
  std::vector<double> round_trip_us_;
  std::vector<double> decide_us_;  // decide_us of the same accepted advisories
  std::vector<double> step_wall_us_;
  std::vector<int> step_active_;
};

}  // namespace

int run_airspace_sim(const SimOptions& options, const std::atomic<bool>& stop) {
  // Never destroyed: the process ends through wire::exit_without_goodbye,
  // which must not delete the participant (see there).
  auto* sim = new SimProcess(options, stop);
  return sim->run();
}

}  // namespace atc
