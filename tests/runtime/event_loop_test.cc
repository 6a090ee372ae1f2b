// The event loop wakes for each kind of event it serves, and only then:
// a notification from another thread, a child's exit, a stop signal, its
// deadline. Margins are wide (a 10 s deadline must not be reached), so a
// busy machine cannot fail them.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "supervisor/process/child_process.h"
#include "supervisor/process/event_loop.h"

namespace atc {
namespace {

using Clock = EventLoop::Clock;
using std::chrono::milliseconds;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

TEST(EventLoop, ANotificationFromAnotherThreadWakesAWait) {
  std::atomic<bool> stop{false};
  EventLoop loop(stop);
  std::jthread notifier([&] {
    std::this_thread::sleep_for(milliseconds(50));
    loop.notify();
  });
  const auto t0 = Clock::now();
  loop.wait(t0 + std::chrono::seconds(10));
  EXPECT_LT(seconds_since(t0), 5.0);
  EXPECT_FALSE(stop.load());
}

TEST(EventLoop, AChildsExitWakesAWait) {
  std::atomic<bool> stop{false};
  EventLoop loop(stop);
  ChildProcess child({"/bin/sh", "-c", "sleep 0.1"}, "/dev/null");
  const auto t0 = Clock::now();
  EXPECT_TRUE(loop.wait_until([&] { return child.poll(); }, t0 + std::chrono::seconds(10)));
  EXPECT_LT(seconds_since(t0), 5.0);
  EXPECT_EQ(child.status()->code, 0);
}

TEST(EventLoop, SigtermSetsTheStopFlagAndEndsAWaitUntil) {
  std::atomic<bool> stop{false};
  EventLoop loop(stop);
  std::jthread signaller([] {
    std::this_thread::sleep_for(milliseconds(50));
    ::kill(::getpid(), SIGTERM);  // the loop's handler takes it: the test process goes on
  });
  const auto t0 = Clock::now();
  EXPECT_FALSE(loop.wait_until([] { return false; }, t0 + std::chrono::seconds(10)));
  EXPECT_TRUE(stop.load());
  EXPECT_LT(seconds_since(t0), 5.0);
}

TEST(EventLoop, WithNothingToDoAWaitLastsUntilItsDeadline) {
  std::atomic<bool> stop{false};
  EventLoop loop(stop);
  const auto t0 = Clock::now();
  loop.wait(t0 + milliseconds(150));
  EXPECT_GE(seconds_since(t0), 0.149);
  // Notifications before a wait are not lost: it returns at once.
  loop.notify();
  const auto t1 = Clock::now();
  loop.wait(t1 + std::chrono::seconds(10));
  EXPECT_LT(seconds_since(t1), 5.0);
}

}  // namespace
}  // namespace atc
