#pragma once
/// @file
/// The one event loop of a long-running process (supervisor, host launcher,
/// soak tool, experiment runner), on a Boost.Asio io_context:
///
///   - SIGINT / SIGTERM set the process's stop flag and wake the loop;
///   - SIGCHLD wakes it, so a child's exit is noticed when it happens;
///   - notify(), callable from any thread, wakes it: DDS listeners call it
///     (Fast DDS 2.9 has no pollable descriptor), see wire::ReaderEvents;
///   - a wait ends at its deadline: the caller's timers (launch lead, grace
///     periods, host timeout, watchdogs) are deadlines it passes.
///
/// The process's state machine runs a turn after every wake; nothing polls
/// on a fixed tick. The loop is driven from one thread, its owner's.

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <functional>

namespace atc {

class EventLoop final {
 public:
  using Clock = std::chrono::steady_clock;

  /// Takes over SIGINT, SIGTERM and SIGCHLD; `stop` is set on SIGINT/SIGTERM.
  explicit EventLoop(std::atomic<bool>& stop);
  ~EventLoop();
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  /// Wakes the loop; thread-safe, coalesced until the next wait returns.
  void notify();

  /// Runs handlers until something happened (a notification, a signal, a
  /// child's exit) or `deadline` passed. Returns at once if something
  /// happened since the last wait.
  void wait(Clock::time_point deadline);

  /// Waits until `done()` holds (true), or `deadline` passes or a stop is
  /// requested (false). `done` is evaluated after every wake.
  bool wait_until(const std::function<bool()>& done, Clock::time_point deadline);

  bool stop_requested() const { return stop_.load(); }
  const std::atomic<bool>& stop_flag() const { return stop_; }
  /// Counts wakes (for the benchmarks: how often a turn ran).
  long wakes() const { return wakes_; }

  boost::asio::io_context& io() { return io_; }

 private:
  void arm_stop_signals();
  void arm_child_signal();

  std::atomic<bool>& stop_;
  boost::asio::io_context io_;
  boost::asio::signal_set stop_signals_;
  boost::asio::signal_set child_signal_;
  std::atomic<bool> pending_{false};
  long wakes_ = 0;
};

}  // namespace atc
