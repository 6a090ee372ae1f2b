// atc_fanout_floor: the least a lockstep step can cost with one process per
// aircraft on this host, without DDS. A parent (the simulator's part) sends
// every child process (an agent's part) the step's sweep over UDP on
// 127.0.0.1, sized as a radar sweep of N aircraft, and waits until every
// child has read all of it and answered with a small datagram (the
// advisory). That is the step of atc_runtime_bench's steady:N with nothing
// but the kernel's share: no RTPS headers, heartbeats, acknowledgements,
// discovery or decision. Its per-agent cost at N = 200 over N = 10 is the
// floor of issue 17's "within 2x" that no DDS setting can go below.
//
// --handoff: each child reads on a second thread and passes the sweep to its
// main thread, which answers, as an agent's Fast DDS receive thread hands a
// sample to the waiting agent thread: one more wake-up a step.
//
//   atc_fanout_floor [--agents 10,200] [--steps 60] [--bytes-per-aircraft 112] [--handoff]

#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace asio = boost::asio;
using udp = asio::ip::udp;
using Clock = std::chrono::steady_clock;

// A sweep larger than one datagram goes in pieces, as Fast DDS fragments it.
constexpr std::size_t kMaxDatagram = 60000;
// A step whose answers take this long means a child is stuck: stop the run.
constexpr int kReplyTimeoutS = 20;

struct Header {
  std::uint32_t step;        // kEnd: the run is over, the child exits
  std::uint32_t sweep_bytes; // the whole sweep, over every piece
};
constexpr std::uint32_t kEnd = 0xFFFFFFFFu;

struct Reply {
  std::uint32_t step;
  std::uint32_t child;
  std::uint64_t checksum;  // of the sweep's bytes: each child reads them all
};

udp::endpoint loopback_any() { return {asio::ip::address_v4::loopback(), 0}; }

/// Reads one whole sweep (every piece); returns its step, or kEnd.
std::uint32_t read_sweep(udp::socket& socket, std::vector<unsigned char>& buf, std::uint64_t& checksum) {
  std::size_t got = 0;
  Header h{};
  do {
    const std::size_t n = socket.receive(asio::buffer(buf));
    if (n < sizeof(Header)) continue;
    std::memcpy(&h, buf.data(), sizeof(Header));
    if (h.step == kEnd) return kEnd;
    // Touches every byte, the least a decoder does.
    for (std::size_t i = sizeof(Header); i < n; ++i) checksum += buf[i];
    got += n - sizeof(Header);
  } while (got < h.sweep_bytes);
  return h.step;
}

/// A child: answers each sweep once it has read all of it, until kEnd.
[[noreturn]] void child_main(udp::socket& socket, const udp::endpoint& parent, std::uint32_t id, bool handoff) {
  std::vector<unsigned char> buf(kMaxDatagram + sizeof(Header));
  auto answer = [&](std::uint32_t step, std::uint64_t sum) {
    const Reply r{step, id, sum};
    socket.send_to(asio::buffer(&r, sizeof r), parent);
  };
  try {
    if (!handoff) {
      std::uint64_t sum = 0;
      for (std::uint32_t step; (step = read_sweep(socket, buf, sum)) != kEnd;) answer(step, sum);
    } else {
      std::mutex m;
      std::condition_variable cv;
      std::uint32_t pending = 0;
      std::uint64_t pending_sum = 0;
      bool have = false;
      std::thread receiver([&] {
        std::uint64_t sum = 0;
        for (;;) {
          const std::uint32_t step = read_sweep(socket, buf, sum);
          {
            std::lock_guard<std::mutex> lock(m);
            pending = step;
            pending_sum = sum;
            have = true;
          }
          cv.notify_one();
          if (step == kEnd) return;
        }
      });
      for (;;) {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return have; });
        have = false;
        const std::uint32_t step = pending;
        const std::uint64_t sum = pending_sum;
        lock.unlock();
        if (step == kEnd) break;
        answer(step, sum);
      }
      receiver.join();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atc_fanout_floor: child %u: %s\n", id, e.what());
    std::_Exit(1);
  }
  std::_Exit(0);
}

struct Result {
  int n = 0;
  double p50_ms = 0, p90_ms = 0;
  double children_cpu_ms_per_step = 0;  // all children's CPU, per step
  double parent_cpu_ms_per_step = 0;
  double switches_per_answer = 0;       // children's context switches per answer
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

struct Usage {
  double cpu_s;
  long switches;
};
Usage usage(int who) {
  rusage u{};
  ::getrusage(who, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {s(u.ru_utime) + s(u.ru_stime), u.ru_nvcsw + u.ru_nivcsw};
}

Result run(int n, int steps, int warmup, std::size_t bytes_per_aircraft, bool handoff) {
  asio::io_context io;
  udp::socket parent(io, loopback_any());
  // Room for every answer of a step (each datagram takes ~1 KB of buffer), so
  // none is dropped while the parent still sends: past net.core.rmem_max
  // when run as root.
  const int rcvbuf = 1 << 23;
  if (::setsockopt(parent.native_handle(), SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf, sizeof rcvbuf) != 0) {
    parent.set_option(asio::socket_base::receive_buffer_size(rcvbuf));
  }
  const timeval tv{kReplyTimeoutS, 0};
  ::setsockopt(parent.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  const udp::endpoint parent_at = parent.local_endpoint();

  const Usage children_before = usage(RUSAGE_CHILDREN);
  std::vector<udp::endpoint> children_at;
  std::vector<pid_t> pids;
  for (int i = 0; i < n; ++i) {
    udp::socket s(io, loopback_any());
    s.set_option(asio::socket_base::receive_buffer_size(1 << 20));
    children_at.push_back(s.local_endpoint());
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      io.notify_fork(asio::io_context::fork_child);
      parent.close();
      child_main(s, parent_at, static_cast<std::uint32_t>(i), handoff);
    }
    pids.push_back(pid);
  }

  const std::size_t sweep_bytes = bytes_per_aircraft * static_cast<std::size_t>(n);
  std::vector<unsigned char> piece(kMaxDatagram + sizeof(Header));
  for (std::size_t i = sizeof(Header); i < piece.size(); ++i) piece[i] = static_cast<unsigned char>(i * 31u);
  std::vector<double> step_ms;
  Usage parent_before{};
  bool failed = false;
  for (int step = 0; step < warmup + steps && !failed; ++step) {
    if (step == warmup) parent_before = usage(RUSAGE_SELF);
    const auto t0 = Clock::now();
    const Header h{static_cast<std::uint32_t>(step), static_cast<std::uint32_t>(sweep_bytes)};
    std::memcpy(piece.data(), &h, sizeof h);
    for (const udp::endpoint& to : children_at) {
      for (std::size_t sent = 0; sent < sweep_bytes;) {
        const std::size_t len = std::min(kMaxDatagram, sweep_bytes - sent);
        parent.send_to(asio::buffer(piece.data(), sizeof(Header) + len), to);
        sent += len;
      }
    }
    // Each child's first answer of this step counts, and only from its own
    // socket: another local process cannot make a step look done.
    std::vector<bool> answered_by(static_cast<std::size_t>(n), false);
    for (int answered = 0; answered < n;) {
      Reply r{};
      udp::endpoint from;
      boost::system::error_code ec;
      const std::size_t got = parent.receive_from(asio::buffer(&r, sizeof r), from, 0, ec);
      if (ec) {
        std::fprintf(stderr, "atc_fanout_floor: N=%d step %d: %d of %d answered within %d s (%s)\n", n, step, answered,
                     n, kReplyTimeoutS, ec.message().c_str());
        failed = true;
        break;
      }
      if (got != sizeof r || r.step != static_cast<std::uint32_t>(step) || r.child >= static_cast<std::uint32_t>(n)) continue;
      if (from != children_at[r.child] || answered_by[r.child]) continue;
      answered_by[r.child] = true;
      ++answered;
    }
    if (step >= warmup) step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  const Usage parent_after = usage(RUSAGE_SELF);
  const Header end{kEnd, 0};
  for (const udp::endpoint& to : children_at) parent.send_to(asio::buffer(&end, sizeof end), to);
  bool children_ok = true;
  for (const pid_t pid : pids) {
    int status = 0;
    if (failed) ::kill(pid, SIGKILL);  // our own children, by pid
    ::waitpid(pid, &status, 0);
    children_ok = children_ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (failed || !children_ok) throw std::runtime_error("N=" + std::to_string(n) + ": the run failed (see above)");
  const Usage children_after = usage(RUSAGE_CHILDREN);
  const double total_steps = warmup + steps;
  Result r;
  r.n = n;
  r.p50_ms = percentile(step_ms, 0.5);
  r.p90_ms = percentile(step_ms, 0.9);
  // The children's clocks cover every step, warm-up included.
  r.children_cpu_ms_per_step = 1e3 * (children_after.cpu_s - children_before.cpu_s) / total_steps;
  r.parent_cpu_ms_per_step = 1e3 * (parent_after.cpu_s - parent_before.cpu_s) / steps;
  r.switches_per_answer =
      static_cast<double>(children_after.switches - children_before.switches) / (total_steps * n);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> agents{10, 200};
  int steps = 60;
  int warmup = 5;
  std::size_t bytes_per_aircraft = 112;  // an AircraftState in CDR, padding included
  bool handoff = false;
  CLI::App app{"atc_fanout_floor: lockstep steps of N processes over UDP loopback without DDS (a benchmark floor)"};
  app.add_option("--agents", agents, "Process counts, side by side (the first is the ratios' base)")
      ->delimiter(',')
      ->check(CLI::Range(1, 2000));
  app.add_option("--steps", steps, "Measured steps per count")->check(CLI::Range(1, 100000));
  app.add_option("--warmup", warmup, "Steps run before measuring")->check(CLI::Range(0, 1000));
  app.add_option("--bytes-per-aircraft", bytes_per_aircraft, "Sweep bytes per aircraft")->check(CLI::Range(1, 4096));
  app.add_flag("--handoff", handoff, "Each child reads on a second thread and hands the sweep to its main thread");
  CLI11_PARSE(app, argc, argv);

  std::printf("lockstep over UDP 127.0.0.1 without DDS: N processes, a %zu-byte-per-aircraft sweep to each, one answer each%s\n",
              bytes_per_aircraft, handoff ? " (read on a second thread)" : "");
  std::printf("%6s %12s %12s %14s %16s %14s %12s %12s\n", "N", "step p50 ms", "step p90 ms", "ms per agent",
              "children CPU ms", "parent CPU ms", "sw/answer", "per agent x");
  double base = 0;
  try {
    for (const int n : agents) {
      const Result r = run(n, steps, warmup, bytes_per_aircraft, handoff);
      const double per_agent = r.p50_ms / n;
      if (base == 0) base = per_agent;
      std::printf("%6d %12.3f %12.3f %14.4f %16.2f %14.2f %12.1f %12.2f\n", r.n, r.p50_ms, r.p90_ms, per_agent,
                  r.children_cpu_ms_per_step, r.parent_cpu_ms_per_step, r.switches_per_answer, per_agent / base);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atc_fanout_floor: %s\n", e.what());
    return 1;
  }
  std::printf("ms per agent = step p50 / N; CPU per step (children: all of them); per agent x = over the first N\n");
  return 0;
}
