// aircraft_agent: the decision maker of one aircraft (see agent_process.h).
// Started by the supervisor (or a host launcher) for one aircraft of one run.

#include <CLI/CLI.hpp>
#include <atomic>

#include "aircraft_agent/agent_process.h"
#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/catalog/policy_options.h"
#include "doda/nn/model_file.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"

int main(int argc, char** argv) {
  atc::AgentOptions o;
  std::string qos;
  CLI::App app{"aircraft_agent: one aircraft's speed advisories from its own view of the traffic over DDS."};
  app.add_option("--aircraft-id", o.aircraft, "Aircraft id this agent flies")->required();
  app.add_option("--incarnation", o.incarnation, "0 for the first agent of the aircraft, +1 per replacement");
  atc::add_scenario_options(app, o.scenario);
  atc::add_policy_options(app, o.policy);
  atc::add_seed_option(app, o.seed, "The simulation's seed (keys every random draw)");
  app.add_option("--run-id", o.run_id, "Identifier of the simulation on the wire")->required();
  atc::wire::add_domain_option(app, o.domain);
  atc::wire::add_qos_option(app, qos);
  atc::wire::add_secure_option(app, o.keystore);
  app.add_option("--start-timeout", o.start_timeout_s, "Seconds to wait for the aircraft to appear")->check(atc::finite_positive());
  app.add_option("--first-sweep-timeout", o.first_sweep_timeout_s,
                 "Seconds to wait for the simulator's first radar sweep before leaving (exit 4) for a replacement")
      ->check(atc::finite_positive());
  app.add_option("--sim-pid", o.sim_pid, "Take radar sweeps only from this process (0: any)");
  app.add_option("--deadline", o.deadline_s, "Real time: seconds within which each advisory is due (0: none)")
      ->check(atc::finite_in(0.0, 3600.0));
  app.add_option("--trace", o.trace_path, "Write every observation and decision to this CSV file");
  atc::add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  o.qos = atc::wire::resolve_qos_profile(qos);
  std::atomic<bool>& stop = atc::stop_on_signals(atc::kRunProcessStopGraceS);  // SIGINT/SIGTERM: stop at the next wake-up
  const std::string who = "aircraft_agent " + std::to_string(o.aircraft);
  try {
    atc::wire::exit_without_goodbye(atc::run_aircraft_agent(o, stop));
  } catch (const atc::ScenarioError& e) {
    atc::log_line(who, e.what());
  } catch (const atc::nn::ModelError& e) {
    atc::log_line(who, e.what());
  } catch (const std::invalid_argument& e) {
    atc::log_line(who, e.what());
  } catch (const std::exception& e) {
    atc::log_line(who, std::string("error: ") + e.what());
    return 1;
  }
  return 2;
}
