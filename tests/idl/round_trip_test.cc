// Every IDL type survives CDR serialization and deserialization through its
// generated TopicDataType, and keyed types compute distinct keys per aircraft.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "atc_msg/aircraft_lifecyclePubSubTypes.h"
#include "atc_msg/aircraft_statePubSubTypes.h"
#include "atc_msg/radar_sweepPubSubTypes.h"
#include "atc_msg/separation_eventPubSubTypes.h"
#include "atc_msg/sim_clockPubSubTypes.h"
#include "atc_msg/speed_advisoryPubSubTypes.h"
#include "sweeps.h"

namespace {

template <typename PubSubType, typename T>
T round_trip(const T& in) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&in))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&in), &payload));
  T out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

TEST(IdlRoundTrip, AircraftState) {
  atc::msg::AircraftState s;
  s.aircraft_id(17);
  s.run_id(0xFEEDFACECAFEULL);
  s.step(123);
  s.t_s(1476.0);
  s.route_index(2);
  s.along_track_m(123456.789);
  s.x_m(-1.5e5);
  s.y_m(2.5e4);
  s.lat_deg(41.0144);
  s.lon_deg(-93.79429);
  s.heading_deg(180.0);
  s.tas_mps(211.25);
  s.cas_mps(140.0);
  s.accel_mps2(-0.5);
  EXPECT_EQ(round_trip<atc::msg::AircraftStatePubSubType>(s), s);
}

// More reports than the 100 elements fastddsgen assumes for an unbounded
// sequence's maximum size: the payload is sized from the sample itself.
TEST(IdlRoundTrip, RadarSweepOfThreeHundredAircraft) {
  const atc::msg::RadarSweep sweep = atc::testing::sweep_of(300, 5, 77);
  EXPECT_GT(atc::msg::RadarSweepPubSubType().getSerializedSizeProvider(const_cast<atc::msg::RadarSweep*>(&sweep))(),
            atc::msg::RadarSweepPubSubType().m_typeSize);
  EXPECT_EQ(round_trip<atc::msg::RadarSweepPubSubType>(sweep), sweep);
}

TEST(IdlRoundTrip, SpeedAdvisory) {
  atc::msg::SpeedAdvisory a;
  a.aircraft_id(3);
  a.run_id(9);
  a.step(44);
  a.action(atc::msg::SpeedAction::SPEED_UP);
  a.share_slow_down(0.2f);
  a.share_hold(0.2f);
  a.share_speed_up(0.6f);
  a.agent_pid(4242);
  a.agent_incarnation(1);
  a.decide_us(87.5f);
  EXPECT_EQ(round_trip<atc::msg::SpeedAdvisoryPubSubType>(a), a);
}

TEST(IdlRoundTrip, SimClockWithActiveList) {
  atc::msg::SimClock c;
  c.run_id(1);
  c.step(7);
  c.t_s(84.0);
  c.phase(atc::msg::RunPhase::RUN_STEP);
  c.deadline_s(1.2);
  c.active_ids({0, 1, 2, 5, 8, 13});
  EXPECT_EQ(round_trip<atc::msg::SimClockPubSubType>(c), c);
}

TEST(IdlRoundTrip, SeparationEventAndLifecycle) {
  atc::msg::SeparationEvent e;
  e.run_id(2);
  e.step(10);
  e.t_s(121.0);
  e.aircraft_a(1);
  e.aircraft_b(4);
  e.dist_m(5500.0);
  e.x_a_m(1.0);
  e.y_a_m(2.0);
  e.x_b_m(3.0);
  e.y_b_m(4.0);
  e.lat_a_deg(41.0);
  e.lon_a_deg(-94.0);
  e.lat_b_deg(41.01);
  e.lon_b_deg(-94.01);
  EXPECT_EQ(round_trip<atc::msg::SeparationEventPubSubType>(e), e);

  atc::msg::AircraftLifecycle l;
  l.aircraft_id(4);
  l.run_id(2);
  l.event(atc::msg::LifecycleEvent::LOST_SEPARATION);
  l.step(10);
  l.t_s(121.0);
  l.route_index(1);
  l.speed_changes(3);
  EXPECT_EQ(round_trip<atc::msg::AircraftLifecyclePubSubType>(l), l);
}

TEST(IdlKeys, KeyedTypesGiveOneInstancePerAircraft) {
  atc::msg::AircraftStatePubSubType type;
  ASSERT_TRUE(type.m_isGetKeyDefined);
  atc::msg::AircraftState a, b, a_later;
  a.aircraft_id(1);
  b.aircraft_id(2);
  a_later.aircraft_id(1);
  a_later.step(99);
  eprosima::fastrtps::rtps::InstanceHandle_t ha, hb, ha2;
  type.getKey(&a, &ha);
  type.getKey(&b, &hb);
  type.getKey(&a_later, &ha2);
  EXPECT_NE(ha, hb);
  EXPECT_EQ(ha, ha2);
}

}  // namespace
