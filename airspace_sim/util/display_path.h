#pragma once
/// @file
/// Paths as result files record them: a file of the project's own data
/// (shipped scenarios, QoS profiles) relative to the project's root, so
/// that results do not depend on where the checkout or installation is
/// ("deploy/qos/clean.xml", not "/home/me/atc/deploy/qos/clean.xml", nor
/// /usr/share/atc-doda/qos/clean.xml when installed: see data_dir.h); any
/// other path as the user gave it.

#include <string>

namespace atc {

std::string display_path(const std::string& path);

}  // namespace atc
