// A radar sweep larger than one UDP datagram (64 KB) still travels: with
// 1000 aircraft a sweep is about 110 KB and Fast DDS must fragment it on the
// writer's synchronous path. Two real participants of this process on the
// one-host profile (UDP on 127.0.0.1), on their own domain.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "idl/wire/node.h"
#include "../idl/sweeps.h"

namespace atc {
namespace {

TEST(RadarSweep, OfAThousandAircraftArrivesWhole) {
  constexpr int kDomain = 110;
  // Through the UDP transport, as between processes: Fast DDS would hand the
  // sample over in memory between two participants of one process.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  const std::string qos = std::string(ATC_SOURCE_DIR) + "/deploy/qos/clean.xml";
  wire::Node sim({.domain_id = kDomain, .qos_profile = qos, .name = "sim", .participant_id = wire::kSimParticipantId});
  wire::Node agent({.domain_id = kDomain, .qos_profile = qos, .name = "agent", .participant_id = wire::kSupervisorParticipantId});
  auto writer = sim.writer<msg::RadarSweep>();
  auto reader = agent.reader<msg::RadarSweep>();
  const msg::RadarSweep sweep = testing::sweep_of(1000, 3, 12);
  writer.write(sweep);  // transient-local: delivered when the reader matches
  wire::Waiter waiter;
  waiter.attach(reader);
  std::vector<wire::Received<msg::RadarSweep>> got;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (got.empty() && std::chrono::steady_clock::now() < until) {
    waiter.wait(std::chrono::milliseconds(100));
    reader.take(got);
  }
  ASSERT_EQ(got.size(), 1u) << "no sweep within 10 s";
  EXPECT_EQ(got[0].data, sweep);
}

}  // namespace
}  // namespace atc
