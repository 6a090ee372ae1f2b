// aircraft_agent: the decision maker of one aircraft (see agent_process.h).
// Started by the supervisor (or a host launcher) for one aircraft of one run,
// exec'd, or forked from a spawner: `aircraft_agent --spawner-fd FD ...`
// runs this program as that spawner (spawner.h).

#include <CLI/CLI.hpp>

#include "aircraft_agent/agent_command_line.h"
#include "aircraft_agent/spawner.h"
#include "idl/wire/qos_profile.h"

int main(int argc, char** argv) {
  if (atc::is_spawner_command_line(argc, argv)) return atc::spawner_main(argc, argv);
  atc::AgentOptions o;
  std::string qos;
  CLI::App app{"aircraft_agent: one aircraft's speed advisories from its own view of the traffic over DDS.\n"
               "As a spawner of agents: aircraft_agent --spawner-fd FD [scenario and policy options to pre-load]"};
  atc::add_agent_options(app, o, qos);
  CLI11_PARSE(app, argc, argv);
  o.qos = atc::wire::resolve_qos_profile(qos);
  return atc::agent_main(o);
}
