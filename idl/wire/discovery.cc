#include "idl/wire/discovery.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>

#include "idl/wire/port_mapping.h"
#include "idl/wire/qos_profile.h"

namespace atc::wire {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

constexpr const char* kHubPrefix = "hub:";

/// The PREFIX of "hub:PREFIX"; "" for simple discovery.
std::string hub_value() {
  const char* env = std::getenv(kDiscoveryEnvVar);
  const std::string v = env == nullptr ? "" : env;
  if (v.empty() || v == "simple" || v == "auto") return "";
  if (v.rfind(kHubPrefix, 0) != 0 || v.size() == std::char_traits<char>::length(kHubPrefix)) {
    throw WireError(std::string(kDiscoveryEnvVar) + "=" + v +
                    ": expected auto, simple, or hub for the supervisor (which passes hub:PREFIX to its children)");
  }
  return v.substr(std::char_traits<char>::length(kHubPrefix));
}

rtps::GuidPrefix_t parse_prefix(const std::string& text) {
  rtps::GuidPrefix_t p;
  std::istringstream in(text);
  if (!(in >> p) || p == rtps::GuidPrefix_t::unknown()) {
    throw WireError(std::string(kDiscoveryEnvVar) + "=hub:" + text + ": the prefix must be 12 hex bytes joined by dots");
  }
  return p;
}

}  // namespace

std::string choose_discovery(bool hub_possible) {
  const char* env = std::getenv(kDiscoveryEnvVar);
  std::string asked = env == nullptr ? "" : env;
  if (asked.empty() || asked == "auto") {
    // The hub where the run is past the standard ports anyway (a tool with
    // default settings could not join it either) but not in the vast
    // mapping's ~500 processes, where it starves (discovery.h).
    asked = current_port_mapping() == PortMapping::kWide ? "hub" : "simple";
    ::setenv(kDiscoveryEnvVar, asked.c_str(), 1);
  }
  if (asked != "hub") {
    hub_value();  // checks it; an inherited hub:PREFIX is kept
    return asked;
  }
  if (!hub_possible) {
    ::setenv(kDiscoveryEnvVar, "simple", 1);
    return "simple";
  }
  // 'A' 'T' 'C' 'H', pid (bytes 4-5, as Fast DDS writes it), random, participant 0.
  const auto pid = static_cast<unsigned>(::getpid());
  std::random_device rd;
  const unsigned r = rd();
  char text[64];
  std::snprintf(text, sizeof text, "%s41.54.43.48.%02x.%02x.%02x.%02x.00.00.00.00", kHubPrefix, pid & 0xFFu,
                (pid >> 8) & 0xFFu, r & 0xFFu, (r >> 8) & 0xFFu);
  ::setenv(kDiscoveryEnvVar, text, 1);
  return text;
}

std::string describe_discovery(const std::string& value) {
  const char* ports = std::getenv(kPortMappingEnvVar);
  return value.rfind(kHubPrefix, 0) == 0
             ? "hub (the supervisor's participant is the discovery server on 127.0.0.1; another process joins with " +
                   std::string(kDiscoveryEnvVar) + "=" + value +
                   (ports != nullptr && *ports != '\0' ? std::string(" ") + kPortMappingEnvVar + "=" + ports : "") + ")"
             : "simple (the QoS profile's own)";
}

void apply_discovery(int domain_id, int participant_id, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const std::string prefix_text = hub_value();
  if (prefix_text.empty()) return;
  const rtps::GuidPrefix_t prefix = parse_prefix(prefix_text);
  auto& wire = qos.wire_protocol();
  rtps::Locator_t hub;
  rtps::IPLocator::setIPv4(hub, 127, 0, 0, 1);
  hub.port = wire.port.getUnicastPort(static_cast<std::uint32_t>(domain_id), 0);
  auto& config = wire.builtin.discovery_config;
  if (participant_id == 0) {
    config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
    wire.prefix = prefix;
    wire.builtin.metatrafficUnicastLocatorList.clear();
    wire.builtin.metatrafficUnicastLocatorList.push_back(hub);
  } else {
    config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    server.guidPrefix = prefix;
    server.metatrafficUnicastLocatorList.push_back(hub);
    config.m_DiscoveryServers.clear();
    config.m_DiscoveryServers.push_back(server);
    // A client pings the hub until it answers; 450 ms by default, a tenth
    // of that here: the hub is on this host, an agent is waited for.
    config.discoveryServer_client_syncperiod = eprosima::fastrtps::Duration_t(0, 50 * 1000000);
  }
  wire.builtin.initialPeersList.clear();
}

void announce_only_to(int domain_id, int peer_id, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& wire = qos.wire_protocol();
  auto& peers = wire.builtin.initialPeersList;
  if (peers.empty()) return;  // the hub's clients: the server is their only peer already
  for (const rtps::Locator_t& l : peers) {
    const bool one_host = l.kind == LOCATOR_KIND_UDPv4 && l.port == 0 && rtps::IPLocator::isLocal(l);
    if (!one_host) return;
  }
  rtps::Locator_t peer;
  rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  peer.port = wire.port.getUnicastPort(static_cast<std::uint32_t>(domain_id), static_cast<std::uint32_t>(peer_id));
  peers.clear();
  peers.push_back(peer);
}

}  // namespace atc::wire
