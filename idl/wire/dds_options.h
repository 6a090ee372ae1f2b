#pragma once
/// @file
/// The DDS options every process of the runtime takes, spelt and checked in
/// one place: --domain (0..kMaxDomainId) and --qos (a profile file; the
/// default is $ATC_QOS_PROFILE, then deploy/qos/clean.xml, qos_profile.h).

#include <CLI/CLI.hpp>
#include <string>

namespace atc::wire {

/// --domain N into `domain`.
CLI::Option* add_domain_option(CLI::App& app, int& domain, const std::string& help = "DDS domain id");

/// --qos FILE into `qos` (empty: the default profile, resolved later by
/// resolve_qos_profile()). `help` replaces the standard text when given.
CLI::Option* add_qos_option(CLI::App& app, std::string& qos, const std::string& help = {});

}  // namespace atc::wire
