// The viewer's WebSocket protocol (schema version 1) and its robustness, with
// Boost.Beast's own client against a real ViewServer on loopback: the hello,
// frames and replay controls; every malformed input closes that connection
// cleanly (with its close code) and the server goes on serving; a stuck
// client has its frames dropped and counted while the others are served.

#include <gtest/gtest.h>
#include <sys/socket.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "airspace_sim/scenario/scenario_file.h"
#include "tools/view/client_queue.h"
#include "tools/view/live_channel.h"
#include "tools/view/protocol.h"
#include "tools/view/replay_channel.h"
#include "tools/view/replay_run.h"
#include "tools/view/view_server.h"

namespace atc::view {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using nlohmann::json;

namespace fs = std::filesystem;

/// A small finished run of case B: 2 aircraft over 4 steps, a loss at step 2.
std::string write_run_dir() {
  const fs::path dir = fs::temp_directory_path() / ("atc-view-protocol." + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << R"({"tool":"atc_run","scenario":{"source":"B"},"policy":{"name":"hold"},)"
                                      << R"("surveillance":"truth"})";
  std::ofstream t(dir / "tracks.csv");
  t << "# ATC-DODA atc_run: scenario B\nsim,step,aircraft,route,x_nm,y_nm,lat_deg,lon_deg,tas_kts\n";
  for (int step = 0; step < 4; ++step) {
    t << "0," << step << ",0,0," << -20 + step * 2 << ",0.5,0,0,400.0\n";
    if (step >= 1) t << "0," << step << ",1,1," << 20 - step * 2 << ",-0.5,0,0," << 400 + step << ".0\n";
  }
  t.close();
  std::ofstream(dir / "separation_violations.log") << "# Separation violation log\n# header\n"
                                                   << "24.00, 0, 2, 0, 1, 2.1000, 35.000000, -100.000000, 35.010000, -100.000000\n";
  std::ofstream(dir / "aircraft.csv") << "# x\nsim,aircraft,route,spawn_t_s,end_t_s,outcome,speed_changes,holds_forced\n"
                                      << "0,0,r0,0,36,exited,0,0\n0,1,r1,12,24,lost_separation,0,0\n";
  return dir.string();
}

/// A ViewServer on 127.0.0.1 (any port), run on a thread of its own.
class Server {
 public:
  Server(Channel* channel, asio::io_context& io, ServerLimits limits = {})
      : files_(std::string(ATC_SOURCE_DIR) + "/tools/view/web"),
        server_(std::make_unique<ViewServer>(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0), files_,
                                             *channel, limits)),
        io_(io),
        guard_(asio::make_work_guard(io)),
        thread_([this] { io_.run(); }) {}
  ~Server() {
    guard_.reset();
    io_.stop();
    thread_.join();
    io_.restart();
    server_.reset();  // closes what is left, on this thread
  }
  unsigned short port() const { return port_ = server_->local_endpoint().port(), port_; }

 private:
  StaticFiles files_;
  std::unique_ptr<ViewServer> server_;
  asio::io_context& io_;
  asio::executor_work_guard<asio::io_context::executor_type> guard_;
  mutable unsigned short port_ = 0;
  std::thread thread_;
};

/// The test's side: a Beast WebSocket client.
struct WsClient {
  asio::io_context io;
  websocket::stream<tcp::socket> ws{io};

  explicit WsClient(unsigned short port, int receive_buffer = 0) {
    tcp::socket& s = ws.next_layer();
    s.open(tcp::v4());
    if (receive_buffer > 0) s.set_option(asio::socket_base::receive_buffer_size(receive_buffer));
    s.connect({asio::ip::make_address("127.0.0.1"), port});
    ws.handshake("127.0.0.1:" + std::to_string(port), "/ws");
  }
  json read() {
    beast::flat_buffer b;
    ws.read(b);
    return json::parse(beast::buffers_to_string(b.data()));
  }
  /// Reads until a message of `type` (skipping others).
  json read(const std::string& type) {
    for (;;) {
      json j = read();
      if (j["type"] == type) return j;
    }
  }
  void send(const std::string& text) { ws.write(asio::buffer(text)); }
  /// Reads until the server closes; its close code (0 if the read failed otherwise).
  int close_code() {
    beast::flat_buffer b;
    beast::error_code ec;
    for (int i = 0; i < 1000 && !ec; ++i) {
      ws.read(b, ec);
      b.consume(b.size());
    }
    return ec == websocket::error::closed ? static_cast<int>(ws.reason().code) : 0;
  }
};

/// One raw HTTP exchange: sends `request` as bytes, returns what came back until the server closed.
std::string raw_http(unsigned short port, const std::string& request) {
  asio::io_context io;
  tcp::socket s(io);
  s.connect({asio::ip::make_address("127.0.0.1"), port});
  asio::write(s, asio::buffer(request));
  std::string reply;
  beast::error_code ec;
  char buf[4096];
  for (;;) {
    const std::size_t n = s.read_some(asio::buffer(buf), ec);
    if (ec) break;
    reply.append(buf, n);
  }
  return reply;
}

json get_stats(unsigned short port) {
  const std::string r = raw_http(port, "GET /stats.json HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  return json::parse(r.substr(r.find("\r\n\r\n") + 4));
}

class ReplayProtocol : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = write_run_dir();
    run_ = load_replay_run(dir_);
    std::vector<ReplayIndex> index;
    for (const auto& s : run_.simulations) index.push_back({s.sim, s.first_step, s.last_step(), s.loss_steps});
    channel_ = std::make_unique<ReplayChannel>(io_, hello_message(*run_.sector, {"replay", "hold", "", "", dir_}, index), run_);
    server_ = std::make_unique<Server>(channel_.get(), io_);
  }
  void TearDown() override {
    server_.reset();
    fs::remove_all(dir_);
  }
  unsigned short port() const { return server_->port(); }

  asio::io_context io_;
  std::string dir_;
  ReplayRun run_;
  std::unique_ptr<ReplayChannel> channel_;
  std::unique_ptr<Server> server_;
};

TEST_F(ReplayProtocol, HelloFirstThenTheFirstFrameAndTheState) {
  WsClient c(port());
  const json hello = c.read();
  EXPECT_EQ(hello["v"], kSchemaVersion);
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["mode"], "replay");
  EXPECT_EQ(hello["sector"]["routes"].size(), 3u);
  EXPECT_EQ(hello["sector"]["los_nm"], 3.0);
  EXPECT_EQ(hello["run"]["policy"], "hold");
  EXPECT_EQ(hello["aircraft_fields"][0], "id");
  ASSERT_EQ(hello["replay"].size(), 1u);
  EXPECT_EQ(hello["replay"][0]["last_step"], 3);
  EXPECT_EQ(hello["replay"][0]["loss_steps"], json::array({2}));
  const json frame = c.read();
  EXPECT_EQ(frame["type"], "frame");
  EXPECT_EQ(frame["step"], 0);
  EXPECT_EQ(frame["aircraft"].size(), 1u);
  const json state = c.read();
  EXPECT_EQ(state["type"], "replay_state");
  EXPECT_EQ(state["playing"], true);
}

TEST_F(ReplayProtocol, SeekShowsThatStepWithItsLossAndCounts) {
  WsClient c(port());
  c.read("hello");
  c.send(R"({"v":1,"type":"control","action":"pause"})");
  c.send(R"({"v":1,"type":"control","action":"seek","sim":0,"step":2})");
  json f;
  do f = c.read("frame"); while (f["step"] != 2);
  EXPECT_EQ(f["aircraft"].size(), 2u);
  EXPECT_EQ(f["counts"]["in_air"], 2);
  ASSERT_EQ(f["losses"].size(), 1u);
  EXPECT_EQ(f["losses"][0][0], 2);  // step, a, b
  EXPECT_EQ(f["losses"][0][1], 0);
  EXPECT_EQ(f["losses"][0][2], 1);
  EXPECT_EQ(f["counts"]["los"], 1);
  // Aircraft 0 flies at 400 kt TAS; its CAS at FL250 is well below.
  EXPECT_LT(f["aircraft"][0][4].get<double>(), 300.0);
  // A step past the end goes to the last one, as a slider would.
  c.send(R"({"v":1,"type":"control","action":"seek","sim":0,"step":99})");
  do f = c.read("frame"); while (f["step"] != 3);
  EXPECT_EQ(f["phase"], "finished");
  EXPECT_EQ(f["counts"]["exits"], 1);  // aircraft 0 exited at t = 36 s
}

TEST_F(ReplayProtocol, PlayAdvancesAtTheChosenSpeed) {
  WsClient c(port());
  c.read("hello");
  c.send(R"({"v":1,"type":"control","action":"speed","value":2000})");  // 12 s steps in 6 ms
  json s;
  do s = c.read("replay_state"); while (s["step"] != 3 || s["playing"] == true);
  EXPECT_EQ(s["speed"], 2000.0);
}

TEST_F(ReplayProtocol, EveryMalformedMessageClosesWithItsCodeAndTheServerGoesOn) {
  const std::vector<std::pair<std::string, int>> bad = {
      {"not json", 1008},
      {R"([1,2])", 1008},
      {R"({"v":2,"type":"control","action":"play"})", 1008},
      {R"({"v":1,"type":"command","action":"play"})", 1008},
      {R"({"v":1,"type":"control","action":"exec"})", 1008},
      {R"({"v":1,"type":"control","action":"play","extra":1})", 1008},
      {R"({"v":1,"type":"control","action":"speed","value":1e9})", 1008},
      {R"({"v":1,"type":"control","action":"speed","value":"fast"})", 1008},
      {R"({"v":1,"type":"control","action":"seek","sim":-1,"step":0})", 1008},
      {R"({"v":1,"type":"control","action":"seek","sim":7,"step":0})", 1008},
      {std::string(kMaxClientMessageBytes + 100, 'x'), 1009},
  };
  for (const auto& [text, code] : bad) {
    WsClient c(port());
    c.read("hello");
    c.send(text);
    EXPECT_EQ(c.close_code(), code) << text.substr(0, 60);
  }
  {
    WsClient c(port());
    c.read("hello");
    c.ws.binary(true);
    c.send("\x01\x02");
    EXPECT_EQ(c.close_code(), 1003);  // binary: unknown data
  }
  WsClient fine(port());
  EXPECT_EQ(fine.read()["type"], "hello");
  EXPECT_GE(get_stats(port())["bad_messages"].get<long>(), static_cast<long>(bad.size()));
}

TEST_F(ReplayProtocol, AMalformedFrameClosesTheConnection) {
  WsClient c(port());
  c.read("hello");
  // An unmasked frame with a reserved opcode (0x3), written under Beast's feet.
  const unsigned char frame[] = {0x83, 0x02, 'h', 'i'};
  asio::write(c.ws.next_layer(), asio::buffer(frame, sizeof frame));
  EXPECT_EQ(c.close_code(), 1002);  // protocol error
  WsClient fine(port());
  EXPECT_EQ(fine.read()["type"], "hello");
}

TEST_F(ReplayProtocol, MalformedHttpGets400AndTheServerGoesOn) {
  EXPECT_NE(raw_http(port(), "GARBAGE\r\n\r\n").find("400 Bad Request"), std::string::npos);
  EXPECT_NE(raw_http(port(), "GET / HTTP/1.1\r\nHost: x\r\nX: " + std::string(20000, 'a') + "\r\n\r\n").find("400"),
            std::string::npos);
  EXPECT_NE(raw_http(port(), "GET / HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n\r\nhello").find("400"), std::string::npos);
  EXPECT_NE(raw_http(port(), std::string("\0\xff\xfe\r\n\r\n", 7)).find("400"), std::string::npos);
  EXPECT_NE(raw_http(port(), "POST / HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").find("405"), std::string::npos);
  EXPECT_NE(raw_http(port(), "GET /../../etc/passwd HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").find("404"),
            std::string::npos);
  const std::string page = raw_http(port(), "GET / HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  EXPECT_NE(page.find("200 OK"), std::string::npos);
  EXPECT_NE(page.find("<canvas id=\"radar\""), std::string::npos);
  EXPECT_NE(page.find("Content-Security-Policy: default-src 'self'"), std::string::npos);
  EXPECT_GE(get_stats(port())["bad_requests"].get<long>(), 4);
}

TEST_F(ReplayProtocol, AnotherSitesPageCannotOpenTheWebSocket) {
  asio::io_context io;
  websocket::stream<tcp::socket> ws(io);
  ws.next_layer().connect({asio::ip::make_address("127.0.0.1"), port()});
  ws.set_option(websocket::stream_base::decorator(
      [](websocket::request_type& r) { r.set(http::field::origin, "http://evil.example"); }));
  beast::error_code ec;
  ws.handshake("127.0.0.1:" + std::to_string(port()), "/ws", ec);
  EXPECT_EQ(ec, websocket::error::upgrade_declined);
}

TEST_F(ReplayProtocol, AStuckClientLosesFramesNotTheOthers) {
  // A client that asks for frames and never reads: its receive buffer and
  // the server's send buffer fill, then its queue; older frames are dropped.
  WsClient stuck(port(), /*receive_buffer=*/4096);
  for (int i = 0; i < 20000; ++i) {
    stuck.send(R"({"v":1,"type":"control","action":"seek","sim":0,"step":)" + std::to_string(i % 4) + "}");
  }
  WsClient other(port());
  EXPECT_EQ(other.read()["type"], "hello");
  EXPECT_EQ(other.read()["type"], "frame");
  const json stats = get_stats(port());
  EXPECT_GT(stats["messages_dropped"].get<long>(), 1000);
  EXPECT_EQ(stats["websocket_clients"], 2);
}

TEST(LiveProtocol, TheLiveViewTakesNoCommands) {
  asio::io_context io;
  const auto sector = std::make_shared<const Sector>(load_scenario("B"));
  LiveChannel channel(hello_message(*sector, {"live", "da+do", "clean.xml", "lockstep", ""}, {}));
  Server server(&channel, io);
  WsClient c(server.port());
  const json hello = c.read();
  EXPECT_EQ(hello["mode"], "live");
  EXPECT_EQ(hello["replay"].size(), 0u);
  c.send(R"({"v":1,"type":"control","action":"play"})");
  EXPECT_EQ(c.close_code(), 1008);
}

TEST(ClientQueue, DropsTheOldestButNeverTheHello) {
  ClientQueue q(3);
  q.push(std::make_shared<const std::string>("hello"), false);
  for (int i = 0; i < 10; ++i) q.push(std::make_shared<const std::string>(std::to_string(i)));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 8);
  EXPECT_EQ(*q.front(), "hello");
  q.pop();
  EXPECT_EQ(*q.front(), "8");
}

TEST(Protocol, ControlsParse) {
  std::string error;
  auto c = parse_control(R"({"v":1,"type":"control","action":"seek","sim":2,"step":40})", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->action, Control::Action::kSeek);
  EXPECT_EQ(c->sim, 2);
  EXPECT_EQ(c->step, 40);
  EXPECT_FALSE(parse_control(R"({"v":1,"type":"control","action":"seek","sim":2})", error));
  EXPECT_NE(error.find("step"), std::string::npos);
  EXPECT_FALSE(parse_control(R"({"v":1,"type":"control","action":"speed","value":NaN})", error));
}

}  // namespace
}  // namespace atc::view
