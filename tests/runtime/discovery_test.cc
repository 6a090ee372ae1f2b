// One-host discovery (idl/wire/discovery.h): $ATC_DDS_DISCOVERY resolved by
// the supervisor, the server and client QoS it gives, and a real hub with a
// client whose writer and reader match through it.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "idl/wire/discovery.h"
#include "idl/wire/node.h"
#include "idl/wire/port_mapping.h"
#include "idl/wire/qos_profile.h"

namespace atc {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

std::string clean_profile() { return std::string(ATC_SOURCE_DIR) + "/deploy/qos/clean.xml"; }

/// Sets $ATC_DDS_DISCOVERY for one test and restores it.
class DiscoveryEnv {
 public:
  explicit DiscoveryEnv(const char* value) {
    if (const char* v = std::getenv(wire::kDiscoveryEnvVar)) old_ = v;
    if (value == nullptr) ::unsetenv(wire::kDiscoveryEnvVar);
    else ::setenv(wire::kDiscoveryEnvVar, value, 1);
  }
  ~DiscoveryEnv() {
    if (old_.empty()) ::unsetenv(wire::kDiscoveryEnvVar);
    else ::setenv(wire::kDiscoveryEnvVar, old_.c_str(), 1);
  }

 private:
  std::string old_;
};

TEST(Discovery, UnsetOrSimpleKeepsTheProfilesDiscovery) {
  DiscoveryEnv env(nullptr);
  EXPECT_EQ(wire::choose_discovery(true), "simple");
  wire::dds::DomainParticipantQos qos;
  const auto before = qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  wire::apply_discovery(3, 0, qos);
  EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol, before);
}

/// Sets $ATC_DDS_PORTS for one test and restores it.
class PortsEnv {
 public:
  explicit PortsEnv(const char* value) {
    if (const char* v = std::getenv(wire::kPortMappingEnvVar)) old_ = v;
    ::setenv(wire::kPortMappingEnvVar, value, 1);
  }
  ~PortsEnv() {
    if (old_.empty()) ::unsetenv(wire::kPortMappingEnvVar);
    else ::setenv(wire::kPortMappingEnvVar, old_.c_str(), 1);
  }

 private:
  std::string old_;
};

TEST(Discovery, AutoTakesTheHubOnlyInTheWideMapping) {
  for (const char* unset_or_auto : {static_cast<const char*>(nullptr), "auto"}) {
    // case B's 30 aircraft: an outside tool must still find the run; steady:500:
    // the hub starves there.
    for (const char* simple : {"standard", "vast"}) {
      DiscoveryEnv env(unset_or_auto);
      PortsEnv ports(simple);
      EXPECT_EQ(wire::choose_discovery(true), "simple") << simple;
    }
    for (const char* past : {"wide"}) {
      DiscoveryEnv env(unset_or_auto);
      PortsEnv ports(past);
      const std::string v = wire::choose_discovery(true);
      EXPECT_EQ(v.rfind("hub:", 0), 0u) << past << ": " << v;
      // The supervisor's line tells another process how to join.
      const std::string line = wire::describe_discovery(v);
      EXPECT_NE(line.find("ATC_DDS_DISCOVERY=" + v), std::string::npos) << line;
      EXPECT_NE(line.find(std::string("ATC_DDS_PORTS=") + past), std::string::npos) << line;
    }
    DiscoveryEnv env(unset_or_auto);
    PortsEnv ports("wide");
    EXPECT_EQ(wire::choose_discovery(false), "simple");  // a LAN or secure run
  }
  DiscoveryEnv forced("simple");
  PortsEnv ports("vast");
  EXPECT_EQ(wire::choose_discovery(true), "simple");
}

TEST(Discovery, HubIsRefusedWhereItCannotServeEveryProcess) {
  DiscoveryEnv env("hub");
  EXPECT_EQ(wire::choose_discovery(false), "simple");
  EXPECT_STREQ(std::getenv(wire::kDiscoveryEnvVar), "simple");
}

TEST(Discovery, HubPrefixCarriesThePidAsFastDdsPrefixesDo) {
  DiscoveryEnv env("hub");
  const std::string v = wire::choose_discovery(true);
  ASSERT_EQ(v.rfind("hub:", 0), 0u) << v;
  EXPECT_EQ(std::string(std::getenv(wire::kDiscoveryEnvVar)), v);
  wire::dds::DomainParticipantQos server;
  wire::apply_port_mapping(wire::PortMapping::kStandard, 3, server);
  wire::apply_discovery(3, 0, server);
  const auto& prefix = server.wire_protocol().prefix.value;
  const auto pid = static_cast<unsigned>(::getpid());
  EXPECT_EQ(prefix[4] | (prefix[5] << 8), static_cast<int>(pid & 0xFFFFu));
  EXPECT_EQ(server.wire_protocol().builtin.discovery_config.discoveryProtocol, rtps::DiscoveryProtocol_t::SERVER);
  ASSERT_EQ(server.wire_protocol().builtin.metatrafficUnicastLocatorList.size(), 1u);
  const auto hub_port = server.wire_protocol().port.getUnicastPort(3, 0);
  EXPECT_EQ(server.wire_protocol().builtin.metatrafficUnicastLocatorList.begin()->port, hub_port);

  wire::dds::DomainParticipantQos client;
  wire::apply_port_mapping(wire::PortMapping::kStandard, 3, client);
  wire::apply_discovery(3, -1, client);
  const auto& config = client.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(config.discoveryProtocol, rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(config.m_DiscoveryServers.size(), 1u);
  EXPECT_EQ(config.m_DiscoveryServers.front().guidPrefix, server.wire_protocol().prefix);
  EXPECT_EQ(config.m_DiscoveryServers.front().metatrafficUnicastLocatorList.begin()->port, hub_port);
  // A second choice (a supervisor's child that is itself a supervisor) keeps the hub.
  EXPECT_EQ(wire::choose_discovery(true), v);
}

TEST(Discovery, MalformedValuesAreNamed) {
  for (const char* bad : {"bogus", "hub:", "hub:zz.11"}) {
    DiscoveryEnv env(bad);
    wire::dds::DomainParticipantQos qos;
    try {
      wire::apply_discovery(3, 5, qos);
      FAIL() << bad << " was accepted";
    } catch (const wire::WireError& e) {
      EXPECT_NE(std::string(e.what()).find(wire::kDiscoveryEnvVar), std::string::npos) << e.what();
    }
  }
}

TEST(Discovery, AClientMatchesThroughTheHub) {
  constexpr int kDomain = 93;
  DiscoveryEnv env("hub");
  wire::choose_discovery(true);
  wire::Node hub({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "hub",
                  .participant_id = wire::kSupervisorParticipantId});
  wire::Node client({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "client"});
  wire::Node other({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "other"});
  auto writer = client.writer<msg::SimClock>();
  auto reader = other.reader<msg::SimClock>();
  wire::dds::PublicationMatchedStatus matched;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a test waiting on another process's discovery
    writer.raw()->get_publication_matched_status(matched);
  } while (matched.current_count == 0 && std::chrono::steady_clock::now() < until);
  ASSERT_EQ(matched.current_count, 1) << "two clients of the hub did not match";
  wire::Waiter waiter;
  waiter.attach(reader);
  writer.write(msg::SimClock{});
  std::vector<wire::Received<msg::SimClock>> got;
  while (got.empty() && std::chrono::steady_clock::now() < until + std::chrono::seconds(5)) {
    if (waiter.wait(std::chrono::milliseconds(500))) reader.take(got);
  }
  EXPECT_EQ(got.size(), 1u) << "the sample did not arrive over the hub's match";
}

}  // namespace
}  // namespace atc

namespace atc {
namespace {

/// The one-host profile's participant QoS, as a Node starts from.
wire::dds::DomainParticipantQos one_host_qos() {
  wire::load_qos_profile(clean_profile());
  wire::dds::DomainParticipantQos qos;
  EXPECT_EQ(wire::dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile("atc_participant", qos),
            ReturnCode_t::RETCODE_OK);
  return qos;
}

TEST(Discovery, AnAgentAnnouncesToTheSimulatorAlone) {
  DiscoveryEnv env(nullptr);
  auto qos = one_host_qos();
  const auto& peers = qos.wire_protocol().builtin.initialPeersList;
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(peers.begin()->port, 0u) << "the profile lists 127.0.0.1 without a port: the fixed ids' ports";
  wire::announce_only_to(7, wire::kSimParticipantId, qos);
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(rtps::IPLocator::toIPv4string(*peers.begin()), "127.0.0.1");
  EXPECT_EQ(peers.begin()->port, qos.wire_protocol().port.getUnicastPort(7, wire::kSimParticipantId));
}

TEST(Discovery, AnnounceOnlyToLeavesOtherListsAlone) {
  DiscoveryEnv env(nullptr);
  // A LAN profile's hosts: kept, every one of them.
  auto lan = one_host_qos();
  auto& peers = lan.wire_protocol().builtin.initialPeersList;
  peers.clear();
  rtps::Locator_t host;
  rtps::IPLocator::setIPv4(host, 10, 77, 0, 2);
  peers.push_back(host);
  wire::announce_only_to(7, wire::kSimParticipantId, lan);
  ASSERT_EQ(peers.size(), 1u);
  EXPECT_EQ(rtps::IPLocator::toIPv4string(*peers.begin()), "10.77.0.2");
  EXPECT_EQ(peers.begin()->port, 0u);
  // A hub client has no list: it stays without one.
  auto client = one_host_qos();
  client.wire_protocol().builtin.initialPeersList.clear();
  wire::announce_only_to(7, wire::kSimParticipantId, client);
  EXPECT_TRUE(client.wire_protocol().builtin.initialPeersList.empty());
}

}  // namespace
}  // namespace atc
