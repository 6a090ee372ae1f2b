#pragma once
/// @file
/// The state file of a supervisor's output directory, `run_state.json`:
/// "running" (with the supervisor's pid and host) while a run goes, then
/// "finished", "failed" (with the reason) or "interrupted", whatever ended
/// the run (see run_supervisor). A supervisor that starts in a
/// directory whose file says "running" for a process that no longer exists
/// (a supervisor killed or a host restarted) marks that run interrupted in
/// `interrupted_runs.log`, moves its logs to `logs.interrupted.N/` and
/// starts afresh: nothing the old run wrote is overwritten or mixed in.
/// Result files are written atomically, so none is ever half-written.

#include <string>

namespace atc {

class RunStateFile final {
 public:
  /// Recovers an earlier run left "running" (see above), then marks this
  /// one running. Throws std::invalid_argument if a live supervisor owns
  /// the directory.
  explicit RunStateFile(std::string out_dir);
  /// Marks the run ended with the supervisor's exit code (0 finished, 130
  /// interrupted, else failed) and, for a failure, why. Never throws: a disk
  /// with no room for a new file gets the state written in place; if even
  /// that fails, the error is logged (the next run then reports this one
  /// interrupted, which is the truth as far as the directory can tell).
  void finish(int exit_code, const std::string& reason = "");
  /// What recovery did ("" if there was nothing to recover).
  const std::string& recovered() const { return recovered_; }

 private:
  std::string out_dir_;
  std::string recovered_;
  std::string started_;
};

}  // namespace atc
