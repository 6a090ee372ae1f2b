#pragma once
/// @file
/// The runtime's topics: name, IDL type and the QoS profile names of their
/// writers and readers (deploy/qos/*.xml). One traits struct per type.

#include "atc_msg/agent_rosterPubSubTypes.h"
#include "atc_msg/aircraft_lifecyclePubSubTypes.h"
#include "atc_msg/aircraft_statePubSubTypes.h"
#include "atc_msg/separation_eventPubSubTypes.h"
#include "atc_msg/sim_clockPubSubTypes.h"
#include "atc_msg/speed_advisoryPubSubTypes.h"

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
ATC_TOPIC(SimClock, "atc/sim_clock", "sim_clock")
ATC_TOPIC(SpeedAdvisory, "atc/speed_advisory", "speed_advisory")
ATC_TOPIC(SeparationEvent, "atc/separation_event", "separation_event")
ATC_TOPIC(AircraftLifecycle, "atc/aircraft_lifecycle", "aircraft_lifecycle")
ATC_TOPIC(AgentRoster, "atc/agent_roster", "agent_roster")
#undef ATC_TOPIC

}  // namespace atc::wire
