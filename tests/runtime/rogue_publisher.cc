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
//
//   atc_rogue --domain D --seconds S [--qos FILE] [--partition P] [--secure KS --identity NAME] [--guid-pid P]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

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
  CLI11_PARSE(app, argc, argv);
  using namespace atc;
  // A hostile node does not keep to the profile's two peers: it announces
  // itself to the discovery port of every participant id of the domain, so
  // the agents discover it too and receive its states.
  wire::NodeOptions options{.domain_id = domain, .qos_profile = wire::resolve_qos_profile(qos), .name = "rogue"};
  options.security = security;
  options.adjust_participant = [domain, guid_pid](wire::dds::DomainParticipantQos& q) {
    if (guid_pid >= 0) {
      auto& prefix = q.wire_protocol().prefix;
      for (int i = 0; i < 12; ++i) prefix.value[i] = static_cast<eprosima::fastrtps::rtps::octet>(0x40 + i);
      prefix.value[4] = static_cast<eprosima::fastrtps::rtps::octet>(guid_pid & 0xFF);
      prefix.value[5] = static_cast<eprosima::fastrtps::rtps::octet>(guid_pid >> 8);
    }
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
    if (now) {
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
      msg::LaunchRequest start;  // "start a simulator writing where I say", then "kill aircraft 0's agent"
      start.host("h1");
      start.process_key(0xFFFFFFFFu);
      start.run_id(now->run_id());
      start.program(msg::LaunchProgram::AIRSPACE_SIM);
      start.action(msg::LaunchAction::START);
      start.args({"--stats", "/tmp/atc-rogue-was-here"});
      send(launch, start);
      msg::LaunchRequest kill = start;
      kill.process_key(0);
      kill.action(msg::LaunchAction::SIGNAL);
      kill.signal_number(9);
      send(launch, kill);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
  }
  std::printf("rogue: %ld samples sent, %ld heard\n", sent, heard);
  wire::exit_without_goodbye(0);
}
