// airspace_sim: one simulation's world and radar on DDS (see sim_process.h).
// Started by the supervisor; can be run by hand with agents started by hand.

#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/app/sim_process.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/stop_signal.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"

int main(int argc, char** argv) {
  atc::SimOptions o;
  std::string qos;
  CLI::App app{"airspace_sim: the world and its radar for one distributed simulation.\n"
               "Publishes atc/radar_sweep, atc/aircraft_state and atc/sim_clock each decision step, applies atc/speed_advisory."};
  atc::add_scenario_options(app, o.scenario);
  atc::add_seed_option(app, o.seed, "Simulation seed (spawn schedule, all random draws)");
  app.add_option("--run-id", o.run_id, "Identifier of this simulation on the wire")->required();
  atc::wire::add_domain_option(app, o.domain);
  atc::wire::add_qos_option(app, qos);
  atc::wire::add_secure_option(app, o.keystore);
  auto* realtime = app.add_flag("--realtime", o.realtime, "Advance on the wall clock instead of lockstep");
  app.add_option("--time-scale", o.time_scale, "Real time: simulated seconds per wall second (x1, x10, ...)")
      ->check(atc::finite_in(0.01, 10000.0))
      ->needs(realtime);  // lockstep has no time scale: ignoring it would hide a mistake
  app.add_option("--advisory-timeout", o.advisory_timeout_s, "Lockstep: seconds to wait for an advisory before holding")
      ->check(atc::finite_positive());
  bool no_roster = false;
  app.add_flag("--no-roster", no_roster, "Accept advisories from any agent (agents started by hand, no supervisor)");
  app.add_option("--supervisor-pid", o.supervisor_pid, "Take the agent roster only from this process (0: any)");
  app.add_option("--linger", o.linger_s, "Seconds to stay up after the end for readers to acknowledge (a supervisor ends it sooner)")
      ->check(atc::finite_non_negative());
  app.add_option("--stats", o.stats_path, "Write round-trip and step-time figures (JSON) here");
  atc::add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  o.qos = atc::wire::resolve_qos_profile(qos);
  o.use_roster = !no_roster;
  std::atomic<bool>& stop = atc::stop_on_signals(atc::kRunProcessStopGraceS);  // SIGINT/SIGTERM: finish the step, publish RUN_ABORTED, exit
  try {
    atc::wire::exit_without_goodbye(atc::run_airspace_sim(o, stop));
  } catch (const atc::ScenarioError& e) {
    atc::log_line("airspace_sim", e.what());
    return 2;
  } catch (const std::exception& e) {
    atc::log_line("airspace_sim", std::string("error: ") + e.what());
    return 1;
  }
}
