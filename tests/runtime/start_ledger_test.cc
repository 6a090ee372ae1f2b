// StartLedger (supervisor/lan/start_ledger.h): a host launcher handles each
// START once, whoever delivers it again; a new run or incarnation of the
// same key is a new START; the memory is bounded.
#include "supervisor/lan/start_ledger.h"

#include <gtest/gtest.h>

namespace atc {
namespace {

TEST(StartLedger, EachStartOnceWhateverDeliversItAgain) {
  StartLedger l;
  EXPECT_TRUE(l.first("010f.supervisor", 3, 77, 0));
  EXPECT_FALSE(l.first("010f.supervisor", 3, 77, 0));  // its writer's history again, after a re-match
  EXPECT_FALSE(l.first("010f.supervisor", 3, 77, 0));
  EXPECT_EQ(l.repeats(), 2);
  EXPECT_EQ(l.size(), 1u);
}

TEST(StartLedger, ANewIncarnationRunOrRequesterIsANewStart) {
  StartLedger l;
  EXPECT_TRUE(l.first("a", 3, 77, 0));
  EXPECT_TRUE(l.first("a", 3, 77, 1));  // the supervisor's replacement
  EXPECT_TRUE(l.first("a", 3, 78, 0));  // its next run
  EXPECT_TRUE(l.first("a", 4, 77, 0));  // another aircraft
  EXPECT_TRUE(l.first("b", 3, 77, 0));  // another requester's process of the same key
  EXPECT_FALSE(l.first("a", 3, 77, 0));  // an older incarnation delivered late does not come back
  EXPECT_EQ(l.repeats(), 1);
}

TEST(StartLedger, ForgetsTheOldestPastItsCapacity) {
  StartLedger l(3);
  for (std::uint32_t k = 0; k < 5; ++k) EXPECT_TRUE(l.first("a", k, 1, 0));
  EXPECT_EQ(l.size(), 3u);
  EXPECT_FALSE(l.first("a", 4, 1, 0));
  EXPECT_FALSE(l.first("a", 2, 1, 0));
  EXPECT_TRUE(l.first("a", 0, 1, 0));  // forgotten: its writer's history of it is long gone too
  EXPECT_EQ(l.size(), 3u);
}

}  // namespace
}  // namespace atc
