#pragma once
/// @file
/// --data-dir DIR, every program's way to name its data directory (QoS
/// profiles, scenarios, models; lookup in airspace_sim/util/data_dir.h). It
/// sets $ATC_DATA_DIR for this process, and so for the processes it starts.
/// After parsing, the lookup is checked: no data directory is a command-line
/// error naming where it looked.

#include <CLI/CLI.hpp>

namespace atc {

CLI::Option* add_data_dir_option(CLI::App& app);

}  // namespace atc
