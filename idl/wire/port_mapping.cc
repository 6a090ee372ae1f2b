#include "idl/wire/port_mapping.h"

#include <cstdlib>

#include "idl/wire/qos_profile.h"

namespace atc::wire {
namespace {

int domain_gain(PortMapping m) { return m == PortMapping::kStandard ? 250 : 500; }

const char* name(PortMapping m) { return m == PortMapping::kStandard ? "standard" : "wide"; }

}  // namespace

PortMapping current_port_mapping() {
  const char* env = std::getenv(kPortMappingEnvVar);
  if (env == nullptr || *env == '\0' || std::string(env) == "standard") return PortMapping::kStandard;
  if (std::string(env) == "wide") return PortMapping::kWide;
  throw WireError(std::string(kPortMappingEnvVar) + "=" + env + ": expected standard or wide");
}

PortMapping choose_port_mapping(int participants) {
  const char* env = std::getenv(kPortMappingEnvVar);
  PortMapping m = participants <= participants_per_host(PortMapping::kStandard) ? PortMapping::kStandard
                                                                                : PortMapping::kWide;
  if (env != nullptr && *env != '\0') {
    m = current_port_mapping();
    if (participants > participants_per_host(m)) {
      throw WireError(std::string(kPortMappingEnvVar) + "=" + env + " fits " + std::to_string(participants_per_host(m)) +
                      " participants on a host, the run needs " + std::to_string(participants) +
                      ": unset it (the wide mapping is then chosen) or set it to wide");
    }
  }
  ::setenv(kPortMappingEnvVar, name(m), 1);
  return m;
}

int participants_per_host(PortMapping m) {
  // Unicast user traffic of participant i is at 11 + 2 i, inside the gain.
  return (domain_gain(m) - 11 - 1) / 2 + 1;
}

std::string describe(PortMapping m) {
  return std::string(m == PortMapping::kStandard ? "RTPS standard" : "wide") + " (UDP 7400 + " +
         std::to_string(domain_gain(m)) + " x domain, up to " + std::to_string(participants_per_host(m)) +
         " participants a host)";
}

void apply_port_mapping(PortMapping m, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& port = qos.wire_protocol().port;
  port.portBase = 7400;
  port.domainIDGain = static_cast<std::uint16_t>(domain_gain(m));
  port.participantIDGain = 2;
  port.offsetd0 = 0;
  port.offsetd1 = 10;
  port.offsetd2 = 1;
  port.offsetd3 = 11;
}

}  // namespace atc::wire
