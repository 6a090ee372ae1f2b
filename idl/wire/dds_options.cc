#include "idl/wire/dds_options.h"

#include "idl/wire/node.h"
#include "idl/wire/qos_profile.h"

namespace atc::wire {

CLI::Option* add_domain_option(CLI::App& app, int& domain, const std::string& help) {
  return app.add_option("--domain", domain, help)->check(CLI::Range(0, kMaxDomainId));
}

CLI::Option* add_qos_option(CLI::App& app, std::string& qos, const std::string& help) {
  return app.add_option("--qos", qos,
                        help.empty() ? std::string("QoS profile file (default $") + kQosEnvVar + " or deploy/qos/clean.xml)"
                                     : help);
}

CLI::Option* add_secure_option(CLI::App& app, std::string& keystore, const std::string& help) {
  return app.add_option("--secure", keystore, help)->check(CLI::ExistingDirectory);
}

CLI::Option* add_insecure_flag(CLI::App& app, bool& insecure) {
  return app.add_flag("--insecure", insecure,
                      "LAN: run without DDS-Security (anyone on the network can then read the run, forge "
                      "advisories and start processes)");
}

std::string lan_security_warning(const std::string& program, const std::string& keystore, bool insecure) {
  if (!keystore.empty() && insecure) throw CLI::ValidationError("--secure and --insecure", "give one, not both");
  if (!keystore.empty()) return "";
  if (!insecure) {
    throw CLI::ValidationError("--secure", "a LAN run needs --secure KEYSTORE (deploy/security/make_keystore.sh), or "
                                           "--insecure to run without DDS-Security");
  }
  return program + ": warning: --insecure: DDS-Security is off; anyone who reaches this network can read the run, "
                   "forge advisories and sweeps, and ask launchers to start processes";
}

}  // namespace atc::wire
