#pragma once
/// @file
/// The agent spawner: the aircraft_agent program started once per run as
///
///   aircraft_agent --spawner-fd FD [scenario options] [policy options] [--data-dir DIR] [--domain N]
///
/// by the process that starts agents (its parent: the supervisor or a host
/// launcher, supervisor/process/spawner_client.h). It loads the libraries,
/// the scenario and the policy's model (the options given; others on the
/// first request that names them), creates no DDS entity and starts no
/// thread. For each request on FD (spawn_protocol.h) it forks the agent:
/// the child takes the request's options as an exec'd agent would, creates
/// its participant and runs as one; the weights stay shared copy-on-write.
///
/// The agent is forked twice over (spawner -> intermediate -> agent) and
/// the intermediate exits at once, so the agent is re-parented to the
/// spawner's parent, which must be a child subreaper (PR_SET_CHILD_SUBREAPER):
/// the agent is then that process's own child, as an exec'd one is. It waits
/// its exit, gets its rusage, signals it by PID with no reuse race, and the
/// agent outlives the spawner. An agent runs only once its spawner has sent
/// its pid back (else its parent would not know it): it exits 5 if the
/// spawner dies in between.
///
/// --domain is not used: it shows on the command line, as on an agent's.
/// The spawner ends when FD is closed (its parent is done or gone), or on
/// SIGTERM.

namespace atc {

/// Whether argv asks for the spawner (an --spawner-fd argument).
bool is_spawner_command_line(int argc, char** argv);

/// The spawner's main(); returns its exit code (0 channel closed, 2 bad
/// options or preload).
int spawner_main(int argc, char** argv);

/// Exit code of an agent whose spawner ended before releasing it.
inline constexpr int kSpawnerGoneExitCode = 5;

}  // namespace atc
