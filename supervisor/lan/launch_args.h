#pragma once
/// @file
/// What a host launcher runs for a START request (idl/launch_request.idl):
/// the command line it builds itself from the request's typed fields and its
/// own configuration. Nothing here touches DDS or processes, so it is tested
/// directly (tests/runtime/launch_args_test.cc).
///   - the binary, --qos, --domain, --secure: the launcher's own;
///   - every file the process writes (its log, --stats, --trace): a name the
///     launcher derives from the simulation index, aircraft and incarnation,
///     in its run directory; a request names no output file;
///   - the scenario: a shipped case (A-D, steady:N[:LEN_NM]) or a plain file
///     name found in one of the launcher's scenario directories;
///   - the model: none (the shipped one) or a plain file name found in one
///     of its model directories (a link leading outside is refused);
///   - the policy: a known policy name; every number within its bounds and
///     finite; every enum one of its values.
/// Anything else is refused, with the reason and its kind (counted by the
/// launcher per kind).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "atc_msg/launch_request.h"

namespace atc {

/// The launcher's own settings that go into every command line it builds.
struct LauncherConfig {
  std::string sim_binary;
  std::string agent_binary;
  std::string qos;       // the launcher's profile
  int domain = 0;
  std::string keystore;  // empty: plain DDS
  std::filesystem::path run_dir;                     // where the process's output files go
  std::vector<std::filesystem::path> scenario_dirs;  // where a scenario file name is looked up
  std::vector<std::filesystem::path> model_dirs;     // where a model file name is looked up
};

/// Kinds of refusal, counted apart by the launcher.
enum class Refusal {
  kNone,
  kBadField,       // a number out of bounds, an enum out of range, a malformed name
  kNotAllowed,     // a scenario or model not in the launcher's directories, an unknown policy
  kNotYours,       // SIGNAL or RELEASE of a process another requester started
  kOverQuota,      // the requester runs its quota of processes here
  kAtCapacity,     // the host runs its capacity
  kStartFailed,    // the process could not be started
};
inline constexpr int kRefusalKinds = 7;
/// "bad field", "not allowed", ... for logs and the exit summary.
const char* refusal_name(Refusal r);

struct Verdict {
  Refusal refusal = Refusal::kNone;
  std::string reason;  // empty when accepted
  bool accepted() const { return refusal == Refusal::kNone; }
};

/// The command line to run and the file its output goes to.
struct LaunchCommand {
  std::vector<std::string> argv;  // argv[0] is the launcher's binary
  std::string log_file;           // in the run directory
};

/// Checks a START request and builds its command line into `out`.
Verdict build_launch_command(const msg::LaunchRequest& request, const LauncherConfig& config, LaunchCommand& out);

/// The signal number of a SIGNAL request's kind; nullopt for a value
/// outside the enum (a malformed sample).
std::optional<int> signal_number(msg::LaunchSignal kind);
/// The kind of a signal number a supervisor sends; nullopt if not allowed.
std::optional<msg::LaunchSignal> signal_kind(int signal_number);

/// "sim_0007": the stem of simulation 7's file names (the supervisor's too).
std::string simulation_stem(std::uint32_t simulation_index);

/// Process key of the simulator (agents use their aircraft id).
inline constexpr std::uint32_t kSimProcessKey = 0xFFFFFFFFu;

}  // namespace atc
