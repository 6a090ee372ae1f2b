// parallel_for: every index exactly once whatever the thread count, results
// by index equal a serial loop's, a stop ends it, and an exception reaches
// the caller (the lowest index's).
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "airspace_sim/util/parallel_for.h"

namespace atc {
namespace {

TEST(ParallelFor, EveryIndexOnceAndResultsByIndexAsSerial) {
  for (int threads : {1, 2, 7}) {
    std::vector<int> seen(1000, 0);
    std::vector<double> out(1000);
    std::vector<int> worker_of(1000, -1);
    parallel_for(1000, threads, [&](int worker, int i) {
      ++seen[static_cast<std::size_t>(i)];
      out[static_cast<std::size_t>(i)] = i * 0.5 + 1.0;
      worker_of[static_cast<std::size_t>(i)] = worker;
    });
    for (int i = 0; i < 1000; ++i) {
      EXPECT_EQ(seen[static_cast<std::size_t>(i)], 1) << i;
      EXPECT_EQ(out[static_cast<std::size_t>(i)], i * 0.5 + 1.0);
      EXPECT_GE(worker_of[static_cast<std::size_t>(i)], 0);
      EXPECT_LT(worker_of[static_cast<std::size_t>(i)], threads);
    }
  }
  parallel_for(0, 4, [](int, int) { FAIL() << "no index for count 0"; });
}

TEST(ParallelFor, AStopEndsItAndAnExceptionReachesTheCaller) {
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  parallel_for(100000, 2, [&](int, int i) {
    ++ran;
    if (i == 10) stop.store(true);
  }, &stop);
  EXPECT_LT(ran.load(), 100000);
  for (int threads : {1, 3}) {
    try {
      parallel_for(50, threads, [](int, int i) {
        if (i == 7 || i == 30) throw std::runtime_error("index " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      // One thread: index 7 fails first and nothing after it starts. More:
      // whichever failed, the lowest of those that did is rethrown.
      if (threads == 1) {
        EXPECT_STREQ(e.what(), "index 7");
      } else {
        EXPECT_TRUE(std::string(e.what()) == "index 7" || std::string(e.what()) == "index 30") << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace atc
