// What a long-lived participant keeps of the short-lived ones it has seen
// (the hour-long soak's growth): PeerLog remembers a bounded number of
// dropped peers.
#include <gtest/gtest.h>

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

#include <chrono>
#include <string>
#include <vector>

#include "idl/wire/peer_log.h"

namespace atc::wire {
namespace {

using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

/// Tells `log` of a discovery event of participant `name` whose GUID carries
/// pid `pid` (the event holds a reference to the proxy data, so both live here).
void tell(PeerLog& log, const std::string& name, std::uint16_t pid, ParticipantDiscoveryInfo::DISCOVERY_STATUS status) {
  eprosima::fastrtps::rtps::ParticipantProxyData data{eprosima::fastrtps::rtps::RTPSParticipantAllocationAttributes{}};
  data.m_participantName = name;
  data.m_guid.guidPrefix.value[4] = static_cast<eprosima::fastrtps::rtps::octet>(pid & 0xff);
  data.m_guid.guidPrefix.value[5] = static_cast<eprosima::fastrtps::rtps::octet>(pid >> 8);
  ParticipantDiscoveryInfo info(data);
  info.status = status;
  log.on_participant_discovery(nullptr, std::move(info));
}

TEST(PeerLog, APeerDroppedAndDiscoveredAgainIsFoundAgain) {
  std::vector<std::string> again;
  PeerLog log([&](PeerEvent e, const std::string& peer) {
    if (e == PeerEvent::kFoundAgain) again.push_back(peer);
  });
  tell(log, "aircraft_agent_3", 77, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  tell(log, "aircraft_agent_3", 77, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  tell(log, "aircraft_agent_3", 77, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  tell(log, "aircraft_agent_4", 78, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.dropped(), 1);
  EXPECT_EQ(log.found_again(), 1);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0], "aircraft_agent_3 (pid 77)");
}

TEST(PeerLog, TellsHowFarDiscoveryGotWithThePeersOfAName) {
  // What an agent that heard no sweep says of the simulator.
  PeerLog log({});
  EXPECT_EQ(log.state_of("airspace_sim"), PeerState::kNotDiscovered);
  tell(log, "aircraft_agent_1", 41, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.state_of("airspace_sim"), PeerState::kNotDiscovered);
  tell(log, "airspace_sim", 42, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.state_of("airspace_sim"), PeerState::kDiscovered);
  eprosima::fastrtps::rtps::ParticipantAuthenticationInfo auth;
  auth.guid.guidPrefix.value[4] = 42;
  auth.status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT;
  log.onParticipantAuthentication(nullptr, std::move(auth));
  EXPECT_EQ(log.state_of("airspace_sim"), PeerState::kAuthenticated);
  EXPECT_STREQ(describe(log.state_of("airspace_sim")), "authenticated");
  tell(log, "airspace_sim", 42, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  EXPECT_EQ(log.state_of("airspace_sim"), PeerState::kNotDiscovered);
  // A new one, discovered again: not authenticated until it says so.
  tell(log, "airspace_sim", 42, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.state_of("airspace_sim"), PeerState::kDiscovered);
}

TEST(PeerLog, OnlyTheLastThousandDropsAreRemembered) {
  PeerLog log({});
  // 1500 agents come and go, as in a few minutes of a soak.
  for (int i = 0; i < 1500; ++i) {
    tell(log, "aircraft_agent_" + std::to_string(i), static_cast<std::uint16_t>(i),
         ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  }
  EXPECT_EQ(log.dropped(), 1500);
  // The first ones are forgotten: coming back is not "found again".
  tell(log, "aircraft_agent_0", 0, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.found_again(), 0);
  // The last 1024 are still known.
  tell(log, "aircraft_agent_1499", 1499, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  tell(log, "aircraft_agent_476", 476, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.found_again(), 2);
  tell(log, "aircraft_agent_475", 475, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.found_again(), 2);
}

TEST(PeerLog, APeerThatDropsAgainIsRememberedFromItsLastDrop) {
  PeerLog log({});
  tell(log, "supervisor", 5, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  tell(log, "supervisor", 5, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  tell(log, "supervisor", 5, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  // Its first drop leaves the window; its second does not.
  for (int i = 0; i < 1023; ++i) {
    tell(log, "agent_" + std::to_string(i), static_cast<std::uint16_t>(i),
         ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  }
  tell(log, "supervisor", 5, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(log.found_again(), 2);
}

TEST(PeerLog, OnlyANewPeerWaitsForTheAnswerDelay) {
  using Clock = std::chrono::steady_clock;
  const std::chrono::microseconds delay{20000};
  PeerLog log({}, delay);
  const auto t0 = Clock::now();
  tell(log, "aircraft_agent_5", 79, ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  EXPECT_GE(Clock::now() - t0, delay);  // Fast DDS answers the new peer only after this returns
  // A drop, or an update of a known peer, is not held (lease checks and
  // discovery of everyone else run on the same threads).
  const auto t1 = Clock::now();
  for (int i = 0; i < 10; ++i) {
    tell(log, "aircraft_agent_5", 79, ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT);
    tell(log, "aircraft_agent_5", 79, ParticipantDiscoveryInfo::DROPPED_PARTICIPANT);
  }
  EXPECT_LT(Clock::now() - t1, 10 * delay);
}

TEST(PeerLog, AFloodOfNewPeersIsNotHeldWithoutBound) {
  // 200 participants announced at once (as a forged flood would): the
  // holds stop at the burst, the rest are answered at once.
  using Clock = std::chrono::steady_clock;
  const std::chrono::microseconds delay{2000};
  PeerLog log({}, delay);
  const auto t0 = Clock::now();
  for (int i = 0; i < 200; ++i) {
    tell(log, "rogue_" + std::to_string(i), static_cast<std::uint16_t>(i), ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT);
  }
  const long burst = PeerLog::kHoldBurst / delay;  // 50
  EXPECT_GE(log.answers_held(), burst);
  // The refill over the flood's own duration adds a few holds at most.
  const double refilled = PeerLog::kHoldShare * std::chrono::duration<double, std::micro>(Clock::now() - t0) / delay;
  EXPECT_LE(log.answers_held(), burst + static_cast<long>(refilled) + 1);
  EXPECT_LT(log.answers_held(), 200);
}

}  // namespace
}  // namespace atc::wire
