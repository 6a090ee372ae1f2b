#pragma once
/// @file
/// The runtime's topics: name, IDL type and the QoS profile names of their
/// writers and readers (deploy/qos/*.xml). One traits struct per type.

#include "atc_msg/agent_rosterPubSubTypes.h"
#include "atc_msg/aircraft_lifecyclePubSubTypes.h"
#include "atc_msg/aircraft_statePubSubTypes.h"
#include "atc_msg/radar_sweepPubSubTypes.h"
#include "atc_msg/separation_eventPubSubTypes.h"
#include "atc_msg/sim_clockPubSubTypes.h"
#include "atc_msg/speed_advisoryPubSubTypes.h"
#include "atc_msg/host_announcePubSubTypes.h"
#include "atc_msg/launch_requestPubSubTypes.h"
#include "atc_msg/launch_statusPubSubTypes.h"

namespace atc::wire {

template <typename Msg>
struct TopicTraits;

#define ATC_TOPIC(Msg, topic_name, profile)                              \
  template <>                                                            \
  struct TopicTraits<msg::Msg> {                                         \
    using PubSubType = msg::Msg##PubSubType;                             \
    static constexpr const char* kName = topic_name;                     \
    static constexpr const char* kWriterProfile = profile "_writer";     \
    static constexpr const char* kReaderProfile = profile "_reader";     \
  };

ATC_TOPIC(AircraftState, "atc/aircraft_state", "aircraft_state")
ATC_TOPIC(RadarSweep, "atc/radar_sweep", "radar_sweep")
ATC_TOPIC(SimClock, "atc/sim_clock", "sim_clock")
ATC_TOPIC(SpeedAdvisory, "atc/speed_advisory", "speed_advisory")
ATC_TOPIC(SeparationEvent, "atc/separation_event", "separation_event")
ATC_TOPIC(AircraftLifecycle, "atc/aircraft_lifecycle", "aircraft_lifecycle")
ATC_TOPIC(AgentRoster, "atc/agent_roster", "agent_roster")
ATC_TOPIC(HostAnnounce, "atc/host_announce", "host_announce")
ATC_TOPIC(LaunchRequest, "atc/launch_request", "launch_request")
ATC_TOPIC(LaunchStatus, "atc/launch_status", "launch_status")
#undef ATC_TOPIC

}  // namespace atc::wire
