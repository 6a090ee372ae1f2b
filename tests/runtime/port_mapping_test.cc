// The port mappings of one host (idl/wire/port_mapping.h): the supervisor's
// choice by participant count, the domain limit of each mapping, and a real
// participant on an id only the vast mapping has (steady:500 needs 504).
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "idl/wire/node.h"
#include "idl/wire/port_mapping.h"
#include "idl/wire/qos_profile.h"

namespace atc {
namespace {

std::string clean_profile() { return std::string(ATC_SOURCE_DIR) + "/deploy/qos/clean.xml"; }

/// Sets $ATC_DDS_PORTS for one test and restores it.
class PortsEnv {
 public:
  explicit PortsEnv(const char* value) {
    if (const char* v = std::getenv(wire::kPortMappingEnvVar)) old_ = v;
    if (value == nullptr) ::unsetenv(wire::kPortMappingEnvVar);
    else ::setenv(wire::kPortMappingEnvVar, value, 1);
  }
  ~PortsEnv() {
    if (old_.empty()) ::unsetenv(wire::kPortMappingEnvVar);
    else ::setenv(wire::kPortMappingEnvVar, old_.c_str(), 1);
  }

 private:
  std::string old_;
};

TEST(PortMapping, TheSmallestMappingThatFitsIsChosenAndPassedOn) {
  const std::pair<int, const char*> cases[] = {{4, "standard"}, {120, "standard"}, {121, "wide"},
                                               {245, "wide"},   {246, "vast"},      {504, "vast"}};
  for (const auto& [participants, expected] : cases) {
    PortsEnv env(nullptr);
    wire::choose_port_mapping(participants);
    EXPECT_STREQ(std::getenv(wire::kPortMappingEnvVar), expected) << participants << " participants";
  }
  // More than any mapping holds at once: the largest (ids are reused as processes end).
  PortsEnv env(nullptr);
  EXPECT_EQ(wire::choose_port_mapping(5000), wire::PortMapping::kVast);
}

TEST(PortMapping, ANamedMappingTooSmallForTheRunIsRefused) {
  PortsEnv env("wide");
  try {
    wire::choose_port_mapping(504);
    FAIL() << "wide accepted 504 participants";
  } catch (const wire::WireError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fits 245"), std::string::npos) << what;
    EXPECT_NE(what.find("needs 504"), std::string::npos) << what;
  }
  PortsEnv bogus("huge");
  EXPECT_THROW(wire::current_port_mapping(), wire::WireError);
}

TEST(PortMapping, EveryDomainOfAMappingHasItsPortsBelow65536AndNoOtherIsAccepted) {
  const std::pair<wire::PortMapping, int> limits[] = {
      {wire::PortMapping::kStandard, 231}, {wire::PortMapping::kWide, 115}, {wire::PortMapping::kVast, 45}};
  for (const auto& [m, max_domain] : limits) {
    EXPECT_EQ(wire::max_domain_id(m), max_domain) << wire::describe(m);
    wire::dds::DomainParticipantQos qos;
    wire::apply_port_mapping(m, max_domain, qos);
    const auto& port = qos.wire_protocol().port;
    const int last = wire::participants_per_host(m) - 1;
    EXPECT_LE(port.getUnicastPort(max_domain, last) - port.offsetd1 + port.offsetd3, 65535u) << wire::describe(m);
    // The last id's ports stay below the next domain's first port.
    EXPECT_LT(port.getUnicastPort(max_domain, last) - port.offsetd1 + port.offsetd3,
              port.portBase + port.domainIDGain * static_cast<unsigned>(max_domain + 1));
    try {
      wire::apply_port_mapping(m, max_domain + 1, qos);
      FAIL() << "domain " << max_domain + 1 << " accepted by " << wire::describe(m);
    } catch (const wire::WireError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("domain " + std::to_string(max_domain + 1) + " does not fit"), std::string::npos) << what;
      EXPECT_NE(what.find("0.." + std::to_string(max_domain)), std::string::npos) << what;
    }
  }
  EXPECT_EQ(wire::participants_per_host(wire::PortMapping::kVast), 620);
}

TEST(PortMapping, AParticipantTakesAnIdOnlyTheVastMappingHas) {
  PortsEnv env("vast");
  constexpr int kDomain = 44;
  // The search starts at the hint folded into 2..619: hint 590 is id 592.
  wire::Node agent({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "aircraft 590", .id_search_start = 590});
  const auto port = static_cast<std::uint16_t>(7400 + 1250 * kDomain + 10 + 2 * 592);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  const bool bound = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  EXPECT_FALSE(bound) << "port " << port << " (participant 592 of domain 44, vast mapping) is not the agent's";
  EXPECT_THROW(wire::Node({.domain_id = 46, .qos_profile = clean_profile(), .name = "too high"}), wire::WireError);
}

}  // namespace
}  // namespace atc
