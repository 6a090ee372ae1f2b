#pragma once
/// @file
/// The DDS options every process of the runtime takes, spelt and checked in
/// one place: --domain (0..kMaxDomainId), --qos (a profile file; the
/// default is $ATC_QOS_PROFILE, then deploy/qos/clean.xml, qos_profile.h)
/// and --secure (a DDS-Security keystore, security.h).

#include <CLI/CLI.hpp>
#include <string>

namespace atc::wire {

/// --domain N into `domain`.
CLI::Option* add_domain_option(CLI::App& app, int& domain, const std::string& help = "DDS domain id");

/// --qos FILE into `qos` (empty: the default profile, resolved later by
/// resolve_qos_profile()). `help` replaces the standard text when given.
CLI::Option* add_qos_option(CLI::App& app, std::string& qos, const std::string& help = {});

/// --secure KEYSTORE into `keystore` (empty: plain DDS). The keystore must
/// be a directory; its files are checked when the participant is made.
CLI::Option* add_secure_option(CLI::App& app, std::string& keystore,
                               const std::string& help = "DDS-Security keystore directory "
                                                         "(deploy/security/make_keystore.sh); default: plain DDS");

/// --insecure into `insecure`: plain DDS on a LAN, said out loud.
CLI::Option* add_insecure_flag(CLI::App& app, bool& insecure);

/// On a LAN security is on unless --insecure: "" if `keystore` is given,
/// a warning printed by the caller's `program` name if `insecure`, else
/// throws CLI::ValidationError naming both options. Returns the warning.
std::string lan_security_warning(const std::string& program, const std::string& keystore, bool insecure);

}  // namespace atc::wire
