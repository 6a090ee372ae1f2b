#pragma once
/// @file
/// How one host's participants find each other. "simple" (the profile's
/// own, RTPS simple discovery): every process announces itself to the
/// supervisor's and airspace_sim's ports. Its cost grows as N^2 in a run
/// with agents coming and going: Fast DDS 2.9 resends a participant's
/// DATA(p) to every known peer each time it discovers a new one
/// (StatelessWriter::matched_reader_add marks its history unsent), so every
/// arriving agent wakes every agent in the air twice (supervisor and sim).
/// "hub": the supervisor's participant is a Fast DDS discovery server on
/// its own loopback port, the supervisor's children are its clients. The
/// server's writers are stateful and it relays a participant's discovery
/// data to the participants whose endpoints match (discovery server v2), so
/// an arrival does not wake every agent. Clients ping it every 50 ms until
/// it answers (450 ms, Fast DDS's default, doubled the agents' start CPU at
/// 200 agents: the clients keep announcing until then).
/// Measured (atc_runtime_bench --steady-only --discovery simple,hub; 2
/// vCPUs, noisy): with 200 agents the hub cuts step p50 by ~30%, the agents'
/// CPU per advisory by ~35-50% and the sim's by ~30%; at 10-50 agents it is
/// equal or up to 1.7x slower (noise of the same size). A participant that is not the hub's client (atc_observer, atc_rogue, a
/// third-party DDS tool with its defaults) no longer finds the run. So it is
/// asked for, not the default: ATC_DDS_DISCOVERY=hub in the supervisor's
/// environment, for a run whose processes all start on this host without
/// DDS-Security; its children inherit the resolved value, as $ATC_DDS_PORTS
/// (port_mapping.h).

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace atc::wire {

/// Unset or "simple": the profile's discovery. "hub": asked of the
/// supervisor. "hub:PREFIX": the supervisor's discovery server, PREFIX its
/// GUID prefix (12 hex bytes joined by dots), at the unicast metatraffic
/// port of participant 0.
inline constexpr const char* kDiscoveryEnvVar = "ATC_DDS_DISCOVERY";

/// For the supervisor: resolves $ATC_DDS_DISCOVERY. "hub", when `hub_possible`
/// (every process on this host, no DDS-Security), becomes "hub:PREFIX" with
/// a prefix whose bytes 4-5 hold this process's pid as Fast DDS's own
/// prefixes do (written_by(), node.h, checks them); without `hub_possible`
/// it becomes "simple". Sets the result for this process and the ones it
/// starts and returns it. Throws WireError naming a malformed value.
std::string choose_discovery(bool hub_possible);

/// "hub (the supervisor's participant is the discovery server, 127.0.0.1)"
/// or "simple (...)" for a value of $ATC_DDS_DISCOVERY.
std::string describe_discovery(const std::string& value);

/// Applies $ATC_DDS_DISCOVERY to a participant's QoS whose port parameters
/// and profile are set: participant `participant_id` 0 becomes the server,
/// any other a client. Throws WireError naming a malformed value.
void apply_discovery(int domain_id, int participant_id, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace atc::wire
