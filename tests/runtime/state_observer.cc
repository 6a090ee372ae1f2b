// atc_observer: what an observer of a run (a display, a recorder) sees on
// atc/aircraft_state, the radar updates by aircraft. It counts the aircraft
// it received reports of and those whose instance the simulator ended, until
// the clock says the run is over, then prints one line:
//
//   observer: aircraft 30, ended 30, reports 2718, last step 278
//
//   atc_observer --domain D [--seconds S] [--qos FILE]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"

int main(int argc, char** argv) {
  int domain = 0;
  double seconds = 120;
  std::string qos;
  CLI::App app{"atc_observer: counts the aircraft seen on atc/aircraft_state until the run ends (tests)."};
  app.add_option("--domain", domain, "DDS domain id")->required();
  app.add_option("--seconds", seconds, "Give up after this long");
  app.add_option("--qos", qos, "QoS profile file");
  CLI11_PARSE(app, argc, argv);
  using namespace atc;
  wire::Node node({.domain_id = domain, .qos_profile = wire::resolve_qos_profile(qos), .name = "observer"});
  auto states = node.reader<msg::AircraftState>();
  auto clock = node.reader<msg::SimClock>();
  wire::Waiter waiter;
  waiter.attach(states);
  waiter.attach(clock);
  std::set<std::uint32_t> seen, ended;
  std::map<wire::dds::InstanceHandle_t, std::uint32_t> aircraft_of;
  long reports = 0;
  std::int64_t last_step = -1;
  bool over = false;
  std::vector<wire::Received<msg::SimClock>> clocks;
  auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    waiter.wait(std::chrono::milliseconds(100));
    msg::AircraftState s;
    wire::dds::SampleInfo info;
    while (states.raw()->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        seen.insert(s.aircraft_id());
        aircraft_of[info.instance_handle] = s.aircraft_id();
        ++reports;
        last_step = std::max<std::int64_t>(last_step, s.step());
      } else if (info.instance_state == wire::dds::NOT_ALIVE_DISPOSED_INSTANCE_STATE) {
        // A disposed instance's sample has no data (and Fast DDS 2.9 has no get_key_value).
        if (const auto it = aircraft_of.find(info.instance_handle); it != aircraft_of.end()) ended.insert(it->second);
      }
    }
    clocks.clear();
    clock.take(clocks);
    for (const auto& c : clocks) {
      const bool end = c.data.phase() == msg::RunPhase::RUN_FINISHED || c.data.phase() == msg::RunPhase::RUN_ABORTED;
      if (end && !over) {
        over = true;  // the last instances' ends travel on another topic: wait for them a little
        until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
      }
    }
  }
  std::printf("observer: aircraft %zu, ended %zu, reports %ld, last step %lld%s\n", seen.size(), ended.size(), reports,
              static_cast<long long>(last_step), over ? "" : " (the run did not end in time)");
  wire::exit_without_goodbye(over ? 0 : 1);
}
