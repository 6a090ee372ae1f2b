#pragma once
/// @file
/// Where a program finds the project's data (QoS profiles, scenarios,
/// shipped models, gnuplot scripts), looked up in one place, in this order:
///   1. $ATC_DATA_DIR (set by every program's --data-dir option, so that
///      the processes it starts find the same data),
///   2. the install prefix of the running program: <prefix>/share/atc-doda
///      beside <prefix>/bin/<program> (relocatable: a package unpacked
///      under another root works as it is),
///   3. the source tree, when the program runs from a CMake build directory
///      (the build's CMakeCache.txt names it).
/// No checkout path is compiled in. The two layouts differ (installed:
/// share/atc-doda/qos/clean.xml, source: deploy/qos/clean.xml); the items
/// below name the folders of both.

#include <optional>
#include <string>

namespace atc {

/// The environment variable of the data directory (and of --data-dir).
inline constexpr const char* kDataDirEnvVar = "ATC_DATA_DIR";

/// A kind of data and its folder.
enum class DataItem {
  kQosProfiles,  // installed qos/,       source deploy/qos/
  kScenarios,    // installed scenarios/, source airspace_sim/scenarios/
  kModels,       // installed models/,    source doda/models/
  kPlots,        // installed plots/,     source tools/experiment/plots/
  kTrainPlots,   // installed plots/,     source doda/train/
  kBench,        // installed bench/,     source doda/bench/
};

/// The data directory and its layout.
struct DataDir {
  std::string root;
  bool source_layout = false;  // a checkout rather than share/atc-doda

  /// The folder of `item` (no trailing slash).
  std::string folder(DataItem item) const;
};

/// The data directory by the lookup above. Throws std::runtime_error naming
/// every place looked at when none holds the data (a directory given by
/// $ATC_DATA_DIR that does not is an error of its own, not skipped).
DataDir data_dir();

/// The folder of `item` in data_dir().
std::string data_path(DataItem item);

/// The checkout the running program was built from, when it runs from its
/// build directory (for `git describe`); nullopt when installed.
std::optional<std::string> source_tree_of_build();

/// `path` as result files record it: a file of the project's data in the
/// source layout relative to the repository ("deploy/qos/clean.xml", also
/// for an installed .../share/atc-doda/qos/clean.xml); nullopt otherwise.
std::optional<std::string> data_relative_path(const std::string& path);

}  // namespace atc
