#pragma once
/// @file
/// A child process the supervisor (or a host launcher) started: by PID, with
/// its stdout and stderr appended to a log file, and set to receive SIGTERM
/// if its parent dies, so no run leaves orphans even when the parent is
/// killed. Only processes started here are ever signalled.

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "supervisor/process/managed_process.h"

namespace atc {

/// A sibling program of the running one: installed, in the same bin/
/// directory (<prefix>/bin/<name of relative>); in a build tree, `relative`
/// to the build directory (build/<dir>/<program> -> build/<relative>).
std::string build_executable(const std::string& relative);

class ChildProcess final : public ManagedProcess {
 public:
  /// Starts `argv[0]` with `argv`, output appended to `log_path`; `pass_fd`
  /// (if >= 0) is the child's descriptor 3, the only one it inherits past
  /// stderr. Throws std::runtime_error naming the program if it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path, int pass_fd = -1);
  /// Takes charge of `pid`, already a child of this process (an agent a
  /// spawner forked and this subreaper adopted, spawner_client.h).
  static std::unique_ptr<ChildProcess> adopt(pid_t pid);
  /// Terminates (SIGTERM, then SIGKILL after 2 s) and reaps a child still running.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const override { return pid_; }
  std::string host() const override { return ""; }
  const std::optional<ExitStatus>& status() const override { return status_; }

  /// Reaps the child if it has exited (no blocking). True when it has ended.
  bool poll() override;
  /// Sends `sig` if the child is still running.
  void signal(int sig) const override;
  /// SIGTERM, wait up to `grace`, then SIGKILL; reaps it.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000)) override;

 private:
  explicit ChildProcess(pid_t adopted) : pid_(adopted) {}
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

}  // namespace atc
