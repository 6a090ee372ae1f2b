// The agent's rule for a radar sweep that stands too long (sweep_gap.h):
// one stall line a step once it answered, leaving only after the cut-off,
// and never on the gap before the first sweep.
#include "aircraft_agent/sweep_gap.h"

#include <gtest/gtest.h>

namespace atc {
namespace {

using std::chrono::seconds;
const SweepGap::Clock::time_point t0{};

TEST(SweepGap, NewSweepsKeepItFine) {
  SweepGap gap(t0, seconds(30), seconds(90));
  for (int k = 0; k < 10; ++k) EXPECT_EQ(gap.check(k, true, t0 + seconds(50 * k)), SweepGap::kFine) << "step " << k;
}

TEST(SweepGap, StallIsSaidOnceAStepAndOnlyWhenAnswering) {
  SweepGap quiet(t0, seconds(30), seconds(90));
  EXPECT_EQ(quiet.check(4, false, t0), SweepGap::kFine);
  EXPECT_EQ(quiet.check(4, false, t0 + seconds(40)), SweepGap::kFine);  // not answering: no stall line

  SweepGap gap(t0, seconds(30), seconds(90));
  EXPECT_EQ(gap.check(4, true, t0), SweepGap::kFine);
  EXPECT_EQ(gap.check(4, true, t0 + seconds(29)), SweepGap::kFine);
  EXPECT_EQ(gap.check(4, true, t0 + seconds(30)), SweepGap::kStall);
  EXPECT_EQ(gap.check(4, true, t0 + seconds(60)), SweepGap::kFine);  // said once for this step
  EXPECT_EQ(gap.check(5, true, t0 + seconds(61)), SweepGap::kFine);
  EXPECT_EQ(gap.check(5, true, t0 + seconds(91)), SweepGap::kStall);  // and again for the next one
}

TEST(SweepGap, CutOffAfterTheGapAnsweredOrNot) {
  for (const bool answering : {false, true}) {
    SweepGap gap(t0, seconds(30), seconds(90));
    EXPECT_EQ(gap.check(7, answering, t0 + seconds(1)), SweepGap::kFine);
    EXPECT_NE(gap.check(7, answering, t0 + seconds(90)), SweepGap::kCutOff) << "89 s after the sweep";
    EXPECT_EQ(gap.check(7, answering, t0 + seconds(91)), SweepGap::kCutOff) << "answering " << answering;
  }
}

TEST(SweepGap, NoCutOffBeforeTheFirstSweep) {
  // The first-sweep timeout, not this rule, ends an agent no sweep reached.
  SweepGap gap(t0, seconds(30), seconds(90));
  EXPECT_EQ(gap.check(-1, false, t0 + seconds(500)), SweepGap::kFine);
  EXPECT_EQ(gap.check(0, false, t0 + seconds(501)), SweepGap::kFine);
  EXPECT_EQ(gap.check(0, false, t0 + seconds(591)), SweepGap::kCutOff);
}

}  // namespace
}  // namespace atc
