#include "supervisor/process/spawner_client.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "aircraft_agent/spawn_protocol.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"

namespace atc {
namespace {

// A spawner answers within milliseconds (one fork); this long means it is stuck.
constexpr int kReplyTimeoutMs = 30000;

}  // namespace

SpawnerClient::SpawnerClient(SpawnerConfig config) : config_(std::move(config)) {
  // The agents the spawner forks are re-parented to the nearest subreaper:
  // this process, so that they are its children as exec'd ones are.
  if (::prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) {
    throw std::runtime_error(std::string("cannot become a child subreaper for the agent spawner: ") + std::strerror(errno));
  }
  launch();
}

SpawnerClient::~SpawnerClient() {
  if (channel_ >= 0) ::close(channel_);  // the spawner reads the end and exits
  if (spawner_) spawner_->stop();
}

void SpawnerClient::log(const std::string& m) const { log_line(config_.who, m); }

void SpawnerClient::launch() {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0) {
    throw std::runtime_error(std::string("socketpair for the agent spawner: ") + std::strerror(errno));
  }
  std::vector<std::string> argv{config_.agent_binary, "--spawner-fd", "3"};
  argv.insert(argv.end(), config_.preload_args.begin(), config_.preload_args.end());
  argv.insert(argv.end(), config_.shown_args.begin(), config_.shown_args.end());
  try {
    spawner_ = std::make_unique<ChildProcess>(argv, config_.log_path, sv[1]);
  } catch (...) {
    ::close(sv[0]);
    ::close(sv[1]);
    throw;
  }
  ::close(sv[1]);
  channel_ = sv[0];
  log(fmt("agent spawner started (pid %d; its log %s)", static_cast<int>(spawner_->pid()), config_.log_path.c_str()));
}

void SpawnerClient::check() {
  if (spawner_ && spawner_->poll()) lost("ended");
}

void SpawnerClient::lost(const std::string& how) {
  ::close(channel_);
  channel_ = -1;
  const pid_t old = spawner_->pid();
  spawner_->stop();  // reaps it; SIGTERM first if it still runs
  const std::string status = spawner_->status()->describe();
  spawner_.reset();
  const std::string what = fmt("agent spawner (pid %d) %s: %s; the agents it started run on", static_cast<int>(old),
                               how.c_str(), status.c_str());
  if (restarts_ >= config_.max_restarts) {
    log(what + fmt("; it was restarted %d times already, agents are exec'd from now on", restarts_));
    return;
  }
  ++restarts_;
  log(what + fmt("; restarting it (restart %d of at most %d)", restarts_, config_.max_restarts));
  try {
    launch();
  } catch (const std::exception& e) {
    log(std::string("cannot restart the agent spawner: ") + e.what() + "; agents are exec'd from now on");
  }
}

std::unique_ptr<ChildProcess> SpawnerClient::start(const std::vector<std::string>& argv, const std::string& log_path) {
  check();
  while (spawner_) {
    const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) throw std::runtime_error("cannot open log " + log_path + ": " + std::strerror(errno));
    const spawn::Request request{next_id_++, argv};
    const std::string sent = spawn::send_message(channel_, spawn::encode(request), log_fd);
    ::close(log_fd);
    if (!sent.empty()) {
      lost("could not be sent a request (" + sent + ")");
      continue;
    }
    struct pollfd p {channel_, POLLIN, 0};
    int r = 0;
    do {
      r = ::poll(&p, 1, kReplyTimeoutMs);
    } while (r < 0 && errno == EINTR);
    if (r == 0) {
      lost(fmt("did not answer within %d s", kReplyTimeoutMs / 1000));
      continue;
    }
    // A reply is one short line: no 64 KB buffer for each agent started.
    const spawn::Received m = spawn::receive_message(channel_, spawn::kMaxReplyBytes);
    for (int fd : m.fds) ::close(fd);
    if (m.closed || !m.error.empty()) {
      lost(m.closed ? "ended before answering" : "could not be read (" + m.error + ")");
      continue;
    }
    spawn::Reply reply;
    if (const std::string why = spawn::decode_reply(m.bytes, reply); !why.empty()) {
      lost("answered with a malformed reply (" + why + ")");
      continue;
    }
    if (reply.id != request.id) {
      lost(fmt("answered request %llu, not %llu", static_cast<unsigned long long>(reply.id),
               static_cast<unsigned long long>(request.id)));
      continue;
    }
    if (!reply.ok()) throw std::runtime_error("the agent spawner refused to start " + argv.front() + ": " + reply.refused);
    // The spawner reaped the intermediate before answering: the agent is ours.
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(reply.pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
      throw std::runtime_error(fmt("the agent spawner started pid %d, which is not a child of this process (%s)",
                                   static_cast<int>(reply.pid), std::strerror(errno)));
    }
    return ChildProcess::adopt(reply.pid);
  }
  return std::make_unique<ChildProcess>(argv, log_path);
}

}  // namespace atc
