// Explicit schedules (traffic.schedule): read from YAML or CSV, flown as
// given, and every bad one refused with its file, line and what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "airspace_sim/world/world.h"

namespace atc {
namespace {

constexpr const char* kRoutes =
    "name: sched\n"
    "routes:\n"
    "  - {name: R0, start: {lat_deg: 41.0, lon_deg: -95.0}, exit: {lat_deg: 41.0, lon_deg: -93.0}}\n"
    "  - {name: R1, start: {lat_deg: 40.0, lon_deg: -94.0}, exit: {lat_deg: 42.0, lon_deg: -94.0}}\n";

Scenario parse(const std::string& traffic) { return parse_scenario_yaml(std::string(kRoutes) + traffic, "s.yaml"); }

/// The only problem of `traffic`, which must be refused.
Diagnostic only_error(const std::string& traffic) {
  try {
    parse(traffic);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u) << e.what();
    return e.diagnostics().front();
  }
  ADD_FAILURE() << "accepted:\n" << traffic;
  return {};
}

TEST(Schedule, EntriesFlyAtTheirTimesOnTheirRoutesWithTheirSpeeds) {
  const Scenario s = parse(
      "traffic:\n"
      "  schedule:\n"
      "    - {t_s: 30, route: R1, callsign: KL1}\n"
      "    - {t_s: 300, route: R0, callsign: KL2, cas_kts: 280}\n"
      "    - {t_s: 570.4, route: R0}\n");
  EXPECT_EQ(s.traffic.total_aircraft, 3);
  const std::vector<SpawnEvent> e = make_spawn_schedule(s, 1);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].t_s, 30.0);
  EXPECT_EQ(e[0].route, 1);
  EXPECT_FALSE(e[0].initial_tas_mps.has_value());
  EXPECT_EQ(e[1].route, 0);
  EXPECT_TRUE(e[1].initial_tas_mps.has_value());
  EXPECT_EQ(e[2].t_s, 570.0);  // on the 1 s integration grid
  // The same for every seed: the schedule is the traffic.
  const std::vector<SpawnEvent> other = make_spawn_schedule(s, 99);
  for (std::size_t i = 0; i < e.size(); ++i) EXPECT_EQ(other[i].t_s, e[i].t_s);

  // Nothing flies before the first entry; the 280 kt aircraft is faster.
  auto sector = std::make_shared<const Sector>(s);
  World world(sector, 1);
  EXPECT_TRUE(world.active().empty());
  while (world.t_s() < 288.0) world.advance();
  ASSERT_EQ(world.active().size(), 1u);
  world.advance();  // to t = 300, when KL2 is created
  ASSERT_EQ(world.active().size(), 2u);
  EXPECT_EQ(world.active()[1].spawn_t_s, 300.0);
  EXPECT_GT(world.active()[1].tas_mps, world.active()[0].tas_mps);
}

TEST(Schedule, ACsvFileNextToTheYamlIsRead) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("atc_sched_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml") << kRoutes << "traffic: {schedule: flights.csv}\n";
  std::ofstream(dir / "flights.csv") << "# comment\nt_s,route,callsign\n0,R0,A1\n270,R0,A2\n135,R1,B1\n";
  try {
    load_scenario_file((dir / "s.yaml").string());
    ADD_FAILURE() << "an unsorted CSV schedule was accepted";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.file, (dir / "flights.csv").string());
    EXPECT_EQ(d.line, 5);
    EXPECT_NE(d.message.find("B1: 135 s is earlier than the previous aircraft's (270 s)"), std::string::npos) << d.message;
  }
  std::ofstream(dir / "flights.csv") << "t_s,route,callsign\n0,R0,A1\n135,R1,B1\n270,R0,A2\n";
  const Scenario s = load_scenario_file((dir / "s.yaml").string());
  ASSERT_EQ(s.traffic.schedule.size(), 3u);
  EXPECT_EQ(s.traffic.schedule[2].callsign, "A2");
  std::ofstream(dir / "flights.csv") << "t_s,route,speed\n0,R0,250\n";
  EXPECT_THROW(load_scenario_file((dir / "s.yaml").string()), ScenarioError);  // unknown column
  std::filesystem::remove_all(dir);
}

TEST(Schedule, BadSchedulesAreRefusedAtTheirLine) {
  const std::string head = "traffic:\n  schedule:\n    - {t_s: 0, route: R0, callsign: A1}\n";
  Diagnostic d = only_error(head + "    - {t_s: 60, route: R7}\n");
  EXPECT_EQ(d.line, 8);
  EXPECT_EQ(d.field, "traffic.schedule[1].route");
  EXPECT_NE(d.message.find("unknown route 'R7' (known: R0, R1)"), std::string::npos) << d.message;

  d = only_error(head + "    - {t_s: 600, route: R1}\n    - {t_s: 300, route: R1}\n");
  EXPECT_EQ(d.line, 9);
  EXPECT_NE(d.message.find("earlier than the previous aircraft's (600 s)"), std::string::npos) << d.message;

  d = only_error("traffic:\n  schedule:\n    - {t_s: -5, route: R0}\n");
  EXPECT_EQ(d.line, 7);
  EXPECT_EQ(d.field, "traffic.schedule[0].t_s");

  // 10 s at about 390 kt TAS: 1.1 nm behind A1 on R0, under the 3 nm minimum.
  d = only_error(head + "    - {t_s: 10, route: R0, callsign: A2}\n");
  EXPECT_EQ(d.line, 8);
  EXPECT_NE(d.message.find("A2: created 1.") , std::string::npos) << d.message;
  EXPECT_NE(d.message.find("nm behind A1 (t_s 0) on route R0, closer than the separation minimum (3 nm)"),
            std::string::npos) << d.message;
  // Two routes at one time are fine; one route 60 s apart is too.
  EXPECT_NO_THROW(parse(head + "    - {t_s: 0, route: R1}\n    - {t_s: 60, route: R0}\n"));

  d = only_error(head + "    - {t_s: 60, route: R1, callsign: A1}\n");
  EXPECT_NE(d.message.find("callsign given twice"), std::string::npos) << d.message;
  d = only_error(head + "    - {t_s: 60, route: R1, cas_kts: 500}\n");
  EXPECT_EQ(d.field, "traffic.schedule[1].cas_kts");

  d = only_error(head + "  total_aircraft: 10\n");
  EXPECT_EQ(d.field, "traffic.total_aircraft");
  EXPECT_NE(d.message.find("does not apply with traffic.schedule"), std::string::npos);
  d = only_error(head + "  density: high\n");
  EXPECT_EQ(d.field, "traffic.density");
}

TEST(Schedule, TrafficOptionsDoNotApplyToASchedule) {
  const Scenario s = parse("traffic:\n  schedule:\n    - {t_s: 0, route: R0}\n");
  for (const ScenarioOverrides& o : {ScenarioOverrides{"high", std::nullopt, std::nullopt},
                                     ScenarioOverrides{std::nullopt, "100:200", std::nullopt},
                                     ScenarioOverrides{std::nullopt, std::nullopt, 12}}) {
    try {
      apply_overrides(s, o);
      ADD_FAILURE() << "a traffic option was applied to a schedule";
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find("does not apply: s.yaml has an explicit schedule of 1 aircraft"),
                std::string::npos) << e.what();
    }
  }
  ScenarioOverrides on_los;
  on_los.on_los = "continue";
  EXPECT_EQ(apply_overrides(s, on_los).separation.on_los, OnLos::kContinue);
  on_los.on_los = "ignore";
  EXPECT_THROW(apply_overrides(s, on_los), ScenarioError);
}

}  // namespace
}  // namespace atc
