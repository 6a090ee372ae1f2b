#include "aircraft_agent/agent_command_line.h"

#include "aircraft_agent/exit_codes.h"

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/catalog/policy_options.h"
#include "doda/nn/model_file.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"

namespace atc {

void add_agent_options(CLI::App& app, AgentOptions& o, std::string& qos) {
  app.add_option("--aircraft-id", o.aircraft, "Aircraft id this agent flies")->required();
  app.add_option("--incarnation", o.incarnation, "0 for the first agent of the aircraft, +1 per replacement");
  add_scenario_options(app, o.scenario);
  add_policy_options(app, o.policy);
  add_seed_option(app, o.seed, "The simulation's seed (keys every random draw)");
  app.add_option("--run-id", o.run_id, "Identifier of the simulation on the wire")->required();
  wire::add_domain_option(app, o.domain);
  wire::add_qos_option(app, qos);
  wire::add_secure_option(app, o.keystore);
  app.add_option("--start-timeout", o.start_timeout_s, "Seconds to wait for the aircraft to appear")->check(finite_positive());
  app.add_option("--first-sweep-timeout", o.first_sweep_timeout_s,
                 "Seconds to wait for the simulator's first radar sweep before leaving (exit 4) for a replacement")
      ->check(finite_positive());
  app.add_option("--sweep-gap-timeout", o.sweep_gap_timeout_s,
                 "Seconds without a newer sweep after which the agent leaves (exit 4) for a replacement "
                 "(0: 60 + the first-sweep timeout; the supervisor passes its simulator's step timeout + it)")
      ->check(finite_in(0.0, 1e6));
  app.add_option("--sim-pid", o.sim_pid, "Take radar sweeps only from this process (0: any)");
  app.add_option("--deadline", o.deadline_s, "Real time: seconds within which each advisory is due (0: none)")
      ->check(finite_in(0.0, 3600.0));
  app.add_option("--trace", o.trace_path, "Write every observation and decision to this CSV file");
  add_data_dir_option(app);
}

int agent_main(const AgentOptions& o, const AgentPreload* preload) {
  std::atomic<bool>& stop = stop_on_signals(kRunProcessStopGraceS);  // SIGINT/SIGTERM: stop at the next wake-up
  const std::string who = "aircraft_agent " + std::to_string(o.aircraft);
  try {
    wire::exit_without_goodbye(run_aircraft_agent(o, stop, preload));
  } catch (const ScenarioError& e) {
    log_line(who, e.what());
  } catch (const nn::ModelError& e) {
    log_line(who, e.what());
  } catch (const std::invalid_argument& e) {
    log_line(who, e.what());
  } catch (const std::exception& e) {
    log_line(who, std::string("error: ") + e.what());
    return kAgentExitFailure;
  }
  return kAgentExitBadConfig;
}

}  // namespace atc
