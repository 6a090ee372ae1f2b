#pragma once
/// @file
/// The per-host launcher (atc_launcher): announces its host, capacity and
/// per-supervisor quota on atc/host_announce every second, starts this
/// build's airspace_sim and aircraft_agent when a supervisor asks
/// (atc/launch_request), reports what became of them (atc/launch_status),
/// and stops them when asked, when their supervisor has been gone for the
/// orphan grace (all request writers out of liveliness, or its own request
/// writer gone from discovery) (a partition shorter than that heals without losing them),
/// or when it is itself told to stop.
///
/// Requests are typed (idl/launch_request.idl); the launcher builds every
/// command line itself from its own configuration (launch_args.h): its
/// binaries, its profile (which names this host's interface), its domain,
/// its keystore, its log directory, its scenario and model directories.
///
/// Per-supervisor accounting. A requester is the participant that wrote the
/// request (its GUID prefix); its principal is, with DDS-Security, the
/// subject of its authenticated certificate, plain, the participant itself.
///   - processes are keyed by (requester, process key): another requester's
///     START for the same key starts a process of its own, it never replaces
///     one; SIGNAL and RELEASE touch only the requester's own processes;
///   - each requester's files of run R go to a directory of its own
///     (run_R for the first one, run_R.HASH for others);
///   - one principal runs at most `quota` processes here at once (default:
///     half the capacity, rounded up), all together at most `capacity`; so
///     no single identity can take the whole host.
/// Each START (requester, key, run, incarnation) is handled once, started or
/// refused (start_ledger.h): a re-matched writer's history or a replay
/// starts nothing; the count of repeats is logged at exit.
/// Every refusal is counted by kind (launch_args.h), logged, answered on
/// atc/launch_status with the reason and the running total, and summed up
/// when the launcher stops ("refused N requests: ...").

#include <atomic>
#include <string>
#include <vector>

namespace atc {

struct LauncherOptions {
  std::string host;       // the name supervisors place processes by
  int capacity = 64;      // processes at once
  int quota = 0;          // processes at once of one supervisor identity; 0: (capacity + 1) / 2
  int domain = 0;
  std::string qos;        // this host's profile (resolved path)
  std::string keystore;            // --secure: DDS-Security keystore (empty: plain DDS)
  std::string log_dir;    // processes' output goes to files here
  std::vector<std::string> scenario_dirs;  // scenario files a request may name (besides the shipped ones)
  std::vector<std::string> model_dirs;     // model files a request may name (besides the shipped ones)
  double orphan_grace_s = 60.0;  // stop a gone supervisor's processes after this
  std::string sim_binary;    // default: this build's
  std::string agent_binary;
};

/// Runs until `stop`; 0 on a clean stop, 2 on a bad option (nothing started).
int run_launcher(const LauncherOptions& options, std::atomic<bool>& stop);

}  // namespace atc
