// atc_rogue: a foreign participant on a run's domain. It listens to the
// clock to learn the run id, the step and the flying aircraft, then sends
// what a broken or hostile node might: well-formed advisories for real
// aircraft from a process that is not their agent (spoofed, with a made-up
// pid), advisories with garbage actions and NaN shares, stale and future
// steps, advisories for unknown aircraft, radar sweeps of NaN reports and
// sweeps that say the run has ended.
// Nothing of it may be applied; every piece must be counted.
//
//   atc_rogue --domain D --seconds S [--qos FILE]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

#include <fastrtps/utils/IPLocator.h>

#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"

int main(int argc, char** argv) {
  int domain = 0;
  double seconds = 10;
  std::string qos;
  CLI::App app{"atc_rogue: publishes spoofed and garbage advisories and states on a run's domain (tests)."};
  app.add_option("--domain", domain, "DDS domain id")->required();
  app.add_option("--seconds", seconds, "How long to keep publishing");
  app.add_option("--qos", qos, "QoS profile file");
  CLI11_PARSE(app, argc, argv);
  using namespace atc;
  // A hostile node does not keep to the profile's two peers: it announces
  // itself to the discovery port of every participant id of the domain, so
  // the agents discover it too and receive its states.
  wire::NodeOptions options{.domain_id = domain, .qos_profile = wire::resolve_qos_profile(qos), .name = "rogue"};
  options.adjust_participant = [domain](wire::dds::DomainParticipantQos& q) {
    const auto& port = q.wire_protocol().port;
    auto& peers = q.wire_protocol().builtin.initialPeersList;
    peers.clear();
    for (std::uint32_t id = 0; id < wire::kParticipantsPerDomain; ++id) {
      eprosima::fastrtps::rtps::Locator_t l;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(l, 127, 0, 0, 1);
      l.port = port.getUnicastPort(static_cast<std::uint32_t>(domain), id);  // metatraffic unicast
      peers.push_back(l);
    }
  };
  wire::Node node(options);
  auto clock = node.reader<msg::SimClock>();
  auto advisories = node.writer<msg::SpeedAdvisory>();
  auto sweeps = node.writer<msg::RadarSweep>();
  auto clocks = node.writer<msg::SimClock>();
  auto roster = node.writer<msg::AgentRoster>();
  auto lifecycle = node.writer<msg::AircraftLifecycle>();
  std::vector<wire::Received<msg::SimClock>> got;
  std::optional<msg::SimClock> now;
  long sent = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    got.clear();
    clock.take(got);
    if (!got.empty()) now = got.back().data;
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
        advisories.write(a);     // spoofed: well formed, wrong writer
        msg::SpeedAdvisory garbage = a;
        garbage.action(static_cast<msg::SpeedAction>(7));
        garbage.share_hold(std::nanf(""));
        advisories.write(garbage);
        msg::SpeedAdvisory stale = a;
        stale.step(now->step() - 3);
        advisories.write(stale);
        msg::SpeedAdvisory future = a;
        future.step(now->step() + 5);
        advisories.write(future);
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
        roster.write(r);
        msg::AircraftLifecycle l;  // a fake loss of separation
        l.aircraft_id(id);
        l.run_id(now->run_id());
        l.event(msg::LifecycleEvent::LOST_SEPARATION);
        lifecycle.write(l);
        sent += 6;
      }
      sweep.phase(msg::RunPhase::RUN_STEP);
      sweeps.write(sweep);
      msg::RadarSweep end;  // "the run is over": no agent may stop for it
      end.run_id(now->run_id());
      end.step(now->step());
      end.phase(msg::RunPhase::RUN_FINISHED);
      sweeps.write(end);
      msg::SpeedAdvisory unknown;
      unknown.share_hold(1.0f);
      unknown.aircraft_id(9999);
      unknown.run_id(now->run_id());
      unknown.step(now->step());
      advisories.write(unknown);
      msg::SimClock fake = *now;  // a clock racing ahead
      fake.step(now->step() + 1);
      clocks.write(fake);
      sent += 4;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::printf("rogue: %ld samples sent\n", sent);
  wire::exit_without_goodbye(0);
}
