#pragma once
/// @file
/// The per-host launcher (atc_launcher): announces its host and capacity on
/// atc/host_announce every second, starts this build's airspace_sim and
/// aircraft_agent when a supervisor asks (atc/launch_request), reports what
/// became of them (atc/launch_status), and stops them when asked, when their
/// supervisor has been gone (no live request writer) for the orphan grace
/// (a partition shorter than that heals without losing them), or when it is
/// itself told to stop. It puts its own --qos and --domain into every command line it runs:
/// the profile names this host's interface, so it is the host's to choose.

#include <atomic>
#include <string>
#include <vector>

namespace atc {

struct LauncherOptions {
  std::string host;       // the name supervisors place processes by
  int capacity = 64;      // processes at once
  int domain = 0;
  std::string qos;        // this host's profile (resolved path)
  std::string keystore;            // --secure: DDS-Security keystore (empty: plain DDS)
  std::string log_dir;    // processes' output goes to files here
  std::vector<std::string> allowed_dirs;  // model and scenario directories a request may name (launch_args.h)
  double orphan_grace_s = 60.0;  // stop a gone supervisor's processes after this
  std::string sim_binary;    // default: this build's
  std::string agent_binary;
};

/// Runs until `stop`; 0 on a clean stop, 2 on a bad option (nothing started).
int run_launcher(const LauncherOptions& options, std::atomic<bool>& stop);

}  // namespace atc
