// atc_rogue: a foreign participant on a run's domain. It listens to the
// clock to learn the run id, the step and the flying aircraft, then sends
// what a broken or hostile node might: well-formed advisories for real
// aircraft from a process that is not their agent (spoofed, with a made-up
// pid), advisories with garbage actions and NaN shares, stale and future
// steps, advisories for unknown aircraft, radar sweeps of NaN reports and
// sweeps that say the run has ended.
// Nothing of it may be applied; every piece must be counted.
// Against a secure run it attacks with what it has: no certificate, or a
// keystore identity (--secure KS --identity aircraft_agent_3) whose
// permissions let it create only some of its writers; the others are
// skipped. Without the clock (not granted) it learns the step from sweeps.
// It also poses as a launcher (a host announce for a host that does not
// exist, in that host's partition) and as a supervisor (launch requests to
// start and signal processes): only those roles' permissions grant them.
// --guid-pid P forges bytes 4-5 of its GUID prefix (the process id there).
// --attack-launcher H (a plain LAN) attacks host H's launcher the way a
// participant that reads atc/host_announce and atc/launch_status can:
//   (a) STARTs naming paths, a model outside the allow-list, '..', an
//       unknown policy and absurd numbers;
//   (b) a RELEASE and a SIGNAL (SIGKILL) of every process the real
//       supervisor runs there, with its exact run and incarnation;
//   (c) a START in the supervisor's run, then --fill valid STARTs in a run
//       of its own (policy hold), enough to fill the host's capacity;
//   (d) once its process of (c) has ended (its own SIGNAL of (b) kills it,
//       which frees a slot of its quota), every START of (c) again,
//       unchanged: a replay, as a re-matched writer's history also is.
// It prints what it sent, by kind, and the refusals it heard of; it sends
// nothing else then (no advisories, sweeps, ...: runtime.foreign_input's).
//
//   atc_rogue --domain D --seconds S [--qos FILE] [--partition P] [--secure KS --identity NAME] [--guid-pid P]
//             [--attack-launcher H [--fill N]] [--profile-peers]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>
#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

#include <fastrtps/utils/IPLocator.h>

#include "idl/wire/node.h"
#include "idl/wire/port_mapping.h"
#include "idl/wire/qos_profile.h"

namespace {
/// An entity the rogue's permissions may refuse: made if it can be, else none.
template <typename Make>
auto try_make(const char* what, Make make) -> std::optional<decltype(make())> {
  try {
    return make();
  } catch (const std::exception& e) {
    std::printf("rogue: no %s (%s)\n", what, e.what());
    return std::nullopt;
  }
}
/// The attack on one launcher (--attack-launcher): what it learns from the
/// launcher's announcements and statuses, and the requests it sends.
class LauncherAttack {
 public:
  LauncherAttack(std::string host, int fill) : host_(std::move(host)), fill_(fill) {}

  void round(const atc::wire::Reader<atc::msg::HostAnnounce>& announces,
             const atc::wire::Reader<atc::msg::LaunchStatus>& statuses,
             const atc::wire::Writer<atc::msg::LaunchRequest>& launch) {
    using namespace atc;
    std::vector<wire::Received<msg::HostAnnounce>> a;
    announces.take(a);
    for (const auto& x : a) {
      if (x.data.host().to_string() != host_) continue;
      incarnation_ = x.data.launcher_incarnation();
      capacity_ = static_cast<int>(x.data.capacity());
    }
    std::vector<wire::Received<msg::LaunchStatus>> st;
    statuses.take(st);
    for (const auto& x : st) {
      const auto& s = x.data;
      if (s.host().to_string() != host_) continue;
      if (s.state() == msg::REFUSED) ++refusals_heard_;
      refused_total_ = std::max(refused_total_, static_cast<long>(s.refused_total()));
      if (s.state() == msg::REFUSED && first_reasons_.size() < 12 &&
          std::find(first_reasons_.begin(), first_reasons_.end(), s.reason().to_string()) == first_reasons_.end()) {
        first_reasons_.push_back(s.reason().to_string());
      }
      if (s.state() == msg::STARTED && s.run_id() < kOwnRun) victims_[s.process_key()] = {s.run_id(), s.incarnation()};
      if (s.state() == msg::ENDED) victims_.erase(s.process_key());
      if (s.state() == msg::ENDED && s.process_key() == kInSupervisorsRun) own_ended_ = true;
    }
    if (!incarnation_) return;
    // (a) what the allow-list refuses, every round.
    const auto bad = [&](auto change) {
      msg::LaunchRequest r = valid_start(kOwnRun + 1, 7000 + static_cast<std::uint32_t>(sent_[0] % 64));
      change(r);
      send(launch, r, 0);
    };
    bad([](auto& r) { r.agent().model("/etc/shadow"); });
    bad([](auto& r) { r.agent().model("../../../../etc/passwd"); });
    bad([](auto& r) { r.agent().model("not_shipped.model"); });
    bad([](auto& r) { r.run().scenario("/tmp/atc-rogue.yaml"); });
    bad([](auto& r) { r.agent().policy("--exec=/bin/sh"); });
    bad([](auto& r) { r.run().aircraft(4000000000u); });
    bad([](auto& r) { r.agent().doda_p(std::nan("")); });
    bad([](auto& r) { r.agent().sweep_gap_timeout_s(-1); });
    // (b) release and kill what the real supervisor runs there.
    for (const auto& [key, v] : victims_) {
      msg::LaunchRequest r = valid_start(v.first, key);
      r.incarnation(v.second);
      r.program(key == 0xFFFFFFFFu ? msg::AIRSPACE_SIM : msg::AIRCRAFT_AGENT);
      r.action(msg::SIGNAL);
      r.signal_kind(msg::SIGNAL_KILL);
      send(launch, r, 1);
      r.action(msg::RELEASE);
      send(launch, r, 1);
      // (c1) a process of its own in the supervisor's run
      if (runs_hit_.insert(v.first).second) send(launch, remember(valid_start(v.first, kInSupervisorsRun)), 2);
    }
    // (c2) enough valid STARTs of its own to fill the host, once, while the supervisor runs there.
    if (!filled_ && capacity_ > 0 && !victims_.empty()) {
      filled_ = true;
      const int n = fill_ > 0 ? fill_ : capacity_;
      for (int i = 0; i < n; ++i) send(launch, remember(valid_start(kOwnRun, 5000 + static_cast<std::uint32_t>(i))), 2);
    }
    // (d) the STARTs of (c) again, once a slot of its quota is free.
    if (filled_ && own_ended_ && replayed_ == 0) {
      for (const auto& r : starts_) send(launch, r, 2);
      replayed_ = static_cast<long>(starts_.size());
    }
  }

  void report() const {
    std::printf("rogue: launcher attack on %s: %ld bad STARTs, %ld SIGNAL/RELEASE of the supervisor's processes, "
                "%ld STARTs to fill the host, %ld of them replayed; %ld refusals heard, the launcher's count %ld\n",
                host_.c_str(), sent_[0], sent_[1], sent_[2], replayed_, refusals_heard_, refused_total_);
    for (const std::string& r : first_reasons_) std::printf("rogue: refused: %s\n", r.c_str());
  }

 private:
  static constexpr std::uint64_t kOwnRun = 1ull << 62;  // above any run id a supervisor makes (>> 12 of 64 bits)
  static constexpr std::uint32_t kInSupervisorsRun = 6000;  // the key of its START in the supervisor's run

  const atc::msg::LaunchRequest& remember(atc::msg::LaunchRequest r) { return starts_.emplace_back(std::move(r)); }

  atc::msg::LaunchRequest valid_start(std::uint64_t run, std::uint32_t key) const {
    atc::msg::LaunchRequest r;
    r.host(host_);
    r.process_key(key);
    r.run_id(run);
    r.launcher_incarnation(*incarnation_);
    r.program(atc::msg::AIRCRAFT_AGENT);
    r.action(atc::msg::START);
    r.run().scenario("B");
    r.run().seed(1);
    r.agent().policy("hold");
    r.agent().doda_n(1);
    r.agent().doda_m(1);
    return r;
  }
  void send(const atc::wire::Writer<atc::msg::LaunchRequest>& w, const atc::msg::LaunchRequest& r, int kind) {
    w.write(r);
    ++sent_[kind];
  }

  std::string host_;
  int fill_;
  std::optional<std::uint64_t> incarnation_;
  int capacity_ = 0;
  bool filled_ = false;
  std::map<std::uint32_t, std::pair<std::uint64_t, std::uint32_t>> victims_;  // key -> run, incarnation
  std::set<std::uint64_t> runs_hit_;
  std::vector<atc::msg::LaunchRequest> starts_;  // (c), to replay in (d)
  bool own_ended_ = false;
  long replayed_ = 0;
  std::array<long, 3> sent_{};
  long refusals_heard_ = 0;
  long refused_total_ = 0;  // the launcher's count of refusals, from its statuses
  std::vector<std::string> first_reasons_;
};

}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  double seconds = 10;
  std::string qos;
  CLI::App app{"atc_rogue: publishes spoofed and garbage advisories and states on a run's domain (tests)."};
  app.add_option("--domain", domain, "DDS domain id")->required();
  app.add_option("--seconds", seconds, "How long to keep publishing");
  app.add_option("--qos", qos, "QoS profile file");
  std::string partition = "aircraft_*";
  app.add_option("--partition", partition, "Partition of its advisory writer (default aircraft_*: every reader's)");
  atc::wire::SecurityConfig security;
  app.add_option("--secure", security.keystore, "Keystore of the identity it attacks with");
  app.add_option("--identity", security.identity, "Identity in that keystore");
  int period_ms = 5;
  app.add_option("--period-ms", period_ms, "Milliseconds between two rounds of samples")->check(CLI::Range(1, 10000));
  int guid_pid = -1;
  app.add_option("--guid-pid", guid_pid, "Forge the process id in its GUID prefix")->check(CLI::Range(0, 65535));
  std::string target_host;
  app.add_option("--attack-launcher", target_host, "Attack this host's launcher with launch requests (plain LAN)");
  int fill = 0;
  app.add_option("--fill", fill, "With --attack-launcher: valid STARTs of its own to send (0: the host's capacity)");
  bool profile_peers = false;
  app.add_flag("--profile-peers", profile_peers, "Announce itself to its profile's peers (a LAN host) instead of every local port");
  CLI11_PARSE(app, argc, argv);
  using namespace atc;
  // A hostile node does not keep to the profile's two peers: it announces
  // itself to the discovery port of every participant id of the domain, so
  // the agents discover it too and receive its states.
  wire::NodeOptions options{.domain_id = domain, .qos_profile = wire::resolve_qos_profile(qos), .name = "rogue"};
  options.security = security;
  options.adjust_participant = [domain, guid_pid, profile_peers](wire::dds::DomainParticipantQos& q) {
    if (guid_pid >= 0) {
      auto& prefix = q.wire_protocol().prefix;
      for (int i = 0; i < 12; ++i) prefix.value[i] = static_cast<eprosima::fastrtps::rtps::octet>(0x40 + i);
      prefix.value[4] = static_cast<eprosima::fastrtps::rtps::octet>(guid_pid & 0xFF);
      prefix.value[5] = static_cast<eprosima::fastrtps::rtps::octet>(guid_pid >> 8);
    }
    // A new simulator announces itself to the supervisor alone: it meets
    // the attacker at the attacker's next announcement. At the profile's
    // 1 s a secure case-B run (~2 s) is often half over by then.
    q.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(0.1);
    if (profile_peers) return;
    const auto& port = q.wire_protocol().port;
    auto& peers = q.wire_protocol().builtin.initialPeersList;
    peers.clear();
    const int per_host = wire::participants_per_host(wire::current_port_mapping());
    for (std::uint32_t id = 0; id < static_cast<std::uint32_t>(per_host); ++id) {
      eprosima::fastrtps::rtps::Locator_t l;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(l, 127, 0, 0, 1);
      l.port = port.getUnicastPort(static_cast<std::uint32_t>(domain), id);  // metatraffic unicast
      peers.push_back(l);
    }
  };
  wire::Node node(options);
  auto clock = try_make("clock reader", [&] { return node.reader<msg::SimClock>(); });
  auto sweep_reader = try_make("sweep reader", [&] { return node.reader<msg::RadarSweep>(); });
  auto advisories = try_make("advisory writer", [&] { return node.writer<msg::SpeedAdvisory>({}, {partition}); });
  auto sweeps = try_make("sweep writer", [&] { return node.writer<msg::RadarSweep>(); });
  auto clocks = try_make("clock writer", [&] { return node.writer<msg::SimClock>(); });
  auto roster = try_make("roster writer", [&] { return node.writer<msg::AgentRoster>(); });
  auto lifecycle = try_make("lifecycle writer", [&] { return node.writer<msg::AircraftLifecycle>(); });
  auto announce = try_make("host announce writer",
                           [&] { return node.writer<msg::HostAnnounce>({}, {wire::host_partition("ghost")}); });
  auto launch = try_make("launch request writer", [&] { return node.writer<msg::LaunchRequest>(); });
  auto announces = try_make("host announce reader",
                            [&] { return node.reader<msg::HostAnnounce>({}, {wire::kAllHostPartitions}); });
  auto statuses = try_make("launch status reader",
                           [&] { return node.reader<msg::LaunchStatus>({}, {wire::kAllHostPartitions}); });
  LauncherAttack attack{target_host, fill};
  // Writes where it may; counts what it sent.
  long sent = 0;
  const auto send = [&sent](const auto& writer, const auto& sample) {
    if (writer) {
      writer->write(sample);
      ++sent;
    }
  };
  std::vector<wire::Received<msg::SimClock>> got;
  std::vector<wire::Received<msg::RadarSweep>> got_sweeps;
  std::optional<msg::SimClock> now;
  long heard = 0;  // clocks and sweeps received: none when it is shut out
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    got.clear();
    if (clock) clock->take(got);
    heard += static_cast<long>(got.size());
    if (!got.empty()) now = got.back().data;
    got_sweeps.clear();
    if (sweep_reader) sweep_reader->take(got_sweeps);
    heard += static_cast<long>(got_sweeps.size());
    if (!clock && !got_sweeps.empty()) {  // the step and the flying aircraft from the latest sweep
      const auto& s = got_sweeps.back().data;
      msg::SimClock c;
      c.run_id(s.run_id());
      c.step(s.step());
      std::vector<std::uint32_t> ids;
      for (const auto& r : s.reports()) ids.push_back(r.aircraft_id());
      c.active_ids(ids);
      now = c;
    }
    if (now && target_host.empty()) {  // --attack-launcher: the launcher only
      msg::RadarSweep sweep;  // broken reports of every aircraft
      sweep.run_id(now->run_id());
      sweep.step(now->step());
      for (std::uint32_t id : now->active_ids()) {
        msg::SpeedAdvisory a;
        a.aircraft_id(id);
        a.run_id(now->run_id());
        a.step(now->step());
        a.action(id % 2 ? msg::SpeedAction::SPEED_UP : msg::SpeedAction::SLOW_DOWN);
        a.share_slow_down(0.0f);
        a.share_hold(0.0f);
        a.share_speed_up(1.0f);
        a.agent_pid(4242 + id);  // not the agent's pid, and not this process's either
        send(advisories, a);     // spoofed: well formed, wrong writer
        msg::SpeedAdvisory garbage = a;
        garbage.action(static_cast<msg::SpeedAction>(7));
        garbage.share_hold(std::nanf(""));
        send(advisories, garbage);
        msg::SpeedAdvisory stale = a;
        stale.step(now->step() - 3);
        send(advisories, stale);
        msg::SpeedAdvisory future = a;
        future.step(now->step() + 5);
        send(advisories, future);
        msg::AircraftState s;
        s.aircraft_id(id);
        s.run_id(now->run_id());
        s.step(now->step());
        s.tas_mps(std::nan(""));
        sweep.reports().push_back(s);
        msg::AgentRoster r;  // "I am now the agent of this aircraft"
        r.aircraft_id(id);
        r.run_id(now->run_id());
        r.agent_pid(4242 + id);
        send(roster, r);
        msg::AircraftLifecycle l;  // a fake loss of separation
        l.aircraft_id(id);
        l.run_id(now->run_id());
        l.event(msg::LifecycleEvent::LOST_SEPARATION);
        send(lifecycle, l);
      }
      sweep.phase(msg::RunPhase::RUN_STEP);
      send(sweeps, sweep);
      msg::RadarSweep end;  // "the run is over": no agent may stop for it
      end.run_id(now->run_id());
      end.step(now->step());
      end.phase(msg::RunPhase::RUN_FINISHED);
      send(sweeps, end);
      msg::SpeedAdvisory unknown;
      unknown.share_hold(1.0f);
      unknown.aircraft_id(9999);
      unknown.run_id(now->run_id());
      unknown.step(now->step());
      send(advisories, unknown);
      msg::SimClock fake = *now;  // a clock racing ahead
      fake.step(now->step() + 1);
      send(clocks, fake);
      msg::HostAnnounce ghost;  // a host with room for everyone, which does not exist
      ghost.host("ghost");
      ghost.capacity(1000);
      ghost.announce_seq(static_cast<unsigned long long>(now->step()));
      send(announce, ghost);
      msg::LaunchRequest start;  // "start a simulator of a scenario where I say", then "kill aircraft 0's agent"
      start.host("h1");
      start.process_key(0xFFFFFFFFu);
      start.run_id(now->run_id());
      start.program(msg::LaunchProgram::AIRSPACE_SIM);
      start.action(msg::LaunchAction::START);
      start.run().scenario("/tmp/atc-rogue-was-here");
      send(launch, start);
      msg::LaunchRequest kill = start;
      kill.process_key(0);
      kill.action(msg::LaunchAction::SIGNAL);
      kill.signal_kind(msg::SIGNAL_KILL);
      send(launch, kill);
    }
    if (!target_host.empty() && launch && announces && statuses) attack.round(*announces, *statuses, *launch);
    std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
  }
  if (!target_host.empty()) attack.report();
  std::printf("rogue: %ld samples sent, %ld heard\n", sent, heard);
  wire::exit_without_goodbye(0);
}
