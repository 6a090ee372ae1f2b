// atc_view_bench: the live viewer's cost beside a big run. A lockstep run of
// the steady:N:180 sector (N agent processes in the air at once, as the
// runtime bench's largest case) with supervisor --view, and K WebSocket
// clients (Boost.Beast) reading every frame. Prints the viewer's peak RSS,
// its CPU time against the run's wall time, the frames it sent and dropped,
// and what the clients received.
//
//   atc_view_bench [--aircraft 200] [--clients 10] [--domain 99] [--port 18099]

#include <CLI/CLI.hpp>
#include <atomic>
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "supervisor/process/child_process.h"
#include "supervisor/process/event_loop.h"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace fs = std::filesystem;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

struct ClientCount {
  long messages = 0;
  long bytes = 0;
  long max_in_air = 0;
};

/// One page's worth of reading: connects (retrying until the viewer
/// listens or `until`), then reads every message until the viewer closes.
void read_all(unsigned short port, Clock::time_point until, ClientCount& out) {
  asio::io_context io;
  websocket::stream<tcp::socket> ws(io);
  for (;;) {
    beast::error_code ec;
    ws.next_layer().connect({asio::ip::make_address("127.0.0.1"), port}, ec);
    if (!ec) ws.handshake("127.0.0.1:" + std::to_string(port), "/ws", ec);
    if (!ec) break;
    if (Clock::now() > until) return;
    beast::error_code ignored;
    ws.next_layer().close(ignored);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the viewer is still starting
  }
  beast::flat_buffer b;
  for (;;) {
    beast::error_code ec;
    ws.read(b, ec);
    if (ec) return;
    ++out.messages;
    out.bytes += static_cast<long>(b.size());
    const auto j = nlohmann::json::parse(beast::buffers_to_string(b.data()), nullptr, false);
    if (j.is_object() && j.value("type", "") == "frame") {
      out.max_in_air = std::max<long>(out.max_in_air, j["counts"].value("in_air", 0L));
    }
    b.consume(b.size());
  }
}

/// The supervisor of this build: build/tools/view/atc_view_bench -> build/supervisor/supervisor
/// (build_executable() assumes programs one folder below the build), or beside it when installed.
std::string supervisor_binary() {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  if (self.parent_path().filename() == "bin") return atc::build_executable("supervisor/supervisor");
  return (self.parent_path().parent_path().parent_path() / "supervisor" / "supervisor").string();
}

}  // namespace

int main(int argc, char** argv) {
  int aircraft = 200;
  int clients = 10;
  int domain = 99;
  int port = 18099;
  CLI::App app{"atc_view_bench: the live viewer's RSS and CPU beside a steady:N run, with K browsers' worth of clients"};
  app.add_option("--aircraft", aircraft, "Aircraft in the air at once (a multiple of 10)")->check(CLI::Range(10, 1000));
  app.add_option("--clients", clients, "WebSocket clients reading every frame")->check(CLI::Range(0, 60));
  app.add_option("--domain", domain, "DDS domain of the run")->check(CLI::Range(0, 115));
  app.add_option("--port", port, "Port of the viewer on 127.0.0.1")->check(CLI::Range(1024, 65535));
  CLI11_PARSE(app, argc, argv);

  const fs::path out = fs::temp_directory_path() / ("atc-view-bench." + std::to_string(::getpid()));
  fs::create_directories(out);
  const std::vector<std::string> args{supervisor_binary(),
                                      "--case", "steady:" + std::to_string(aircraft) + ":180",
                                      "--policy", "baseline", "--seed", "1", "--launch-lead", "5",
                                      "--max-waiting-agents", std::to_string(aircraft), "--sims", "1",
                                      "--domain", std::to_string(domain), "--quiet",
                                      "--view", "127.0.0.1:" + std::to_string(port), "--out", (out / "run").string()};
  fs::create_directories(out / "run");
  std::atomic<bool> stop{false};
  atc::EventLoop loop(stop);
  const auto started = Clock::now();
  atc::ChildProcess supervisor(args, (out / "supervisor.log").string());
  std::vector<ClientCount> counts(static_cast<std::size_t>(clients));
  std::vector<std::thread> readers;
  for (auto& c : counts) {
    readers.emplace_back(read_all, static_cast<unsigned short>(port), started + std::chrono::seconds(30), std::ref(c));
  }
  loop.wait_until([&] { return supervisor.poll(); }, Clock::now() + std::chrono::minutes(20));
  const double wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  supervisor.stop();  // if the wait above ended on a signal or the deadline
  for (auto& t : readers) t.join();

  std::ifstream stats_in(out / "run" / "logs" / "view_stats.json");
  const auto stats = nlohmann::json::parse(stats_in, nullptr, false);
  const int code = supervisor.status() ? supervisor.status()->code : -1;
  if (stats.is_discarded() || code != 0) {
    std::fprintf(stderr, "atc_view_bench: the run failed (exit %d) or the viewer wrote no stats; see %s\n", code,
                 out.c_str());
    return 1;
  }
  long received = 0, bytes = 0, in_air = 0;
  for (const auto& c : counts) {
    received += c.messages;
    bytes += c.bytes;
    in_air = std::max(in_air, c.max_in_air);
  }
  const double cpu_s = stats.value("cpu_s", 0.0);
  std::printf("live viewer beside a lockstep steady:%d:180 run (baseline policy), %d WebSocket clients\n", aircraft, clients);
  std::printf("  run wall time %.1f s; aircraft in the air at most %ld (as the clients saw it)\n", wall_s, in_air);
  std::printf("  viewer peak RSS %.1f MB, CPU %.2f s (%.1f%% of one core over the run)\n",
              stats.value("max_rss_kb", 0L) / 1024.0, cpu_s, 100.0 * cpu_s / wall_s);
  std::printf("  messages sent %ld, dropped for slow clients %ld; received by the clients %ld (%.1f MB, %.1f KB a message)\n",
              stats.value("messages_sent", 0L), stats.value("messages_dropped", 0L), received, bytes / 1e6,
              received ? bytes / 1e3 / static_cast<double>(received) : 0.0);
  std::error_code ignored;
  fs::remove_all(out, ignored);
  return 0;
}
