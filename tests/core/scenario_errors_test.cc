#include <gtest/gtest.h>

#include "airspace_sim/scenario/overrides.h"
#include "airspace_sim/scenario/bluesky_scn.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "doda/catalog/policy_catalog.h"

namespace atc {
namespace {

const char* kGood = R"(name: t
routes:
  - name: r0
    start: {lat_deg: 41.0, lon_deg: -95.0}
    exit:  {lat_deg: 41.0, lon_deg: -93.0}
  - name: r1
    start: {lat_deg: 40.0, lon_deg: -94.0}
    exit:  {lat_deg: 42.0, lon_deg: -94.0}
)";

/// The one diagnostic of parsing `text`, which must fail.
Diagnostic only_error(const std::string& text) {
  try {
    parse_scenario_yaml(text, "sector.yaml");
  } catch (const ScenarioError& e) {
    EXPECT_GE(e.diagnostics().size(), 1u);
    return e.diagnostics().front();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ScenarioErrors, TheGoodFileParses) {
  const Scenario s = parse_scenario_yaml(kGood, "sector.yaml");
  EXPECT_EQ(s.routes.size(), 2u);
  EXPECT_EQ(s.traffic.interarrival.min_s, 180.0);
}

TEST(ScenarioErrors, MissingFieldNamesFieldAndLine) {
  const Diagnostic d = only_error(replace(kGood, "    exit:  {lat_deg: 41.0, lon_deg: -93.0}\n", ""));
  EXPECT_EQ(d.file, "sector.yaml");
  EXPECT_EQ(d.field, "routes[0].exit");
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("missing"), std::string::npos);
}

TEST(ScenarioErrors, BadNumberNamesFieldLineAndText) {
  const Diagnostic d = only_error(replace(kGood, "lat_deg: 40.0", "lat_deg: forty"));
  EXPECT_EQ(d.field, "routes[1].start.lat_deg");
  EXPECT_EQ(d.line, 7);
  EXPECT_NE(d.message.find("'forty'"), std::string::npos);
  EXPECT_NE(d.format().find("sector.yaml:7:"), std::string::npos);
}

TEST(ScenarioErrors, ZeroLengthRoute) {
  const Diagnostic d = only_error(replace(kGood, "exit:  {lat_deg: 41.0, lon_deg: -93.0}", "exit:  {lat_deg: 41.0, lon_deg: -95.0}"));
  EXPECT_EQ(d.field, "routes[0]");
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("0 nm long"), std::string::npos);
}

TEST(ScenarioErrors, MinIntervalAboveMax) {
  const Diagnostic d = only_error(std::string(kGood) + "traffic:\n  density: custom\n  interarrival: {min_s: 400, max_s: 300}\n");
  EXPECT_EQ(d.field, "traffic.interarrival");
  EXPECT_EQ(d.line, 11);
  EXPECT_NE(d.message.find("greater than"), std::string::npos);
}

TEST(ScenarioErrors, UnknownFieldAndUnknownDensity) {
  EXPECT_EQ(only_error(std::string(kGood) + "trafic: {}\n").field, "trafic");
  const Diagnostic d = only_error(std::string(kGood) + "traffic: {density: extreme}\n");
  EXPECT_EQ(d.field, "traffic.density");
  EXPECT_NE(d.message.find("extreme"), std::string::npos);
}

TEST(ScenarioErrors, NegativeOrFractionalAircraftCount) {
  EXPECT_EQ(only_error(std::string(kGood) + "traffic: {total_aircraft: 2.5}\n").field, "traffic.total_aircraft");
  EXPECT_EQ(only_error(std::string(kGood) + "traffic: {total_aircraft: 1}\n").field, "traffic.total_aircraft");
}

TEST(ScenarioErrors, YamlSyntaxErrorHasALine) {
  const Diagnostic d = only_error("name: t\nroutes: [\n  {name: r0\n");
  EXPECT_GT(d.line, 0);
  EXPECT_NE(d.message.find("YAML syntax"), std::string::npos);
}

TEST(ScenarioErrors, DecisionIntervalMustBeAMultipleOfTheStep) {
  EXPECT_EQ(only_error(std::string(kGood) + "timing: {decision_interval_s: 12, integration_step_s: 0.7}\n").field,
            "timing.decision_interval_s");
  EXPECT_EQ(only_error(std::string(kGood) + "timing: {integration_step_s: 2}\n").field, "timing.integration_step_s");
}

TEST(ScenarioErrors, UnknownCaseNamesTheShippedOnes) {
  try {
    load_scenario("Q");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("case_a, case_b, case_c, case_d"), std::string::npos) << e.what();
  }
}

TEST(ScenarioErrors, UnknownPolicyNamesTheKnownOnes) {
  try {
    PolicyOptions options;
    options.name = "greedy";
    make_policy_factory(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'greedy'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("hold"), std::string::npos);
  }
}

TEST(ScenarioErrors, CommandLineOverridesAreCheckedUnderTheirOptionName) {
  const Scenario s = load_scenario("B");
  try {
    apply_overrides(s, ScenarioOverrides{std::nullopt, "400:300", std::nullopt});
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.diagnostics().front().field, "--interarrival");
  }
  EXPECT_THROW(apply_overrides(s, ScenarioOverrides{"extreme", std::nullopt, std::nullopt}), ScenarioError);
  EXPECT_THROW(apply_overrides(s, ScenarioOverrides{std::nullopt, "abc", std::nullopt}), ScenarioError);
  EXPECT_THROW(apply_overrides(s, ScenarioOverrides{std::nullopt, std::nullopt, 0}), ScenarioError);
  EXPECT_EQ(apply_overrides(s, ScenarioOverrides{"high", std::nullopt, 12}).traffic.interarrival.max_s, 180.0);
}

TEST(BlueSkyImport, CreAndAddwptMakeStraightRoutes) {
  const char* scn =
      "# two flights on one route, one on another\n"
      "00:00:00.00>CRE KL1,A320,41.0,-95.0,90,FL250,251\n"
      "00:00:00.00>ADDWPT KL1 41.0,-94.0\n"
      "00:00:00.00>ADDWPT KL1,41.0,-93.0\n"
      "00:03:00.00>CRE KL2 A320 41.0 -95.0 90 25000 251\n"
      "00:03:00.00>ADDWPT KL2 41.0 -93.0\n"
      "00:00:00.00>CRE KL3,A320,40.0,-94.0,0,FL250,251\n"
      "00:00:00.00>ADDWPT KL3 42.0,-94.0\n"
      "00:00:00.00>PAN 41.0 -94.0\n";
  const Scenario s = import_bluesky_scn(scn, "two.scn");
  ASSERT_EQ(s.routes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.routes[0].exit.lon_deg, -93.0);
  EXPECT_DOUBLE_EQ(s.aircraft.altitude_ft, 25000.0);
  EXPECT_EQ(s.name, "two");
}

TEST(BlueSkyImport, BadLinesAreNamed) {
  try {
    import_bluesky_scn("CRE KL1,A320,41.0,-95.0,90,FL250,251\nADDWPT KL9 41.0 -93.0\n", "x.scn");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.diagnostics().front().line, 2);
    EXPECT_NE(std::string(e.what()).find("KL9"), std::string::npos);
  }
  EXPECT_THROW(import_bluesky_scn("CRE KL1,A320,41.0,east,90,FL250,251\n", "x.scn"), ScenarioError);
  EXPECT_THROW(import_bluesky_scn("CRE KL1,A320,41.0,-95.0,90,FL250,251\nADDWPT KL1 42.0 -94.0\nADDWPT KL1 41.0 -93.0\n", "x.scn"),
               ScenarioError);  // a dog-leg
}

}  // namespace
}  // namespace atc
