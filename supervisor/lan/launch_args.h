#pragma once
/// @file
/// What a host launcher runs for a launch request: the request's arguments
/// checked against an allow-list of options and rewritten by the launcher's
/// own configuration. Nothing here touches DDS or processes, so it is tested
/// directly.
///   - --qos, --domain, --secure: the launcher's own, whatever the request says;
///   - --stats, --trace (files the process writes): into the launcher's run
///     directory, under the request's file name;
///   - --model, --case FILE, --data-dir (files it reads): only inside the
///     launcher's allowed directories (a shipped case A-D or steady:N is no file);
///   - every other option must be one the programs take from a supervisor,
///     in the form `--option value`; `--option=value` and anything else is
///     refused with the reason.

#include <filesystem>
#include <string>
#include <vector>

namespace atc {

struct LaunchArgPolicy {
  std::string qos;       // the launcher's profile
  int domain = 0;
  std::string keystore;  // empty: plain DDS
  std::filesystem::path run_dir;                  // where the process's output files go
  std::vector<std::filesystem::path> allowed_dirs;  // model and scenario directories
};

/// Checks `args` (argv[1..] of a request). Returns "" and the argument list
/// to run in `out`, or the reason for refusing the request.
std::string vet_launch_args(const std::vector<std::string>& args, const LaunchArgPolicy& policy, std::vector<std::string>& out);

}  // namespace atc
