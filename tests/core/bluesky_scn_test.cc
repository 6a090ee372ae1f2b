// BlueSky scenarios: the import keeps creation times, callsigns and named
// routes and lists what it drops; an exported run's traffic imports back to
// the same scenario and the same results.
#include <gtest/gtest.h>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "airspace_sim/results/bluesky_export.h"
#include "airspace_sim/scenario/bluesky_scn.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"

namespace atc {
namespace {

constexpr const char* kSample =
    "# three routes, four aircraft, and what a BlueSky user adds\n"
    "00:00:00.00>DT 1.0\n"
    "00:00:00.00>ASAS ON\n"
    "00:00:00.00>PAN 41.3,-93.8\n"
    "00:00:00.00>DEFWPT R0,41.0144,-95.0246\n"
    "00:00:00.00>DEFWPT R1,41.5920,-92.5640\n"
    "00:00:00.00>CRE KL001,A320,41.0144,-92.5640,270,25000,251\n"
    "00:00:00.00>ADDWPT KL001 R0\n"
    "00:00:10.00>SPD KL001 260\n"
    "00:01:30.00>CRE KL002,A320,41.5920,-95.0246,90,25000,251\n"
    "00:01:30.00>ADDWPT KL002,R1\n"
    "00:04:30.00>CRE KL003 A320 41.0144 -92.5640 270 FL250 251\n"
    "00:04:30.00>ADDWPT KL003 41.0144,-95.0246\n"
    "00:05:00.00>ALT KL002 FL260\n"
    "00:05:00.00>HDG KL003 270\n"
    "00:06:00.00>SPD KL002 240\n"
    "00:06:30.00>CRE KL004,A320,42.2628,-93.79429,180,FL250,260\n"
    "00:06:30.00>ADDWPT KL004 40.3548,-93.79429\n";

TEST(BlueSkyScn, CreTimesCallsignsAndNamedRoutesAreKeptAndTheRestIsCounted) {
  const Scenario s = import_bluesky_scn(kSample, "b.scn");
  ASSERT_EQ(s.routes.size(), 3u);
  EXPECT_EQ(s.routes[0].name, "R0");
  EXPECT_EQ(s.routes[1].name, "R1");
  EXPECT_EQ(s.routes[2].name, "r2");  // its exit has no name
  ASSERT_EQ(s.traffic.schedule.size(), 4u);
  EXPECT_EQ(s.traffic.total_aircraft, 4);
  const double t[] = {0, 90, 270, 390};
  const char* callsign[] = {"KL001", "KL002", "KL003", "KL004"};
  const char* route[] = {"R0", "R1", "R0", "r2"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.traffic.schedule[i].t_s, t[i]);
    EXPECT_EQ(s.traffic.schedule[i].callsign, callsign[i]);
    EXPECT_EQ(s.traffic.schedule[i].route, route[i]);
  }
  EXPECT_FALSE(s.traffic.schedule[0].cas_kts.has_value());  // the scenario's initial speed, 251
  EXPECT_EQ(s.traffic.schedule[3].cas_kts, 260.0);
  ASSERT_EQ(s.import_notes.size(), 2u);
  EXPECT_EQ(s.import_notes[0], "b.scn: 4 aircraft on 3 routes (R0, R1, r2), created at their CRE times (0.00-390.00 s)");
  EXPECT_EQ(s.import_notes[1], "b.scn: ignored: 2 x SPD, 1 x ALT, 1 x ASAS, 1 x DT, 1 x HDG, 1 x PAN");
}

TEST(BlueSkyScn, BadTimeStampsAndUnknownWaypointsAreNamed) {
  try {
    import_bluesky_scn("00:00:00.00>CRE KL1,A320,41.0,-95.0,90,FL250,251\n0:01>ADDWPT KL1 41.0 -93.0\n", "x.scn");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.diagnostics().front().line, 2);
    EXPECT_NE(std::string(e.what()).find("bad time stamp '0:01'"), std::string::npos) << e.what();
  }
  try {
    import_bluesky_scn("CRE KL1,A320,41.0,-95.0,90,FL250,251\nADDWPT KL1 SPY\n", "x.scn");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.diagnostics().front().line, 2);
    EXPECT_NE(std::string(e.what()).find("waypoint 'SPY' is not defined"), std::string::npos) << e.what();
  }
  // Two aircraft created 5 s apart on one route: under 3 nm at creation, at the second CRE's line.
  try {
    import_bluesky_scn("00:00:00.00>CRE A,A320,41.0,-95.0,90,FL250,251\n00:00:00.00>ADDWPT A 41.0 -93.0\n"
                       "00:00:05.00>CRE B,A320,41.0,-95.0,90,FL250,251\n00:00:05.00>ADDWPT B 41.0 -93.0\n", "x.scn");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.diagnostics().front().file, "x.scn");
    EXPECT_EQ(e.diagnostics().front().line, 3);
    EXPECT_NE(std::string(e.what()).find("B: created 0."), std::string::npos) << e.what();
  }
}

/// Every outcome and violation of two results, field by field.
void expect_same(const SimulationResult& a, const SimulationResult& b) {
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.los_events, b.los_events);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.outcomes.size(), b.outcomes.size());
  for (std::size_t i = 0; i < a.outcomes.size(); ++i) {
    EXPECT_EQ(a.outcomes[i].route, b.outcomes[i].route);
    EXPECT_EQ(a.outcomes[i].spawn_t_s, b.outcomes[i].spawn_t_s);
    EXPECT_EQ(a.outcomes[i].end_t_s, b.outcomes[i].end_t_s);
    EXPECT_EQ(a.outcomes[i].status, b.outcomes[i].status);
    EXPECT_EQ(a.outcomes[i].speed_changes, b.outcomes[i].speed_changes);
  }
  ASSERT_EQ(a.violations.size(), b.violations.size());
  for (std::size_t i = 0; i < a.violations.size(); ++i) {
    EXPECT_EQ(a.violations[i].t_s, b.violations[i].t_s);
    EXPECT_EQ(a.violations[i].loss.dist_m, b.violations[i].loss.dist_m);
  }
}

TEST(BlueSkyScn, AScheduleRoundTripsThroughExportAndImportToIdenticalResults) {
  const char* yaml =
      "name: rt\n"
      "routes:\n"
      "  - {name: west, start: {lat_deg: 41.0144, lon_deg: -92.5640}, exit: {lat_deg: 41.0144, lon_deg: -95.0246}}\n"
      "  - {name: east, start: {lat_deg: 41.5920, lon_deg: -95.0246}, exit: {lat_deg: 41.5920, lon_deg: -92.5640}}\n"
      "  - {name: south, start: {lat_deg: 42.2628, lon_deg: -93.79429}, exit: {lat_deg: 40.3548, lon_deg: -93.79429}}\n"
      "traffic:\n"
      "  schedule:\n"
      "    - {t_s: 0, route: west, callsign: W1}\n"
      "    - {t_s: 40, route: south, callsign: S1, cas_kts: 270.5}\n"
      "    - {t_s: 135, route: east, callsign: E1}\n"
      "    - {t_s: 270, route: west, callsign: W2}\n"
      "    - {t_s: 310, route: south, callsign: S2}\n"
      "    - {t_s: 405, route: east, callsign: E2, cas_kts: 240}\n";
  for (const OnLos on_los : {OnLos::kRemove, OnLos::kContinue}) {
    Scenario original = parse_scenario_yaml(yaml, "rt.yaml");
    original.separation.on_los = on_los;
    const auto a = std::make_shared<const Sector>(original);
    const std::string scn = export_bluesky_scn(*a, make_spawn_schedule(original, 1), "round trip");
    Scenario imported = import_bluesky_scn(scn, "rt.scn");
    EXPECT_EQ(imported.import_notes.size(), 1u) << "the export holds nothing the import drops";
    imported.separation.on_los = on_los;
    ASSERT_EQ(imported.routes.size(), original.routes.size());
    for (std::size_t r = 0; r < original.routes.size(); ++r) {
      EXPECT_EQ(imported.routes[r].name, original.routes[r].name);
      EXPECT_EQ(imported.routes[r].start.lat_deg, original.routes[r].start.lat_deg);
      EXPECT_EQ(imported.routes[r].exit.lon_deg, original.routes[r].exit.lon_deg);
    }
    ASSERT_EQ(imported.traffic.schedule.size(), original.traffic.schedule.size());
    for (std::size_t i = 0; i < original.traffic.schedule.size(); ++i) {
      EXPECT_EQ(imported.traffic.schedule[i].t_s, original.traffic.schedule[i].t_s);
      EXPECT_EQ(imported.traffic.schedule[i].callsign, original.traffic.schedule[i].callsign);
      EXPECT_EQ(imported.traffic.schedule[i].cas_kts, original.traffic.schedule[i].cas_kts);
    }
    const auto b = std::make_shared<const Sector>(imported);
    HoldPolicy hold;
    MvpPolicy mvp;
    for (Policy* p : {static_cast<Policy*>(&hold), static_cast<Policy*>(&mvp)}) {
      expect_same(run_simulation(a, 1, 0, *p, EpisodeConfig{}), run_simulation(b, 1, 0, *p, EpisodeConfig{}));
    }
  }
}

TEST(BlueSkyScn, ARandomScheduleExportsWithGeneratedCallsigns) {
  const Scenario b = load_scenario("B");
  const auto sector = std::make_shared<const Sector>(b);
  const std::vector<SpawnEvent> traffic = make_spawn_schedule(b, 7);
  const Scenario imported = import_bluesky_scn(export_bluesky_scn(*sector, traffic, "case B seed 7"), "b7.scn");
  ASSERT_EQ(imported.traffic.schedule.size(), traffic.size());
  EXPECT_EQ(imported.traffic.schedule[0].callsign, "AC000");
  const std::vector<SpawnEvent> again = make_spawn_schedule(imported, 123);
  for (std::size_t i = 0; i < traffic.size(); ++i) {
    EXPECT_EQ(again[i].t_s, traffic[i].t_s);
    EXPECT_EQ(again[i].route, traffic[i].route);
  }
}

}  // namespace
}  // namespace atc
