// atc_participant_floor: the least an aircraft_agent process can cost. It
// starts (loading Fast DDS), creates the DDS participant an agent creates
// (same QoS profile, same choice of participant id) and ends the way an
// agent ends, without deleting it (wire::exit_without_goodbye): no endpoint,
// no message, no model. atc_runtime_bench starts 30 at once to show the
// floor of one process and one participant per aircraft.
//
//   atc_participant_floor --domain 80 --qos deploy/qos/clean.xml --id-hint 7

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "idl/wire/node.h"
#include "idl/wire/dds_options.h"

int main(int argc, char** argv) {
  int domain = 0;
  std::string qos;
  std::uint32_t id_hint = 0;
  CLI::App app{"atc_participant_floor: start, create an agent's DDS participant, end as an agent ends (a benchmark floor)."};
  atc::wire::add_domain_option(app, domain);
  atc::wire::add_qos_option(app, qos, "QoS profile file")->required()->check(CLI::ExistingFile);
  app.add_option("--id-hint", id_hint, "Where the search for a free participant id starts (agents: their aircraft id)");
  CLI11_PARSE(app, argc, argv);
  try {
    // Never destroyed, as an agent's: the process ends without the goodbye.
    new atc::wire::Node({.domain_id = domain, .qos_profile = qos, .name = "participant_floor", .id_search_start = id_hint,
                            .announce_only_to = atc::wire::kSimParticipantId});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "atc_participant_floor: %s\n", e.what());
    return 1;
  }
  atc::wire::exit_without_goodbye(0);
}
