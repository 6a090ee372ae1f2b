// A host launcher's allow-list for launch requests (supervisor/lan/launch_args.h):
// the launcher's own profile, domain and keystore; output files only in its
// run directory; input files only from allowed directories; no other option
// and no --option=value form.
#include <gtest/gtest.h>

#include <algorithm>

#include "supervisor/lan/launch_args.h"

namespace atc {
namespace {

const LaunchArgPolicy kPolicy{"/etc/atc/lan.xml", 7, "/etc/atc/keystore", "/var/log/atc/run_5", {"/opt/atc/models"}};

std::string vet(const std::vector<std::string>& args, std::vector<std::string>* out = nullptr) {
  std::vector<std::string> o;
  const std::string why = vet_launch_args(args, kPolicy, o);
  if (out) *out = o;
  return why;
}

TEST(LaunchArgs, TheSupervisorsArgumentsPassWithTheLaunchersOwnSettings) {
  std::vector<std::string> out;
  EXPECT_EQ(vet({"--case", "B", "--seed", "3", "--qos", "/tmp/evil.xml", "--domain", "99", "--secure", "/tmp/ks",
                 "--stats", "/home/x/logs/sim_0000_stats.json", "--realtime"},
                &out),
            "");
  EXPECT_EQ(out, (std::vector<std::string>{"--case", "B", "--seed", "3", "--stats", "/var/log/atc/run_5/sim_0000_stats.json",
                                           "--realtime", "--qos", "/etc/atc/lan.xml", "--domain", "7", "--secure",
                                           "/etc/atc/keystore"}));
}

TEST(LaunchArgs, PathsOutsideTheAllowListAndUnknownFormsAreRefusedWithTheReason) {
  EXPECT_NE(vet({"--qos=/tmp/evil.xml"}).find("--option=value form"), std::string::npos);
  EXPECT_NE(vet({"--domain=3"}).find("--option=value form"), std::string::npos);
  EXPECT_NE(vet({"--model", "/etc/shadow"}).find("outside the launcher's allowed directories"), std::string::npos);
  EXPECT_NE(vet({"--model", "/opt/atc/models/../../../etc/shadow"}).find("outside"), std::string::npos);
  EXPECT_NE(vet({"--case", "/tmp/x.yaml"}).find("outside"), std::string::npos);
  EXPECT_NE(vet({"--exec", "/bin/sh"}).find("not an option"), std::string::npos);
  EXPECT_NE(vet({"--seed"}).find("has no value"), std::string::npos);
  EXPECT_NE(vet({"--trace", "/"}).find("names no file"), std::string::npos);
  EXPECT_EQ(vet({"--model", "/opt/atc/models/shipped.model", "--case", "steady:20"}), "");
}

}  // namespace
}  // namespace atc
