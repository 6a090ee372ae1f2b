// SIGTERM as a stop request, and the grace bound on honouring it, seen from
// a parent as any supervisor sees its child: by exit status.
#include "airspace_sim/util/stop_signal.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace atc {
namespace {

using Clock = std::chrono::steady_clock;

/// Forks a child that installs the handlers with `grace_s`, tells the
/// parent, and then runs `body(flag)`; the parent sends SIGTERM and returns
/// the child's wait status and how long after the signal it ended.
template <typename Body>
std::pair<int, double> terminate_child(unsigned grace_s, Body body) {
  int ready[2];
  EXPECT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ready[0]);
    std::atomic<bool>& stop = stop_on_signals(grace_s);
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(90);
    ::_exit(body(stop));
  }
  ::close(ready[1]);
  char byte = 0;
  EXPECT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  const auto t0 = Clock::now();
  ::kill(pid, SIGTERM);
  int status = 0;
  // Bounded wait: a child that outlives 10 s fails the test and is killed.
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() - t0 > std::chrono::seconds(10)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << "the child outlived 10 s";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {status, std::chrono::duration<double>(Clock::now() - t0).count()};
}

TEST(StopSignal, SigtermSetsTheFlagAndTheProcessEndsByItself) {
  const auto [status, after_s] = terminate_child(1, [](std::atomic<bool>& stop) {
    while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return 7;
  });
  ASSERT_TRUE(WIFEXITED(status)) << "status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_LT(after_s, 1.0);  // before the grace ran out
}

TEST(StopSignal, AProcessThatIgnoresTheRequestEndsWhenTheGraceRunsOut) {
  const auto [status, after_s] = terminate_child(1, [](std::atomic<bool>&) {
    for (;;) ::pause();  // stuck: never looks at the flag
    return 0;
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGALRM);
  EXPECT_GE(after_s, 0.9);
}

TEST(StopSignal, WithoutAGraceTheProcessTakesTheTimeItNeeds) {
  const auto [status, after_s] = terminate_child(0, [](std::atomic<bool>& stop) {
    while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // a long, orderly shutdown
    return 0;
  });
  ASSERT_TRUE(WIFEXITED(status)) << "status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_GE(after_s, 1.4);
}

}  // namespace
}  // namespace atc
