#pragma once
/// @file
/// A process the supervisor started for a run, on this host (ChildProcess)
/// or on another through that host's launcher (RemoteProcess): the one
/// interface the supervision loop and the fault injectors use.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>

namespace atc {

/// How a process ended.
struct ExitStatus {
  int code = 0;    // exit code, valid when signal == 0
  int signal = 0;  // terminating signal, 0 if it exited
  long max_rss_kb = 0;  // peak resident set size (getrusage ru_maxrss)
  double cpu_ms = 0.0;  // user + system CPU time the process used
  std::string note;     // why, when not the process itself (its host was lost)
  bool ok() const { return signal == 0 && code == 0 && note.empty(); }
  std::string describe() const;
};

class ManagedProcess {
 public:
  virtual ~ManagedProcess() = default;
  /// Process id on its host; 0 while a remote start is not yet confirmed.
  virtual pid_t pid() const = 0;
  /// Host it runs on ("" for this host).
  virtual std::string host() const = 0;
  bool running() const { return !status().has_value(); }
  virtual const std::optional<ExitStatus>& status() const = 0;
  /// Notes an end that happened (no blocking). True when it has ended.
  virtual bool poll() = 0;
  /// Sends `sig` if it is still running.
  virtual void signal(int sig) const = 0;
  /// SIGTERM, wait up to `grace`, then SIGKILL; true end noted.
  virtual void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000)) = 0;
};

}  // namespace atc
