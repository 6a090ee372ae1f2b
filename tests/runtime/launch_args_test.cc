// A host launcher's command line for a typed launch request
// (supervisor/lan/launch_args.h): its own binaries, profile, domain and
// keystore; output files only in its run directory, under names it derives;
// scenario and model files only by plain name from its directories; every
// number bounded, every enum checked; each refusal with its reason and kind.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>

#include "supervisor/lan/host_directory.h"
#include "supervisor/lan/launch_args.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

class LaunchArgs : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("atc_launch_args_" + std::to_string(::getpid()));
    fs::create_directories(root_ / "models");
    fs::create_directories(root_ / "scenarios");
    std::ofstream(root_ / "models" / "case_a_seed2.model") << "model";
    std::ofstream(root_ / "scenarios" / "my_sector.yaml") << "sector";
    std::ofstream(root_ / "secret.model") << "not in the allow-list";
    fs::create_symlink(root_ / "secret.model", root_ / "models" / "link.model");  // leads outside
    config_ = {"/usr/bin/airspace_sim", "/usr/bin/aircraft_agent", "/etc/atc/lan.xml", 7, "/etc/atc/keystore",
               "/var/log/atc/run_5", {root_ / "scenarios"}, {root_ / "models"}};
  }
  void TearDown() override { fs::remove_all(root_); }

  /// A well-formed START of aircraft 3's first agent in simulation 2.
  static msg::LaunchRequest agent_request() {
    msg::LaunchRequest r;
    r.host("h1");
    r.process_key(3);
    r.run_id(5);
    r.program(msg::AIRCRAFT_AGENT);
    r.action(msg::START);
    r.run().simulation_index(2);
    r.run().seed(42);
    r.run().scenario("B");
    r.agent().sim_pid(1234);
    r.agent().policy("da+do");
    r.agent().doda_n(5);
    r.agent().doda_m(5);
    r.agent().doda_p(0.2);
    r.agent().doda_a(0.1);
    return r;
  }
  static msg::LaunchRequest sim_request() {
    msg::LaunchRequest r = agent_request();
    r.process_key(kSimProcessKey);
    r.program(msg::AIRSPACE_SIM);
    r.simulator().advisory_timeout_s(60.0);
    r.simulator().supervisor_pid(99);
    return r;
  }
  Verdict build(const msg::LaunchRequest& r, LaunchCommand* out = nullptr) {
    LaunchCommand c;
    const Verdict v = build_launch_command(r, config_, c);
    if (out) *out = c;
    return v;
  }
  /// The refusal's kind, and that its reason contains `words`.
  void expect_refused(const msg::LaunchRequest& r, Refusal kind, const std::string& words) {
    const Verdict v = build(r);
    EXPECT_EQ(v.refusal, kind) << v.reason;
    EXPECT_NE(v.reason.find(words), std::string::npos) << "reason: " << v.reason;
  }
  static bool has(const std::vector<std::string>& argv, const std::string& option, const std::string& value) {
    for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
      if (argv[i] == option && argv[i + 1] == value) return true;
    }
    return false;
  }

  fs::path root_;
  LauncherConfig config_;
};

TEST_F(LaunchArgs, AnAgentRunsWithTheLaunchersOwnBinaryProfileDomainKeystoreAndFileNames) {
  msg::LaunchRequest r = agent_request();
  r.incarnation(1);
  r.agent().model("case_a_seed2.model");
  r.agent().write_trace(true);
  r.agent().first_sweep_timeout_s(75);  // a 500-aircraft run's (simulation_driver.cc)
  r.agent().sweep_gap_timeout_s(165);
  LaunchCommand c;
  ASSERT_TRUE(build(r, &c).accepted()) << build(r).reason;
  EXPECT_EQ(c.argv.front(), "/usr/bin/aircraft_agent");
  EXPECT_TRUE(has(c.argv, "--first-sweep-timeout", "75"));
  EXPECT_TRUE(has(c.argv, "--sweep-gap-timeout", "165"));
  EXPECT_TRUE(has(c.argv, "--aircraft-id", "3"));
  EXPECT_TRUE(has(c.argv, "--incarnation", "1"));
  EXPECT_TRUE(has(c.argv, "--sim-pid", "1234"));
  EXPECT_TRUE(has(c.argv, "--case", "B"));
  EXPECT_TRUE(has(c.argv, "--seed", "42"));
  EXPECT_TRUE(has(c.argv, "--run-id", "5"));
  EXPECT_TRUE(has(c.argv, "--policy", "da+do"));
  EXPECT_TRUE(has(c.argv, "--model", fs::canonical(root_ / "models" / "case_a_seed2.model").string()));
  EXPECT_TRUE(has(c.argv, "--doda-p", "0.20000000000000001"));  // exact: the agent reads back the same double
  EXPECT_TRUE(has(c.argv, "--doda-action", "sample"));
  EXPECT_TRUE(has(c.argv, "--qos", "/etc/atc/lan.xml"));
  EXPECT_TRUE(has(c.argv, "--domain", "7"));
  EXPECT_TRUE(has(c.argv, "--secure", "/etc/atc/keystore"));
  EXPECT_TRUE(has(c.argv, "--trace", "/var/log/atc/run_5/sim_0002_aircraft_003.1.trace.csv"));
  EXPECT_EQ(c.log_file, "/var/log/atc/run_5/sim_0002_agents.log");
  EXPECT_EQ(std::count(c.argv.begin(), c.argv.end(), "--realtime"), 0);  // an agent follows the simulator's clock
}

TEST_F(LaunchArgs, ASimulatorGetsItsTimingStatsAndTrafficTyped) {
  msg::LaunchRequest r = sim_request();
  r.run().scenario("my_sector.yaml");
  r.run().density(msg::DENSITY_CUSTOM);
  r.run().interarrival_min_s(60);
  r.run().interarrival_max_s(90);
  r.run().aircraft(9);
  r.run().on_los(msg::ON_LOS_CONTINUE);
  r.run().time_mode(msg::TIME_REALTIME);
  r.run().time_scale(20);
  r.simulator().write_stats(true);
  LaunchCommand c;
  ASSERT_TRUE(build(r, &c).accepted()) << build(r).reason;
  EXPECT_EQ(c.argv.front(), "/usr/bin/airspace_sim");
  EXPECT_TRUE(has(c.argv, "--case", fs::canonical(root_ / "scenarios" / "my_sector.yaml").string()));
  EXPECT_TRUE(has(c.argv, "--interarrival", "60:90"));
  EXPECT_TRUE(has(c.argv, "--aircraft", "9"));
  EXPECT_TRUE(has(c.argv, "--on-los", "continue"));
  EXPECT_TRUE(has(c.argv, "--time-scale", "20"));
  EXPECT_EQ(std::count(c.argv.begin(), c.argv.end(), "--realtime"), 1);
  EXPECT_TRUE(has(c.argv, "--advisory-timeout", "60"));
  EXPECT_TRUE(has(c.argv, "--supervisor-pid", "99"));
  EXPECT_TRUE(has(c.argv, "--stats", "/var/log/atc/run_5/sim_0002_stats.json"));
  EXPECT_EQ(c.log_file, "/var/log/atc/run_5/sim_0002.log");
  config_.keystore.clear();  // plain DDS: no --secure
  ASSERT_TRUE(build(r, &c).accepted());
  EXPECT_EQ(std::count(c.argv.begin(), c.argv.end(), "--secure"), 0);
}

TEST_F(LaunchArgs, UnknownScenariosAndModelsOutsideTheAllowListAreRefusedWithTheReason) {
  msg::LaunchRequest r = sim_request();
  r.run().scenario("nowhere.yaml");
  expect_refused(r, Refusal::kNotAllowed, "in none of the launcher's scenario directories");
  r.run().scenario("/etc/passwd");
  expect_refused(r, Refusal::kBadField, "neither a shipped case");
  r.run().scenario("../scenarios/my_sector.yaml");
  expect_refused(r, Refusal::kBadField, "neither a shipped case");
  r.run().scenario("E");
  expect_refused(r, Refusal::kNotAllowed, "scenario 'E'");
  r.run().scenario("steady:20");
  EXPECT_TRUE(build(r).accepted());

  msg::LaunchRequest a = agent_request();
  a.agent().model("/etc/shadow");
  expect_refused(a, Refusal::kBadField, "not a plain file name");
  a.agent().model("..");
  expect_refused(a, Refusal::kBadField, "not a plain file name");
  a.agent().model("x..model");
  expect_refused(a, Refusal::kBadField, "not a plain file name");
  a.agent().model("secret.model");  // beside the directory, not in it
  expect_refused(a, Refusal::kNotAllowed, "in none of the launcher's model directories");
  a.agent().model("link.model");  // in it, but a link that leads outside
  expect_refused(a, Refusal::kNotAllowed, "in none of the launcher's model directories");
  a.agent().model("");
  a.agent().policy("rm -rf");
  expect_refused(a, Refusal::kNotAllowed, "not a known policy");
}

TEST_F(LaunchArgs, AbsurdNumbersAndOutOfRangeEnumsAreRefused) {
  const auto refused = [&](auto change, const std::string& words) {
    msg::LaunchRequest r = agent_request();
    change(r);
    expect_refused(r, Refusal::kBadField, words);
  };
  refused([](auto& r) { r.run().simulation_index(5000000); }, "simulation index");
  refused([](auto& r) { r.run().aircraft(1000000); }, "aircraft 1000000");
  refused([](auto& r) { r.run().density(static_cast<msg::LaunchDensity>(9)); }, "no LaunchDensity");
  refused([](auto& r) {
    r.run().density(msg::DENSITY_CUSTOM);
    r.run().interarrival_min_s(90);
    r.run().interarrival_max_s(60);
  }, "interarrival");
  refused([](auto& r) {
    r.run().density(msg::DENSITY_CUSTOM);
    r.run().interarrival_min_s(std::nan(""));
    r.run().interarrival_max_s(60);
  }, "interarrival");
  refused([](auto& r) { r.agent().doda_n(0); }, "DODA n 0");
  refused([](auto& r) { r.agent().doda_m(100000); }, "DODA n");
  refused([](auto& r) { r.agent().doda_p(1.5); }, "DODA p");
  refused([](auto& r) { r.agent().doda_a(std::numeric_limits<double>::infinity()); }, "DODA p");
  refused([](auto& r) { r.agent().doda_vote(static_cast<msg::LaunchDodaVote>(4)); }, "out of its enum");
  refused([](auto& r) { r.agent().deadline_s(-1); }, "deadline");
  refused([](auto& r) { r.agent().first_sweep_timeout_s(-1); }, "first-sweep timeout");
  refused([](auto& r) { r.agent().first_sweep_timeout_s(std::nan("")); }, "first-sweep timeout");
  refused([](auto& r) { r.agent().first_sweep_timeout_s(1e9); }, "first-sweep timeout");
  refused([](auto& r) { r.agent().sweep_gap_timeout_s(-1); }, "sweep-gap timeout");
  refused([](auto& r) { r.agent().sweep_gap_timeout_s(std::nan("")); }, "sweep-gap timeout");
  refused([](auto& r) { r.agent().sweep_gap_timeout_s(1e9); }, "sweep-gap timeout");
  refused([](auto& r) { r.agent().sim_pid(4294967295u); }, "no process id");
  refused([](auto& r) { r.process_key(kSimProcessKey); }, "aircraft id");
  refused([](auto& r) { r.incarnation(4000000); }, "incarnation");
  refused([](auto& r) { r.program(static_cast<msg::LaunchProgram>(2)); }, "no LaunchProgram");
  msg::LaunchRequest s = sim_request();
  s.process_key(0);
  expect_refused(s, Refusal::kBadField, "simulator's process key");
  s = sim_request();
  s.run().time_mode(msg::TIME_REALTIME);
  s.run().time_scale(0);
  expect_refused(s, Refusal::kBadField, "time scale");
  s.run().time_scale(1e9);
  expect_refused(s, Refusal::kBadField, "time scale");
  s = sim_request();
  s.simulator().advisory_timeout_s(-5);
  expect_refused(s, Refusal::kBadField, "advisory timeout");
}

TEST_F(LaunchArgs, OnlyTheSupervisorsSignalsMapBothWays) {
  for (int sig : {SIGTERM, SIGKILL, SIGINT, SIGSTOP, SIGCONT}) {
    const auto kind = signal_kind(sig);
    ASSERT_TRUE(kind.has_value()) << sig;
    EXPECT_EQ(signal_number(*kind), sig);
  }
  EXPECT_FALSE(signal_kind(SIGSEGV).has_value());
  EXPECT_FALSE(signal_kind(SIGUSR1).has_value());
  EXPECT_FALSE(signal_number(static_cast<msg::LaunchSignal>(17)).has_value());
  EXPECT_EQ(simulation_stem(7), "sim_0007");
}

// The supervisor's side of the quota: it places on a host only up to the
// quota the launcher announces for one supervisor, not its whole capacity.
TEST(HostDirectory, PlacesWithinTheQuotaOfOneSupervisor) {
  HostDirectory d(std::chrono::seconds(3));
  const auto t0 = HostDirectory::Clock::now();
  d.heard("h1", 10, 1, 4, 0, t0, 2);  // capacity 4, quota 2
  d.heard("h2", 11, 1, 4, 0, t0);     // no quota announced: the capacity
  int on_h1 = 0;
  for (int i = 0; i < 6; ++i) {
    const auto h = d.place();
    ASSERT_TRUE(h.has_value()) << i;
    on_h1 += *h == "h1";
    d.placed(*h, +1);
  }
  EXPECT_EQ(on_h1, 2);
  EXPECT_FALSE(d.place().has_value());  // 2 + 4: full for this supervisor
}

}  // namespace
}  // namespace atc
