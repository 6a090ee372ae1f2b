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
/// Which one a run takes ("auto", the default): the hub in the wide port
/// mapping (121-245 participants on this host, port_mapping.h: steady:200),
/// simple discovery below it and in the vast mapping (steady:500). Why,
/// measured (atc_runtime_bench --discovery hub,simple):
///  - up to 100 agents the hub is no faster (equal within the noise, at 10
///    up to 1.7x slower in some runs), and simple discovery lets a process
///    outside the run (atc_observer, atc_view attaching, a third-party DDS
///    tool with its defaults) find it: the tests and tools that do so run
///    case B's 30 aircraft on the standard ports;
///  - at 200 the hub takes less CPU (2026-12-21, AMD EPYC Zen 5, with the
///    sweep writer's piggybacked heartbeats off and agents announcing to
///    the simulator alone: 20.5 vs 31.3 s for the run, 15 vs 38 context
///    switches per advisory, equal step time);
///  - at 500 the hub starves on 2 cores: in three runs the agents dropped
///    the supervisor's lease, left for want of a first sweep and were
///    replaced hundreds of times, and the run did not finish; simple
///    discovery finished with step p50 0.96 s and one forced hold (fixed
///    since: the step outlasts the first-sweep timeout);
///  - a run past the standard ports is on ports a tool with default settings
///    does not use, so the hub costs no such visitor there.
/// A process that is not the supervisor's child joins a hub run as one more
/// client with the value the supervisor prints ("DDS discovery: hub ...
/// ATC_DDS_DISCOVERY=hub:PREFIX ATC_DDS_PORTS=wide"). ATC_DDS_DISCOVERY=simple
/// or =hub in the supervisor's environment forces one; the hub needs every
/// process on this host and no DDS-Security (else simple). Its children
/// inherit the resolved value, as $ATC_DDS_PORTS.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace atc::wire {

/// Unset or "auto": chosen by the supervisor as above. "simple": the
/// profile's discovery. "hub": asked of the supervisor. "hub:PREFIX": the
/// supervisor's discovery server, PREFIX its
/// GUID prefix (12 hex bytes joined by dots), at the unicast metatraffic
/// port of participant 0.
inline constexpr const char* kDiscoveryEnvVar = "ATC_DDS_DISCOVERY";

/// For the supervisor, after choose_port_mapping(): resolves
/// $ATC_DDS_DISCOVERY ("auto" first becomes hub or simple by the port
/// mapping). "hub", when `hub_possible`
/// (every process on this host, no DDS-Security), becomes "hub:PREFIX" with
/// a prefix whose bytes 4-5 hold this process's pid as Fast DDS's own
/// prefixes do (written_by(), node.h, checks them); without `hub_possible`
/// it becomes "simple". Sets the result for this process and the ones it
/// starts and returns it. Throws WireError naming a malformed value.
std::string choose_discovery(bool hub_possible);

/// "hub (... another process joins with ATC_DDS_DISCOVERY=hub:PREFIX
/// ATC_DDS_PORTS=wide)" or "simple (...)" for a value of $ATC_DDS_DISCOVERY.
std::string describe_discovery(const std::string& value);

/// Applies $ATC_DDS_DISCOVERY to a participant's QoS whose port parameters
/// and profile are set: participant `participant_id` 0 becomes the server,
/// any other a client. Throws WireError naming a malformed value.
void apply_discovery(int domain_id, int participant_id, eprosima::fastdds::dds::DomainParticipantQos& qos);

/// Simple discovery on one host: makes this participant announce itself to
/// participant `peer_id`'s metatraffic port alone, not to every fixed id of
/// the profile (supervisor and simulator). An agent needs the simulator
/// only: no endpoint of the supervisor matches an agent's, and Fast DDS 2.9
/// has every peer resend its DATA(p) to every participant it knows each time
/// one arrives (above), so an agent the supervisor knew cost every agent in
/// the air one more datagram per arrival. Changes only the one-host form of
/// the profile's list (127.0.0.1 without a port); the hub, a LAN profile or
/// a list with ports is left as it is. Call after apply_discovery().
void announce_only_to(int domain_id, int peer_id, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace atc::wire
