#include "aircraft_agent/spawner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "aircraft_agent/agent_command_line.h"
#include "aircraft_agent/process_title.h"
#include "aircraft_agent/spawn_protocol.h"
#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"

namespace atc {
namespace {

constexpr const char* kWho = "agent spawner";
constexpr const char* kSpawnerFdOption = "--spawner-fd";
// Room for an agent's command line as its title (process_title.h): one
// page, all the kernel shows of a title anyway.
constexpr std::size_t kTitleRoom = 4096;
constexpr const char* kTitleRoomVar = "ATC_SPAWNER_TITLE_ROOM";
constexpr const char* kBindNowVar = "LD_BIND_NOW";
constexpr const char* kBoundBySpawner = "atc-spawner";  // its value when set here, so that it is unset for the agents

/// Threads of this process (/proc/self/status), -1 if it cannot tell.
int thread_count() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Threads:", 0) == 0) return std::atoi(line.c_str() + 8);
  }
  return -1;
}

void close_all(const std::vector<int>& fds) {
  for (int fd : fds) ::close(fd);
}

/// The forked agent, from its birth to its end: it waits for the spawner's
/// word that its parent knows its pid, then runs as an exec'd agent does.
[[noreturn]] void become_agent(int control_fd, int go_fd, int log_fd, pid_t adopter, const AgentOptions& o,
                               const std::vector<std::string>& argv, const ProcessTitle& title,
                               const AgentPreload& preload) {
  ::close(control_fd);  // the channel is the spawner's and its parent's only
  char go = 0;
  ssize_t n = -1;
  do {
    n = ::read(go_fd, &go, 1);
  } while (n < 0 && errno == EINTR);
  ::dup2(log_fd, STDOUT_FILENO);
  ::dup2(log_fd, STDERR_FILENO);
  const std::string who = "aircraft_agent " + std::to_string(o.aircraft) + "." + std::to_string(o.incarnation);
  if (n != 1) {
    log_line(who, "its spawner ended before this agent's pid reached the spawner's parent; exit " +
                      std::to_string(kSpawnerGoneExitCode) + " (for a replacement)");
    wire::exit_without_goodbye(kSpawnerGoneExitCode);
  }
  // As ChildProcess sets for an exec'd agent: SIGTERM when the parent dies.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != adopter) {
    log_line(who, fmt("not adopted by the spawner's parent (pid %d; its parent is pid %d): the process that starts the "
                      "spawner must be a child subreaper (PR_SET_CHILD_SUBREAPER), or it has died",
                      static_cast<int>(adopter), static_cast<int>(::getppid())));
    wire::exit_without_goodbye(1);
  }
  ::close_range(3, ~0U, 0);  // nothing of the spawner's: only stdin (/dev/null), stdout, stderr
  title.set(argv);
  wire::exit_without_goodbye(agent_main(o, &preload));
}

class Spawner final {
 public:
  Spawner(int control_fd, const ProcessTitle& title) : fd_(control_fd), adopter_(::getppid()), title_(title) {}

  /// Loads the parts for these options now (before any request). Throws.
  void preload(const ScenarioChoice& scenario, const PolicyOptions& policy) {
    AgentPreload p = load_agent_preload(scenario, policy);
    preloads_.emplace(p.key, std::move(p));
  }

  int run() {
    log_line(kWho, fmt("ready (pid %d, parent %d, %d thread%s, %zu scenario/policy pre-loaded)", static_cast<int>(::getpid()),
                       static_cast<int>(adopter_), thread_count(), thread_count() == 1 ? "" : "s", preloads_.size()));
    for (;;) {
      spawn::Received m = spawn::receive_message(fd_);
      if (m.closed) {
        log_line(kWho, fmt("channel closed by its parent after %ld agents; ending", forked_));
        return 0;
      }
      spawn::Reply reply;
      std::string why = handle(m, reply);
      close_all(m.fds);
      if (!why.empty()) {
        log_line(kWho, "refused a request: " + why);
        reply.pid = 0;
        reply.refused = why;
        if (const std::string e = spawn::send_message(fd_, spawn::encode(reply)); !e.empty()) {
          log_line(kWho, "cannot answer: " + e + "; ending");
          return 0;
        }
      }
    }
  }

 private:
  /// Answers one request (a started reply is sent here); "" or why it is refused.
  std::string handle(const spawn::Received& m, spawn::Reply& reply) {
    if (!m.error.empty()) return m.error;
    spawn::Request r;
    if (std::string why = spawn::decode_request(m.bytes, r); !why.empty()) return why;
    reply.id = r.id;
    if (m.fds.size() != 1) {
      return fmt("request %llu: %zu descriptors attached, exactly one expected (the agent's log)",
                 static_cast<unsigned long long>(r.id), m.fds.size());
    }
    const int log_fd = m.fds.front();
    const int flags = ::fcntl(log_fd, F_GETFL);
    if (flags < 0 || (flags & O_ACCMODE) == O_RDONLY) {
      return fmt("request %llu: the attached descriptor is not open for writing", static_cast<unsigned long long>(r.id));
    }
    AgentOptions o;
    std::string qos;
    try {
      CLI::App app{"aircraft_agent"};
      add_agent_options(app, o, qos);
      std::vector<const char*> args;
      for (const std::string& a : r.argv) args.push_back(a.c_str());
      app.parse(static_cast<int>(args.size()), args.data());
    } catch (const CLI::ParseError& e) {
      return fmt("request %llu: bad agent command line: %s", static_cast<unsigned long long>(r.id),
                 e.get_exit_code() == 0 ? "help asked" : e.what());
    }
    o.qos = wire::resolve_qos_profile(qos);
    const AgentPreload* preload = nullptr;
    try {
      preload = &preload_for(o);
    } catch (const std::exception& e) {
      return fmt("request %llu: cannot load the agent's scenario or policy: %s", static_cast<unsigned long long>(r.id),
                 e.what());
    }
    // The QoS file parsed once, here, into Fast DDS's profile registry,
    // which every forked agent inherits: its participant then skips the
    // parse (start CPU 0.54-0.60x exec before, 0.49x after, README). The
    // parse starts no thread (checked next), and no participant, transport
    // or DDS thread exists before the fork.
    try {
      wire::load_qos_profile(o.qos);
    } catch (const std::exception& e) {
      return fmt("request %llu: %s", static_cast<unsigned long long>(r.id), e.what());
    }
    // Fast DDS's threads (or any) must not exist at a fork: a lock one of
    // them held would stay locked in the child for ever.
    if (const int threads = thread_count(); threads != 1) {
      return fmt("request %llu: this spawner has %d threads, forking it is unsafe", static_cast<unsigned long long>(r.id),
                 threads);
    }
    return fork_agent(r, o, log_fd, *preload, reply);
  }

  const AgentPreload& preload_for(const AgentOptions& o) {
    const std::string key = preload_key(o.scenario, o.policy);
    auto it = preloads_.find(key);
    if (it == preloads_.end()) {
      log_line(kWho, "loading the scenario and policy of a request (not pre-loaded)");
      it = preloads_.emplace(key, load_agent_preload(o.scenario, o.policy)).first;
    }
    return it->second;
  }

  std::string fork_agent(const spawn::Request& r, const AgentOptions& o, int log_fd, const AgentPreload& preload,
                         spawn::Reply& reply) {
    int pid_pipe[2], go_pipe[2];
    if (::pipe2(pid_pipe, O_CLOEXEC) != 0) return std::string("pipe: ") + std::strerror(errno);
    if (::pipe2(go_pipe, O_CLOEXEC) != 0) {
      ::close(pid_pipe[0]);
      ::close(pid_pipe[1]);
      return std::string("pipe: ") + std::strerror(errno);
    }
    std::fflush(nullptr);  // nothing buffered here is written twice by a child
    const pid_t middle = ::fork();
    if (middle == 0) {
      // The intermediate: forks the agent, says its pid, exits, so that the
      // agent is re-parented to the spawner's parent (the subreaper).
      ::close(pid_pipe[0]);
      ::close(go_pipe[1]);
      const pid_t agent = ::fork();
      if (agent == 0) {
        ::close(pid_pipe[1]);
        become_agent(fd_, go_pipe[0], log_fd, adopter_, o, r.argv, title_, preload);
      }
      const ssize_t w = ::write(pid_pipe[1], &agent, sizeof agent);
      ::_exit(w == sizeof agent && agent > 0 ? 0 : 1);
    }
    ::close(pid_pipe[1]);
    ::close(go_pipe[0]);
    pid_t agent = -1;
    if (middle > 0) {
      ssize_t n = -1;
      do {
        n = ::read(pid_pipe[0], &agent, sizeof agent);
      } while (n < 0 && errno == EINTR);
      if (n != sizeof agent) agent = -1;
      int st = 0;
      while (::waitpid(middle, &st, 0) < 0 && errno == EINTR) {
      }
    }
    ::close(pid_pipe[0]);
    if (agent <= 0) {
      ::close(go_pipe[1]);  // an agent there may be: it reads the end and exits
      return fmt("request %llu: fork failed: %s", static_cast<unsigned long long>(r.id), std::strerror(errno));
    }
    // The intermediate has been reaped: the agent is the parent's child now.
    ++forked_;
    log_line(kWho, fmt("forked agent %u.%u, pid %d, from 1 thread (request %llu)", o.aircraft, o.incarnation,
                       static_cast<int>(agent), static_cast<unsigned long long>(r.id)));
    reply.pid = agent;
    const std::string sent = spawn::send_message(fd_, spawn::encode(reply));
    if (sent.empty()) {
      const char go = 'g';
      if (::write(go_pipe[1], &go, 1) != 1) log_line(kWho, fmt("cannot release agent pid %d", static_cast<int>(agent)));
    } else {
      log_line(kWho, "cannot answer: " + sent + fmt("; agent pid %d is not released (it exits)", static_cast<int>(agent)));
    }
    ::close(go_pipe[1]);
    return "";
  }

  int fd_;
  pid_t adopter_;  // the spawner's parent, which adopts every agent
  const ProcessTitle& title_;
  std::map<std::string, AgentPreload> preloads_;  // by preload_key
  long forked_ = 0;
};

}  // namespace

bool is_spawner_command_line(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], kSpawnerFdOption, std::strlen(kSpawnerFdOption)) == 0) return true;
  }
  return false;
}

int spawner_main(int argc, char** argv) {
  const ProcessTitle title(argc, argv);  // first: before anything keeps a pointer into the environment
  // Once more, if too little room for an agent's command line or if
  // symbols are bound lazily. With LD_BIND_NOW the dynamic linker binds
  // every library's symbols here, once, and an agent forked from here
  // binds none of its own: 1.7 ms of an agent's start CPU (17.5 -> 15.8 ms,
  // case B, AMD EPYC Zen 5), spent on symbol lookups and page faults on GOT pages.
  if (std::getenv(kTitleRoomVar) == nullptr && (title.capacity() < kTitleRoom || std::getenv(kBindNowVar) == nullptr)) {
    ::setenv(kTitleRoomVar, std::string(kTitleRoom, '.').c_str(), 1);
    if (std::getenv(kBindNowVar) == nullptr) ::setenv(kBindNowVar, kBoundBySpawner, 1);
    // By its own path, not /proc/self/exe: the process name (comm) is the
    // file's name, and must stay aircraft_agent.
    std::error_code ec;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    ::execv(self.c_str(), argv);
    log_line(kWho, std::string("cannot re-exec itself: ") + std::strerror(errno));
    return 1;
  }
  ::unsetenv(kTitleRoomVar);  // not for the agents
  if (const char* v = std::getenv(kBindNowVar); v != nullptr && std::strcmp(v, kBoundBySpawner) == 0) ::unsetenv(kBindNowVar);
  int fd = -1;
  int domain = 0;
  ScenarioChoice scenario;
  PolicyOptions policy;
  CLI::App app{"aircraft_agent --spawner-fd FD: forks pre-loaded agents on request (aircraft_agent/spawner.h)"};
  app.add_option(kSpawnerFdOption, fd, "The socket (SOCK_SEQPACKET) of the requests, inherited from the parent")
      ->required()
      ->check(CLI::Range(3, 1 << 20));
  add_scenario_options(app, scenario, false);
  add_policy_options(app, policy, false);
  wire::add_domain_option(app, domain);
  add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  int type = 0;
  socklen_t len = sizeof type;
  if (::getsockopt(fd, SOL_SOCKET, SO_TYPE, &type, &len) != 0 || type != SOCK_SEQPACKET) {
    log_line(kWho, fmt("--spawner-fd %d is not an inherited SOCK_SEQPACKET socket", fd));
    return 2;
  }
  ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  Spawner spawner(fd, title);
  if (!scenario.scenario.empty()) {
    try {
      spawner.preload(scenario, policy);
    } catch (const std::exception& e) {
      log_line(kWho, std::string("cannot pre-load: ") + e.what());
      return 2;
    }
  }
  return spawner.run();
}

}  // namespace atc
