#pragma once
/// @file
/// The UDP ports of a DDS domain. By default the RTPS standard mapping
/// (port base 7400, domain gain 250, participant gain 2, offsets d0=0,
/// d1=10, d2=1, d3=11), which any DDS implementation uses out of the box, so
/// a third-party tool on domain D hears the run without port settings
/// (deploy/qos/README.md). It fits 120 participants per host and domain. A
/// run with more on one host takes a larger domain gain: "wide" (500: 245
/// participants, domains 0..115; steady:200) or "vast" (1250: 620
/// participants, domains 0..45; steady:500). The supervisor or launcher
/// chooses it for the processes it starts (through $ATC_DDS_PORTS, which the
/// children inherit) and states it in its run summary.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace atc::wire {

enum class PortMapping { kStandard, kWide, kVast };

/// "standard", "wide" or "vast"; unset means standard.
inline constexpr const char* kPortMappingEnvVar = "ATC_DDS_PORTS";

/// The mapping $ATC_DDS_PORTS names. Throws WireError on another value.
PortMapping current_port_mapping();

/// The mapping for `participants` on one host at once: the smallest that
/// fits them (the vast one if none does: ids are then reused as processes
/// end), unless $ATC_DDS_PORTS names one. Sets $ATC_DDS_PORTS to it, for
/// this process and the ones it starts. Throws WireError if the named one is
/// too small for them.
PortMapping choose_port_mapping(int participants);

/// Participant ids 0..N-1 have their ports inside their domain's range.
int participants_per_host(PortMapping m);

/// The highest domain id whose ports stay below 65536 (231, 115, 45).
int max_domain_id(PortMapping m);

/// "RTPS standard (UDP 7400 + 250 x domain, up to 120 participants a host)".
std::string describe(PortMapping m);

/// Sets the participant's port parameters to `m`. Throws WireError if
/// `domain_id` is outside 0..max_domain_id(m) (Fast DDS would end the
/// process on a port above 65535).
void apply_port_mapping(PortMapping m, int domain_id, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace atc::wire
