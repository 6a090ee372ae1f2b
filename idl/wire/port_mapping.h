#pragma once
/// @file
/// The UDP ports of a DDS domain. By default the RTPS standard mapping
/// (port base 7400, domain gain 250, participant gain 2, offsets d0=0,
/// d1=10, d2=1, d3=11), which any DDS implementation uses out of the box, so
/// a third-party tool on domain D hears the run without port settings
/// (deploy/qos/README.md). It fits 120 participants per host and domain; a
/// run with more on one host (steady:200) takes the wide mapping (domain
/// gain 500, 245 participants), chosen by the supervisor or launcher for
/// the processes it starts (through $ATC_DDS_PORTS, which the children
/// inherit) and stated in its run summary.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace atc::wire {

enum class PortMapping { kStandard, kWide };

/// "standard" or "wide"; unset means standard.
inline constexpr const char* kPortMappingEnvVar = "ATC_DDS_PORTS";

/// The mapping $ATC_DDS_PORTS names. Throws WireError on another value.
PortMapping current_port_mapping();

/// The mapping for `participants` on one host at once: the standard one
/// when they fit, else the wide one, unless $ATC_DDS_PORTS names one. Sets
/// $ATC_DDS_PORTS to it, for this process and the ones it starts. Throws
/// WireError if $ATC_DDS_PORTS=standard is too small for them.
PortMapping choose_port_mapping(int participants);

/// Participant ids 0..N-1 have their ports inside their domain's range.
int participants_per_host(PortMapping m);

/// "RTPS standard (7400 + 250 x domain, up to 120 participants a host)".
std::string describe(PortMapping m);

/// Sets the participant's port parameters to `m`.
void apply_port_mapping(PortMapping m, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace atc::wire
