// atc_launcher: one per host of a LAN run (see host_launcher.h).
//
//   atc_launcher --host h1 --capacity 64 --quota 32 --domain 0 --qos /etc/atc/lan.xml
//                --secure /etc/atc/keystore --log-dir /var/log/atc [--scenario-dir DIR] [--model-dir DIR]

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "airspace_sim/cli/data_dir_option.h"
#include "airspace_sim/cli/options.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/stop_signal.h"
#include "idl/wire/dds_options.h"
#include "idl/wire/node.h"
#include "idl/wire/port_mapping.h"
#include "idl/wire/qos_profile.h"
#include "supervisor/lan/host_launcher.h"

int main(int argc, char** argv) {
  atc::LauncherOptions o;
  std::string qos;
  CLI::App app{"atc_launcher: announces this host to supervisors over DDS and starts airspace_sim and\n"
               "aircraft_agent processes when they ask. One per host; no SSH needed.\n"
               "Example: atc_launcher --host h1 --capacity 64 --qos lan.xml --log-dir /tmp/atc-h1"};
  app.add_option("--host", o.host, "Name of this host for placement")->required();
  app.add_option("--capacity", o.capacity, "Processes it runs at once")->check(CLI::Range(1, 4096));
  atc::wire::add_domain_option(app, o.domain);
  atc::wire::add_qos_option(app, qos, std::string("QoS profile of this host (default $") + atc::wire::kQosEnvVar +
                                   " or deploy/qos/clean.xml)");
  atc::wire::add_secure_option(app, o.keystore, "DDS-Security keystore of this host (its processes use it too)");
  app.add_option("--quota", o.quota,
                 "Processes one supervisor identity runs here at once (default: half the capacity, rounded up)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--scenario-dir", o.scenario_dirs,
                 "A directory whose scenario files requests may name, by file name (repeatable; the shipped "
                 "scenarios always)");
  app.add_option("--model-dir", o.model_dirs,
                 "A directory whose model files requests may name, by file name (repeatable; the shipped models always)");
  std::vector<std::string> both;
  app.add_option("--allow-dir", both, "Both a --scenario-dir and a --model-dir (repeatable)");
  bool insecure = false;
  atc::wire::add_insecure_flag(app, insecure);
  std::string lan_warning;  // a launcher is on a LAN: secure unless --insecure is said
  app.callback([&] { lan_warning = atc::wire::lan_security_warning("atc_launcher", o.keystore, insecure); });
  app.add_option("--log-dir", o.log_dir, "Directory of the started processes' output (default: $TMPDIR/atc-launcher-HOST)");
  app.add_option("--orphan-grace", o.orphan_grace_s,
                 "Seconds without a live supervisor before its processes are stopped (a shorter partition heals)")
      ->check(atc::finite_in(0.0, 86400.0));
  app.add_option("--sim-binary", o.sim_binary, "airspace_sim executable (default: this build's)");
  app.add_option("--agent-binary", o.agent_binary, "aircraft_agent executable (default: this build's)");
  atc::add_data_dir_option(app);
  CLI11_PARSE(app, argc, argv);
  o.scenario_dirs.insert(o.scenario_dirs.end(), both.begin(), both.end());
  o.model_dirs.insert(o.model_dirs.end(), both.begin(), both.end());
  if (!lan_warning.empty()) std::fprintf(stderr, "%s\n", lan_warning.c_str());
  o.qos = atc::wire::resolve_qos_profile(qos);
  // Its processes and itself on this host's ports (idl/wire/port_mapping.h).
  const atc::wire::PortMapping ports = atc::wire::choose_port_mapping(o.capacity + 1);
  atc::log_line("atc_launcher", "DDS ports: " + atc::wire::describe(ports));
  if (o.log_dir.empty()) {
    const char* tmp = std::getenv("TMPDIR");
    o.log_dir = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/atc-launcher-" + o.host;
  }
  std::atomic<bool>& stop = atc::stop_on_signals();  // SIGINT/SIGTERM: stop every process started here, then exit
  int code = 1;
  try {
    code = atc::run_launcher(o, stop);
  } catch (const std::exception& e) {
    atc::log_line("atc_launcher", std::string("error: ") + e.what());
  }
  atc::wire::exit_without_goodbye(code);  // see node.h: peers drop it after its lease
}
