#pragma once
/// @file
/// A child process the supervisor (or a host launcher) started: by PID, with
/// its stdout and stderr appended to a log file, and set to receive SIGTERM
/// if its parent dies, so no run leaves orphans even when the parent is
/// killed. Only processes started here are ever signalled.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace atc {

/// How a child ended.
struct ExitStatus {
  int code = 0;    // exit code, valid when signal == 0
  int signal = 0;  // terminating signal, 0 if it exited
  long max_rss_kb = 0;  // peak resident set size (getrusage ru_maxrss)
  bool ok() const { return signal == 0 && code == 0; }
  std::string describe() const;
};

/// An executable of this build tree: `relative` to the build directory of
/// the running program (build/<dir>/<program> -> build/<relative>).
std::string build_executable(const std::string& relative);

class ChildProcess final {
 public:
  /// Starts `argv[0]` with `argv`, output appended to `log_path`. Throws
  /// std::runtime_error naming the program if it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  /// Terminates (SIGTERM, then SIGKILL after 2 s) and reaps a child still running.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const { return !status_.has_value(); }
  const std::optional<ExitStatus>& status() const { return status_; }

  /// Reaps the child if it has exited (no blocking). True when it has ended.
  bool poll();
  /// Sends `sig` if the child is still running.
  void signal(int sig) const;
  /// SIGTERM, wait up to `grace`, then SIGKILL; reaps it.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

 private:
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

}  // namespace atc
