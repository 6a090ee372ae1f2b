// The advisory binding's parsing (idl/wire/security.h): a writer speaks for
// an aircraft only through exactly one literal partition "aircraft_N".
// Fast DDS matches partitions as patterns both ways, so access control lets
// agent 3 create a writer in "aircraft_*" or "aircraft_[03]"; such a writer
// must bind to no aircraft here.
#include <gtest/gtest.h>

#include "idl/wire/security.h"

namespace atc::wire {
namespace {

TEST(AdvisoryBinding, OneLiteralPartitionNamesTheAircraft) {
  EXPECT_EQ(advisory_partition(17), "aircraft_17");
  EXPECT_EQ(aircraft_of_partitions({"aircraft_17"}), 17u);
  EXPECT_EQ(aircraft_of_partitions({"aircraft_0"}), 0u);
}

TEST(AdvisoryBinding, PatternsSecondPartitionsAndJunkBindNothing) {
  for (const std::vector<std::string>& p : std::vector<std::vector<std::string>>{
           {}, {""}, {"aircraft_*"}, {"aircraft_[03]"}, {"aircraft_?"}, {"aircraft_3", "aircraft_0"},
           {"aircraft_"}, {"aircraft_03"}, {"aircraft_-1"}, {"aircraft_99999999999"}, {"host_1"}}) {
    EXPECT_FALSE(aircraft_of_partitions(p).has_value()) << (p.empty() ? "(none)" : p[0]);
  }
}

TEST(RoleGrants, EachRoleNeedsItsOwnTopicsOnly) {
  EXPECT_EQ(role_grants(agent_identity(4)).publish, std::vector<std::string>{"atc/speed_advisory@aircraft_4"});
  EXPECT_EQ(role_grants("airspace_sim").publish.front(), "atc/radar_sweep");
  EXPECT_EQ(role_grants("supervisor").publish, (std::vector<std::string>{"atc/launch_request", "atc/agent_roster"}));
  EXPECT_EQ(role_grants(launcher_identity("h1")).subscribe, std::vector<std::string>{"atc/launch_request"});
  EXPECT_THROW(role_grants("aircraft_agent_x"), WireError);
  EXPECT_THROW(role_grants("mallory"), WireError);
}

}  // namespace
}  // namespace atc::wire
