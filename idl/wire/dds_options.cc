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

}  // namespace atc::wire
