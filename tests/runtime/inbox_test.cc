// The checks samples go through before anything is applied: advisories at
// airspace_sim (AdvisoryInbox), states at the agents (StateInbox).
#include <gtest/gtest.h>

#include <cmath>

#include "aircraft_agent/state_inbox.h"
#include "airspace_sim/app/advisory_inbox.h"
#include "airspace_sim/world/world.h"
#include "idl/wire/mapping.h"
#include "../core/test_sectors.h"

namespace atc {
namespace {

msg::SpeedAdvisory advisory(AircraftId id, std::int64_t step, std::uint32_t pid, std::uint32_t incarnation = 0) {
  msg::SpeedAdvisory a;
  a.aircraft_id(id);
  a.run_id(7);
  a.step(step);
  a.action(msg::SpeedAction::SPEED_UP);
  a.share_slow_down(0.2f);
  a.share_hold(0.2f);
  a.share_speed_up(0.6f);
  a.agent_pid(pid);
  a.agent_incarnation(incarnation);
  return a;
}

class AdvisoryInboxTest : public ::testing::Test {
 protected:
  AdvisoryInboxTest() : inbox(7, true) {
    inbox.set_agent(1, 1001, 0);
    inbox.set_agent(2, 1002, 0);
    const std::vector<AircraftId> active{1, 2};
    inbox.begin_step(5, active);
  }
  AdvisoryInbox inbox;
};

TEST_F(AdvisoryInboxTest, AcceptsTheListedAgentsAdvisoryForTheCurrentStep) {
  EXPECT_EQ(inbox.offer(advisory(1, 5, 1001), 1), "");
  EXPECT_FALSE(inbox.complete());
  EXPECT_EQ(inbox.awaited(), std::vector<AircraftId>{2});
  EXPECT_EQ(inbox.offer(advisory(2, 5, 1002), 2), "");
  EXPECT_TRUE(inbox.complete());
  ASSERT_NE(inbox.advisory(1), nullptr);
  EXPECT_EQ(inbox.advisory(1)->action(), msg::SpeedAction::SPEED_UP);
  EXPECT_EQ(inbox.rejected(), 0);
}

TEST_F(AdvisoryInboxTest, RejectsAndCountsEveryKindOfBadAdvisory) {
  msg::SpeedAdvisory nan = advisory(1, 5, 1001);
  nan.share_hold(std::nanf(""));
  msg::SpeedAdvisory garbage = advisory(1, 5, 1001);
  garbage.action(static_cast<msg::SpeedAction>(77));
  msg::SpeedAdvisory other_run = advisory(1, 5, 1001);
  other_run.run_id(8);
  EXPECT_NE(inbox.offer(nan, 1).find("share"), std::string::npos);
  EXPECT_NE(inbox.offer(garbage, 1).find("enumeration"), std::string::npos);
  EXPECT_NE(inbox.offer(other_run, 1).find("another run"), std::string::npos);
  EXPECT_NE(inbox.offer(advisory(1, 4, 1001), 1).find("stale"), std::string::npos);
  EXPECT_NE(inbox.offer(advisory(9, 5, 1001), 1).find("not active"), std::string::npos);
  // Agent 1001 (bound to aircraft 1) speaking for aircraft 2; an unbound writer claiming 1001's pid.
  EXPECT_NE(inbox.offer(advisory(2, 5, 1001), 1).find("not the agent"), std::string::npos);
  EXPECT_NE(inbox.offer(advisory(1, 5, 1001), std::nullopt).find("not the agent"), std::string::npos);
  EXPECT_EQ(inbox.rejected(), 7);
  EXPECT_EQ(inbox.advisory(1), nullptr);
  EXPECT_EQ(inbox.advisory(2), nullptr);
  EXPECT_EQ(inbox.offer(advisory(1, 5, 1001), 1), "");  // the real one still counts
  EXPECT_EQ(inbox.offer(advisory(1, 5, 1001), 1), "");  // the same sample again: ignored, not counted
  msg::SpeedAdvisory changed = advisory(1, 5, 1001);
  changed.action(msg::SpeedAction::SLOW_DOWN);
  EXPECT_NE(inbox.offer(changed, 1).find("second"), std::string::npos);
  EXPECT_EQ(inbox.rejected(), 8);
  EXPECT_EQ(inbox.advisory(1)->action(), msg::SpeedAction::SPEED_UP);
}

TEST_F(AdvisoryInboxTest, ADeadAgentsAircraftIsNotWaitedForAndItsReplacementTakesOver) {
  EXPECT_EQ(inbox.offer(advisory(2, 5, 1002), 2), "");  // it answered step 5
  const std::vector<AircraftId> both{1, 2};
  inbox.begin_step(6, both);
  inbox.set_agent(2, 0, 0);  // the supervisor saw it die
  EXPECT_EQ(inbox.without_agent(), std::vector<AircraftId>{2});
  EXPECT_EQ(inbox.offer(advisory(1, 6, 1001), 1), "");
  EXPECT_TRUE(inbox.complete());
  inbox.set_agent(2, 2002, 1);
  EXPECT_TRUE(inbox.complete());  // a starting replacement is not waited for: its aircraft holds
  EXPECT_NE(inbox.offer(advisory(2, 6, 1002, 0), 2).find("not the agent"), std::string::npos);
  EXPECT_EQ(inbox.offer(advisory(2, 6, 2002, 1), 2), "");
  inbox.begin_step(7, both);
  EXPECT_EQ(inbox.awaited(), (std::vector<AircraftId>{1, 2}));  // it answered once: waited for again
}

TEST_F(AdvisoryInboxTest, ARetryOfAFirstAgentIsWaitedForLikeOne) {
  // Aircraft 2's agent left because no sweep reached it: lockstep waits for
  // its retry, so the run still equals the in-process one.
  EXPECT_TRUE(inbox.set_agent(2, 0, 0));
  EXPECT_EQ(inbox.awaited(), std::vector<AircraftId>{1});  // no agent now: not waited for
  EXPECT_TRUE(inbox.set_agent(2, 2002, 1, true));
  EXPECT_FALSE(inbox.set_agent(2, 2002, 1, true));  // the same entry again: no change
  EXPECT_EQ(inbox.awaited(), (std::vector<AircraftId>{1, 2}));
  EXPECT_EQ(inbox.why_awaited(2), "its agent is pid 2002.1, which never answered");
  EXPECT_EQ(inbox.offer(advisory(2, 5, 2002, 1), 2), "");
  EXPECT_EQ(inbox.awaited(), std::vector<AircraftId>{1});
}

TEST(AdvisoryInbox, AnAdvisoryBeforeTheRosterEntryWaitsForIt) {
  AdvisoryInbox inbox(7, true);
  const std::vector<AircraftId> active{3};
  inbox.begin_step(0, active);
  EXPECT_EQ(inbox.offer(advisory(3, 0, 3003), 3), "");
  EXPECT_EQ(inbox.advisory(3), nullptr);
  EXPECT_EQ(inbox.why_awaited(3), "no roster entry for it yet");
  inbox.set_agent(3, 3003, 0);
  EXPECT_NE(inbox.advisory(3), nullptr);
  EXPECT_TRUE(inbox.complete());
}

TEST(StateInbox, RejectsBadSweepsWholeAndSaysWhoIsInTheNewest) {
  auto sector = testing::shipped("B");
  World world(sector, 3);
  StateInbox inbox(*sector, 7);
  const std::vector<TrackReport> truth = world.truth_reports();
  ASSERT_GE(truth.size(), 2u);
  std::vector<std::uint32_t> ids;
  for (const TrackReport& r : truth) ids.push_back(r.id);
  const msg::RadarSweep good = wire::to_sweep(0, truth, *sector, 7);
  const auto broken = [&](auto&& change) {
    msg::RadarSweep s = good;
    change(s);
    return inbox.offer(s);
  };
  EXPECT_NE(broken([](msg::RadarSweep& s) { s.reports()[1].tas_mps(std::nan("")); }).find("non-finite field (aircraft"),
            std::string::npos);
  EXPECT_NE(broken([](msg::RadarSweep& s) { s.reports()[0].x_m(s.reports()[0].x_m() + 5000.0); }).find("not on its route"),
            std::string::npos);
  EXPECT_NE(broken([](msg::RadarSweep& s) { s.reports()[0].route_index(9); }).find("unknown route"), std::string::npos);
  EXPECT_NE(broken([](msg::RadarSweep& s) { s.reports()[1].step(1); }).find("another step"), std::string::npos);
  EXPECT_NE(broken([](msg::RadarSweep& s) { std::swap(s.reports()[0], s.reports()[1]); }).find("ascending"),
            std::string::npos);
  EXPECT_NE(inbox.offer(wire::to_sweep(0, truth, *sector, 8)).find("another run"), std::string::npos);
  EXPECT_EQ(inbox.rejected(), 6);
  EXPECT_EQ(inbox.latest_step(), -1);  // nothing of a rejected sweep was kept
  EXPECT_FALSE(inbox.has(0, ids[0]));
  EXPECT_EQ(inbox.offer(good), "");
  EXPECT_EQ(inbox.latest_step(), 0);
  for (std::uint32_t id : ids) EXPECT_TRUE(inbox.has(0, id));
  EXPECT_FALSE(inbox.has(0, 999));   // not in the air
  EXPECT_FALSE(inbox.has(1, ids[0]));  // nothing of the next step yet
  const auto steps = inbox.take_steps(-1, 0);
  ASSERT_EQ(steps.size(), 1u);
  ASSERT_EQ(steps[0].second.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {  // bit-exact through the wire type
    EXPECT_EQ(steps[0].second[i].position_m, truth[i].position_m);
    EXPECT_EQ(steps[0].second[i].tas_mps, truth[i].tas_mps);
    EXPECT_EQ(steps[0].second[i].along_track_m, truth[i].along_track_m);
  }
  EXPECT_EQ(inbox.latest_step(), 0);  // still the newest once handed over
  EXPECT_FALSE(inbox.has(0, ids[0]));
}

}  // namespace
}  // namespace atc
