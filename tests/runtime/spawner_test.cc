// The agent spawner's message format, and a real spawner process
// (aircraft_agent --spawner-fd) refusing malformed requests with a clear
// error, staying up, and forking an agent that becomes this process's child.

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <thread>

#include "aircraft_agent/spawn_protocol.h"
#include "supervisor/process/child_process.h"
#include "supervisor/process/spawner_client.h"

namespace atc {
namespace {

constexpr int kDomain = 89;  // the forked agent's (tests.domains_unique)

using spawn::Reply;
using spawn::Request;

TEST(SpawnProtocol, RequestRoundTrip) {
  const Request r{42, {"/bin/aircraft_agent", "--aircraft-id", "7", "", "x y"}};
  Request back;
  ASSERT_EQ(spawn::decode_request(spawn::encode(r), back), "");
  EXPECT_EQ(back.id, 42u);
  EXPECT_EQ(back.argv, r.argv);
}

TEST(SpawnProtocol, ReplyRoundTrip) {
  Reply back;
  ASSERT_EQ(spawn::decode_reply(spawn::encode(Reply{3, 1234, ""}), back), "");
  EXPECT_TRUE(back.ok());
  EXPECT_EQ(back.pid, 1234);
  ASSERT_EQ(spawn::decode_reply(spawn::encode(Reply{4, 0, "bad\nthing"}), back), "");
  EXPECT_EQ(back.id, 4u);
  EXPECT_EQ(back.refused, "bad thing");  // one line
}

TEST(SpawnProtocol, MalformedRequestsSayWhatIsWrong) {
  Request r;
  using namespace std::string_literals;
  EXPECT_NE(spawn::decode_request("hello", r).find("not a spawn request"), std::string::npos);
  EXPECT_NE(spawn::decode_request("spawn x\na\0"s, r).find("decimal id"), std::string::npos);
  EXPECT_NE(spawn::decode_request("spawn 1 a\0"s, r).find("decimal id"), std::string::npos);
  EXPECT_NE(spawn::decode_request("spawn 1\n", r).find("no command line"), std::string::npos);
  EXPECT_NE(spawn::decode_request("spawn 1\nagent", r).find("not ended by a NUL"), std::string::npos);
  EXPECT_NE(spawn::decode_request("spawn 1\n\0a\0"s, r).find("empty program name"), std::string::npos);
  std::string many = "spawn 1\n";
  for (std::size_t i = 0; i <= spawn::kMaxArgs; ++i) many += "a"s + '\0';
  EXPECT_NE(spawn::decode_request(many, r).find("more than"), std::string::npos);
  EXPECT_NE(spawn::decode_request(std::string(spawn::kMaxMessageBytes + 1, 'a'), r).find("limit"), std::string::npos);
  EXPECT_TRUE(r.argv.empty());  // untouched
}

TEST(SpawnProtocol, MalformedRepliesAreRefused) {
  Reply r;
  EXPECT_NE(spawn::decode_reply("started 1 2", r), "");    // no newline
  EXPECT_NE(spawn::decode_reply("started 1 0\n", r), "");  // pid 0
  EXPECT_NE(spawn::decode_reply("started 1 -3\n", r), "");
  EXPECT_NE(spawn::decode_reply("started 1 2 3\n", r), "");
  EXPECT_NE(spawn::decode_reply("refused 1 \n", r), "");  // no reason
  EXPECT_NE(spawn::decode_reply("ok\n", r), "");
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A real spawner on a socketpair this test holds, as SpawnerClient starts it.
class RealSpawner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "spawner_test_" + std::to_string(::getpid());
    ::mkdir(dir_.c_str(), 0755);
    int sv[2];
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv), 0);
    spawner_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{build_executable("aircraft_agent/aircraft_agent"), "--spawner-fd", "3", "--case", "B",
                                 "--policy", "hold"},
        dir_ + "/spawner.log", sv[1]);
    ::close(sv[1]);
    fd_ = sv[0];
  }
  void TearDown() override {
    ::close(fd_);
    spawner_->stop();
    std::string cmd = "rm -rf '" + dir_ + "'";
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << cmd;
  }
  /// Sends `bytes` with `fds` attached, returns the reply.
  Reply ask(const std::string& bytes, std::vector<int> fds) {
    struct iovec io {const_cast<char*>(bytes.data()), bytes.size()};
    struct msghdr m {};
    m.msg_iov = &io;
    m.msg_iovlen = 1;
    alignas(struct cmsghdr) char control[CMSG_SPACE(4 * sizeof(int))] = {};
    if (!fds.empty()) {
      m.msg_control = control;
      m.msg_controllen = CMSG_SPACE(fds.size() * sizeof(int));
      struct cmsghdr* c = CMSG_FIRSTHDR(&m);
      c->cmsg_level = SOL_SOCKET;
      c->cmsg_type = SCM_RIGHTS;
      c->cmsg_len = CMSG_LEN(fds.size() * sizeof(int));
      std::memcpy(CMSG_DATA(c), fds.data(), fds.size() * sizeof(int));
    }
    EXPECT_EQ(::sendmsg(fd_, &m, MSG_NOSIGNAL), static_cast<ssize_t>(bytes.size()));
    const spawn::Received got = spawn::receive_message(fd_);
    Reply r;
    EXPECT_FALSE(got.closed) << "the spawner ended; its log: " << read_file(dir_ + "/spawner.log");
    EXPECT_EQ(spawn::decode_reply(got.bytes, r), "") << got.bytes;
    return r;
  }
  int log_fd() { return ::open((dir_ + "/agent.log").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644); }

  std::string dir_;
  std::unique_ptr<ChildProcess> spawner_;
  int fd_ = -1;
};

TEST_F(RealSpawner, RefusesMalformedRequestsAndStaysUp) {
  using namespace std::string_literals;
  const int log = log_fd();
  const int readonly = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const std::string agent = "aircraft_agent\0--aircraft-id\0003\0--run-id\0001\0--case\0B\0--policy\0hold\0"s;
  struct Case {
    std::string bytes;
    std::vector<int> fds;
    std::string says;
  };
  const std::vector<Case> cases{
      {"GET / HTTP/1.0\r\n", {log}, "not a spawn request"},
      {"spawn 7\n" + agent, {}, "0 descriptors attached, exactly one expected"},
      {"spawn 8\n" + agent, {log, log}, "2 descriptors attached"},
      {"spawn 9\n" + agent, {readonly}, "not open for writing"},
      {"spawn 10\naircraft_agent\0--aircraft-id\0003\0--bogus\0"s, {log}, "bad agent command line"},
      {"spawn 11\naircraft_agent\0--aircraft-id\0003\0--case\0B\0--policy\0hold\0"s, {log}, "--run-id is required"},
      {"spawn 12\n" + agent.substr(0, agent.size() - 1), {log}, "not ended by a NUL"},
      {"spawn 13\naircraft_agent\0--aircraft-id\0003\0--run-id\0001\0--case\0nowhere.scn\0--policy\0hold\0"s, {log},
       "cannot load the agent's scenario"},
      // The spawner parses the QoS file before the fork (once a file): a
      // missing one is refused there, not left to fail in the agent.
      {"spawn 14\n" + agent + "--qos\0/nonexistent/atc_qos.xml\0"s, {log}, "QoS profile /nonexistent/atc_qos.xml: no such file"},
  };
  for (const Case& c : cases) {
    const Reply r = ask(c.bytes, c.fds);
    EXPECT_FALSE(r.ok()) << c.bytes;
    EXPECT_NE(r.refused.find(c.says), std::string::npos) << "asked " << c.says << ", got: " << r.refused;
  }
  ::close(log);
  ::close(readonly);
  EXPECT_TRUE(spawner_->running() && !spawner_->poll()) << read_file(dir_ + "/spawner.log");
  const std::string said = read_file(dir_ + "/spawner.log");
  EXPECT_NE(said.find("ready (pid"), std::string::npos) << said;
  EXPECT_NE(said.find(", 1 thread,"), std::string::npos) << said;  // no DDS thread, none at all
  EXPECT_NE(said.find("refused a request: not a spawn request"), std::string::npos) << said;
}

// A well-formed request through SpawnerClient (this process the subreaper):
// the agent is forked, adopted (its exit is waited here), shows its own
// command line, and runs as an exec'd one: with no simulator it leaves with
// exit 4 after its first-sweep timeout.
TEST(SpawnerClientTest, ForkedAgentIsThisProcessesChild) {
  const std::string dir = ::testing::TempDir() + "spawner_client_test_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  const std::string agent = build_executable("aircraft_agent/aircraft_agent");
  const std::vector<std::string> preload{"--case", "B", "--policy", "hold"};
  std::unique_ptr<ManagedProcess> p;
  {
    SpawnerClient client({.agent_binary = agent, .preload_args = preload, .shown_args = {"--domain", std::to_string(kDomain)},
                          .log_path = dir + "/spawner.log", .who = "spawner_test"});
    ASSERT_GT(client.pid(), 0);
    p = client.start({agent, "--aircraft-id", "5", "--run-id", "1", "--case", "B", "--policy", "hold", "--domain", std::to_string(kDomain),
                      "--first-sweep-timeout", "1"},
                     dir + "/agents.log");
    ASSERT_GT(p->pid(), 0);
    std::string cmdline;
    for (int i = 0; i < 100 && cmdline.find("--aircraft-id") == std::string::npos; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      cmdline = read_file("/proc/" + std::to_string(p->pid()) + "/cmdline");
    }
    EXPECT_EQ(cmdline.rfind(agent + " --aircraft-id 5 --run-id 1 --case B", 0), 0u) << cmdline;
  }  // the spawner ends here; the agent runs on
  for (int i = 0; i < 200 && !p->poll(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(p->status().has_value()) << "the forked agent did not end";
  EXPECT_EQ(p->status()->code, 4) << p->status()->describe() << "; " << read_file(dir + "/agents.log");
  EXPECT_GT(p->status()->cpu_ms, 0.0);
  const std::string said = read_file(dir + "/agents.log");
  EXPECT_NE(said.find("aircraft_agent 5.0: started (pid " + std::to_string(p->pid())), std::string::npos) << said;
  EXPECT_NE(said.find("no radar sweep from the simulator within"), std::string::npos) << said;
  EXPECT_NE(read_file(dir + "/spawner.log").find("forked agent 5.0, pid " + std::to_string(p->pid()) + ", from 1 thread"),
            std::string::npos);
  std::string cmd = "rm -rf '" + dir + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace atc
