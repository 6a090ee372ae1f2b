#include "idl/wire/port_mapping.h"

#include <cstdlib>

#include "idl/wire/qos_profile.h"

namespace atc::wire {
namespace {

constexpr int kPortBase = 7400;

int domain_gain(PortMapping m) {
  switch (m) {
    case PortMapping::kStandard: return 250;
    case PortMapping::kWide: return 500;
    case PortMapping::kVast: return 1250;
  }
  return 250;
}

const char* name(PortMapping m) {
  switch (m) {
    case PortMapping::kStandard: return "standard";
    case PortMapping::kWide: return "wide";
    case PortMapping::kVast: return "vast";
  }
  return "standard";
}

constexpr PortMapping kAll[] = {PortMapping::kStandard, PortMapping::kWide, PortMapping::kVast};

}  // namespace

PortMapping current_port_mapping() {
  const char* env = std::getenv(kPortMappingEnvVar);
  if (env == nullptr || *env == '\0') return PortMapping::kStandard;
  for (PortMapping m : kAll) {
    if (std::string(env) == name(m)) return m;
  }
  throw WireError(std::string(kPortMappingEnvVar) + "=" + env + ": expected standard, wide or vast");
}

PortMapping choose_port_mapping(int participants) {
  const char* env = std::getenv(kPortMappingEnvVar);
  PortMapping m = PortMapping::kVast;
  for (PortMapping candidate : kAll) {
    if (participants <= participants_per_host(candidate)) {
      m = candidate;
      break;
    }
  }
  if (env != nullptr && *env != '\0') {
    m = current_port_mapping();
    if (participants > participants_per_host(m)) {
      throw WireError(std::string(kPortMappingEnvVar) + "=" + env + " fits " + std::to_string(participants_per_host(m)) +
                      " participants on a host, the run needs " + std::to_string(participants) +
                      ": unset it (a mapping that fits is then chosen) or name a larger one (wide, vast)");
    }
  }
  ::setenv(kPortMappingEnvVar, name(m), 1);
  return m;
}

int participants_per_host(PortMapping m) {
  // Unicast user traffic of participant i is at 11 + 2 i, inside the gain.
  return (domain_gain(m) - 11 - 1) / 2 + 1;
}

int max_domain_id(PortMapping m) {
  // Domain d uses ports 7400 + gain d .. 7400 + gain (d + 1) - 1.
  return (65536 - kPortBase) / domain_gain(m) - 1;
}

std::string describe(PortMapping m) {
  const std::string what = m == PortMapping::kStandard ? "RTPS standard" : name(m);
  return what + " (UDP 7400 + " + std::to_string(domain_gain(m)) + " x domain, up to " +
         std::to_string(participants_per_host(m)) + " participants a host)";
}

void apply_port_mapping(PortMapping m, int domain_id, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (domain_id < 0 || domain_id > max_domain_id(m)) {
    throw WireError("domain " + std::to_string(domain_id) + " does not fit the " + describe(m) +
                    " port mapping: its domain ids are 0.." + std::to_string(max_domain_id(m)) +
                    "; choose a --domain in that range");
  }
  auto& port = qos.wire_protocol().port;
  port.portBase = kPortBase;
  port.domainIDGain = static_cast<std::uint16_t>(domain_gain(m));
  port.participantIDGain = 2;
  port.offsetd0 = 0;
  port.offsetd1 = 10;
  port.offsetd2 = 1;
  port.offsetd3 = 11;
}

}  // namespace atc::wire
