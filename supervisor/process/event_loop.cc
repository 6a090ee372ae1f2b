#include "supervisor/process/event_loop.h"

#include <signal.h>

#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

namespace atc {

EventLoop::EventLoop(std::atomic<bool>& stop)
    : stop_(stop), stop_signals_(io_, SIGINT, SIGTERM), child_signal_(io_, SIGCHLD) {
  arm_stop_signals();
  arm_child_signal();
}

EventLoop::~EventLoop() {
  boost::system::error_code ec;
  stop_signals_.cancel(ec);
  child_signal_.cancel(ec);
}

void EventLoop::arm_stop_signals() {
  stop_signals_.async_wait([this](const boost::system::error_code& ec, int) {
    if (ec) return;
    stop_.store(true);
    pending_.store(true);
    arm_stop_signals();
  });
}

void EventLoop::arm_child_signal() {
  child_signal_.async_wait([this](const boost::system::error_code& ec, int) {
    if (ec) return;
    pending_.store(true);
    arm_child_signal();
  });
}

void EventLoop::notify() {
  // One posted handler per burst of notifications: a DDS listener may fire
  // for every sample, the turn takes them all.
  if (!pending_.exchange(true)) boost::asio::post(io_, [] {});
}

void EventLoop::wait(Clock::time_point deadline) {
  if (pending_.exchange(false) || stop_.load()) {
    io_.poll();  // run what is ready (signal handlers) without blocking
    ++wakes_;
    return;
  }
  bool timed_out = false;
  boost::asio::steady_timer timer(io_, deadline);
  timer.async_wait([&](const boost::system::error_code& ec) {
    if (!ec) timed_out = true;
  });
  while (!timed_out && !pending_.load() && !stop_.load()) {
    if (io_.run_one() == 0) io_.restart();
  }
  timer.cancel();
  io_.poll();  // the cancelled timer's handler, and anything else ready
  if (io_.stopped()) io_.restart();
  pending_.store(false);
  ++wakes_;
}

bool EventLoop::wait_until(const std::function<bool()>& done, Clock::time_point deadline) {
  for (;;) {
    if (done()) return true;
    if (stop_.load() || Clock::now() >= deadline) return false;
    wait(deadline);
  }
}

}  // namespace atc
