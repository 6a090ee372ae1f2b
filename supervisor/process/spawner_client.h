#pragma once
/// @file
/// Starting aircraft agents by fork from a pre-loaded spawner
/// (aircraft_agent/spawner.h) instead of by exec: the side of the
/// process that starts agents (the supervisor; a host launcher alike).
///
/// It makes this process a child subreaper, starts `aircraft_agent
/// --spawner-fd 3 ...` over a socketpair (the channel: inherited, never
/// named, so nobody else can send it requests), and on start() sends the
/// agent's command line and its log, gets the pid back, and returns the
/// agent as a ChildProcess: the spawner double-forks it so that it is
/// re-parented here, and this process waits for its exit, reads its rusage
/// and signals it by PID exactly as for an exec'd agent. Why not have the
/// spawner report exits instead: the agents then outlive the spawner, a
/// dead spawner loses no running agent, and no PID is signalled after
/// another process reaped it.
///
/// If the spawner dies it is said at once (check(), start()) and it is
/// restarted, at most `max_restarts` times in the client's life; after that
/// every agent is exec'd (ChildProcess), so the run goes on either way.

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "supervisor/process/child_process.h"

namespace atc {

struct SpawnerConfig {
  std::string agent_binary;               // the aircraft_agent that runs as the spawner
  std::vector<std::string> preload_args;  // scenario and policy options it loads at its start (may be empty)
  std::vector<std::string> shown_args;    // shown on its command line only (--domain N, as on an agent's)
  std::string log_path;                   // its own output
  std::string who = "supervisor";         // the name this process logs under
  int max_restarts = 3;
};

class SpawnerClient final {
 public:
  /// Starts the spawner. Throws std::runtime_error if it cannot.
  explicit SpawnerClient(SpawnerConfig config);
  /// Closes the channel (the spawner ends) and reaps it; agents go on.
  ~SpawnerClient();
  SpawnerClient(const SpawnerClient&) = delete;
  SpawnerClient& operator=(const SpawnerClient&) = delete;

  /// Starts the agent `argv` (argv[0] the agent program, the rest its
  /// options) with its output appended to `log_path`, forked from the
  /// spawner, or exec'd once the spawner is given up. Throws
  /// std::runtime_error (as ChildProcess does) if it cannot be started, or
  /// if the spawner refuses the request (saying why).
  std::unique_ptr<ChildProcess> start(const std::vector<std::string>& argv, const std::string& log_path);

  /// Notes a spawner that has ended (no blocking), says so and restarts it.
  void check();

  /// The spawner's pid; 0 once agents are exec'd.
  pid_t pid() const { return spawner_ ? spawner_->pid() : 0; }

 private:
  void launch();
  /// The spawner ended or stopped answering: said, and restarted or given up.
  void lost(const std::string& how);
  void log(const std::string& m) const;

  SpawnerConfig config_;
  std::unique_ptr<ChildProcess> spawner_;  // null once given up
  int channel_ = -1;                       // this end of the socketpair
  int restarts_ = 0;
  std::uint64_t next_id_ = 1;
};

}  // namespace atc
