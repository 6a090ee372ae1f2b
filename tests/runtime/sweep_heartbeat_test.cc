// The radar-sweep writer's heartbeat period (idl/wire/lockstep.h): short in
// small lockstep runs, where a late agent waits for it, and growing with
// the aircraft so that heartbeats a step stay near one per reader.
#include <gtest/gtest.h>

#include "idl/wire/lockstep.h"

namespace atc::wire {
namespace {

TEST(SweepHeartbeat, TenMillisecondsUpToFiftyAircraft) {
  for (int n : {1, 10, 30, 50}) EXPECT_DOUBLE_EQ(sweep_heartbeat_period_s(n), 0.010) << n << " aircraft";
}

TEST(SweepHeartbeat, GrowsWithTheAircraftToTheProfilesHundredMilliseconds) {
  EXPECT_NEAR(sweep_heartbeat_period_s(100), 0.040, 1e-12);
  for (int n : {200, 300, 500, 10000}) EXPECT_DOUBLE_EQ(sweep_heartbeat_period_s(n), 0.100) << n << " aircraft";
  double last = 0.0;
  for (int n = 0; n <= 400; n += 10) {
    EXPECT_GE(sweep_heartbeat_period_s(n), last) << n << " aircraft";
    last = sweep_heartbeat_period_s(n);
  }
}

}  // namespace
}  // namespace atc::wire
