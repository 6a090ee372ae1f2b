#pragma once
/// @file
/// The aircraft_agent command line, read in one place: by main() for an
/// exec'd agent, and by the spawner (spawner.h) for each agent it
/// forks, so both take the same options the same way.

#include <CLI/CLI.hpp>
#include <string>

#include "aircraft_agent/agent_process.h"

namespace atc {

/// Adds the agent's options to `app`; `qos` receives --qos as given (the
/// profile is resolved after parsing: wire::resolve_qos_profile).
void add_agent_options(CLI::App& app, AgentOptions& options, std::string& qos);

/// Runs the agent as its process's whole life: SIGINT/SIGTERM stop it, it
/// ends through wire::exit_without_goodbye; returns only on an error, its
/// exit code (2 bad scenario, model or option, 1 any other failure), logged.
int agent_main(const AgentOptions& options, const AgentPreload* preload = nullptr);

}  // namespace atc
