// Participant ids of the one-host profile (idl/wire/node.h) with real
// participants: the supervisor's and the simulator's fixed ids are refused
// while another process of the domain holds them, and other processes take
// the free ids above them.
#include <gtest/gtest.h>

#include <string>

#include "idl/wire/node.h"

namespace atc {
namespace {

std::string clean_profile() { return std::string(ATC_SOURCE_DIR) + "/deploy/qos/clean.xml"; }

TEST(NodeIds, AFixedIdThatIsTakenIsRefusedWithTheDomainNamed) {
  constexpr int kDomain = 107;
  wire::Node first({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "first supervisor", .participant_id = wire::kSupervisorParticipantId});
  try {
    wire::Node second({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "second supervisor", .participant_id = wire::kSupervisorParticipantId});
    FAIL() << "a second participant took the supervisor's id";
  } catch (const wire::WireError& e) {
    EXPECT_NE(std::string(e.what()).find("domain 107 is in use"), std::string::npos) << e.what();
  }
  // Any other process still joins, on the first free id from 2.
  wire::Node agent({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "agent"});
  wire::Node sim({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "sim", .participant_id = wire::kSimParticipantId});  // id 1 was left free
}

}  // namespace
}  // namespace atc
