// supervisor: runs K distributed simulations (see supervisor.h). Options on
// the command line or in a TOML file (--config), same names.

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <optional>

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/cli/config_file.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/stop_signal.h"
#include "doda/catalog/policy_options.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"
#include "supervisor/supervisor.h"
#include "supervisor/view_child.h"

int main(int argc, char** argv) {
  atc::SupervisorOptions o;
  std::string qos;
  CLI::App app{"supervisor: distributed simulations, one airspace_sim and one aircraft_agent process per aircraft.\n"
               "Example: supervisor --case B --policy da+do --sims 20 --out runs/b_dado\n"
               "         supervisor --config deploy/runs/main.toml"};
  atc::add_config_option(app, "Read options from a TOML file (keys = option names without --); "
                              "an error in it exits 2 naming FILE:LINE");
  atc::add_scenario_options(app, o.scenario);
  atc::add_policy_options(app, o.policy);
  app.add_option("--sims", o.simulations, "Number of simulations")->check(CLI::Range(1, 1000000));
  atc::add_seed_option(app, o.seed, "Seed of the first simulation; simulation i uses seed + i");
  atc::wire::add_domain_option(app, o.domain);
  atc::wire::add_qos_option(app, qos);
  atc::wire::add_secure_option(app, o.keystore);
  bool insecure = false;
  atc::wire::add_insecure_flag(app, insecure);
  std::string lan_warning;  // a LAN run is secure unless --insecure is said
  app.callback([&] {
    if (o.hosts > 0 || !o.sim_host.empty()) lan_warning = atc::wire::lan_security_warning("supervisor", o.keystore, insecure);
  });
  auto* realtime = app.add_flag("--realtime", o.realtime, "Advance on the wall clock instead of lockstep");
  app.add_option("--time-scale", o.time_scale, "Real time: simulated seconds per wall second")
      ->check(atc::finite_in(0.01, 10000.0))
      ->needs(realtime);  // lockstep has no time scale: ignoring it would hide a mistake
  app.add_option("--launch-lead", o.launch_lead_s, "Wall seconds an agent is started before its aircraft enters")
      ->check(atc::finite_in(0.0, 600.0));
  app.add_option("--max-waiting-agents", o.max_waiting_agents, "Agents started ahead and waiting, at most")
      ->check(CLI::Range(1, 10000));
  app.add_option("--advisory-timeout", o.advisory_timeout_s,
                 "Lockstep: seconds airspace_sim waits for an advisory (default 60, or a new agent's first-sweep "
                 "timeout + 15 when longer: 0.15 s per aircraft + 15)")
      ->check(atc::finite_positive());
  app.add_option("--max-forced-holds", o.max_forced_holds,
                 "Fail the run (exit 3; its results are written, but are not the policy's) when more than this "
                 "share of aircraft-steps were forced holds, for want of an advisory in time (default 0.5); a run "
                 "in which no agent ever answered fails at any value")
      ->check(atc::finite_in(0.0, 1.0));
  app.add_option("--out", o.out_dir, "Output directory (results, logs/)")->required();
  app.add_option("--sim-binary", o.sim_binary, "airspace_sim executable (default: next to this build)");
  auto* agent_binary = app.add_option("--agent-binary", o.agent_binary,
                                      "aircraft_agent executable, exec'd for every agent (default: this build's, "
                                      "agents forked from its spawner)");
  app.add_option("--agent-start", o.agent_start,
                 "How agents start: fork (from a spawner that has loaded the libraries, scenario and model once; "
                 "default) or exec (a new program each)")
      ->check(CLI::IsMember({"exec", "fork"}))
      ->excludes(agent_binary);
  app.add_flag("--sim-stats", o.sim_stats, "Each airspace_sim writes round-trip and step-time figures to logs/");
  app.add_flag("--agent-traces", o.agent_traces, "Each agent writes its observations and decisions to logs/");
  app.add_flag("--record-tracks", o.record_tracks,
               "Also write tracks.csv (every aircraft's position each step, from the radar sweeps), as atc_run does");
  app.add_flag("--quiet", o.quiet, "No progress bar");
  app.add_option("--view", o.view,
                 "Start the live view (atc_view) beside the run and print its URL: [ADDR:]PORT, on 127.0.0.1 "
                 "unless an address is given")
      ->check(CLI::Validator([](std::string& v) { return atc::check_view_address(v); }, "[ADDR:]PORT"));
  app.add_option("--hosts", o.hosts,
                 "LAN: place the agents on host launchers (atc_launcher), waiting for this many; 0: all here. "
                 "Rule: the live host with the lowest share of its capacity in use, ties by name; "
                 "a lost host's aircraft are placed again on the others")
      ->check(CLI::Range(0, 1024));
  app.add_option("--sim-host", o.sim_host, "LAN: start airspace_sim through this host's launcher");
  app.add_option("--host-timeout", o.host_timeout_s, "LAN: seconds without an announcement before a host is lost")
      ->check(atc::finite_in(1.5, 3600.0));
  app.add_option("--wait-hosts", o.wait_hosts_s, "LAN: seconds to wait for the launchers at start")
      ->check(atc::finite_in(0.0, 3600.0));
  atc::add_data_dir_option(app);
  if (const std::optional<int> code = atc::parse_command_line(app, argc, argv, "supervisor")) return *code;
  if (!o.agent_binary.empty()) o.agent_start = "exec";  // an external agent has no spawner
  if (!lan_warning.empty()) std::fprintf(stderr, "%s\n", lan_warning.c_str());
  o.qos = atc::wire::resolve_qos_profile(qos);
  std::atomic<bool>& stop = atc::stop_on_signals();  // SIGINT/SIGTERM: stop every child, write nothing, exit 130
  int code = 1;
  try {
    code = atc::run_supervisor(o, stop);  // its participant and children are gone when it returns
  } catch (const std::exception& e) {
    atc::log_line("supervisor", std::string("error: ") + e.what());
  }
  atc::wire::exit_now(code);
}
