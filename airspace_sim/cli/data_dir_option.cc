#include "airspace_sim/cli/data_dir_option.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "airspace_sim/util/data_dir.h"

namespace atc {

CLI::Option* add_data_dir_option(CLI::App& app) {
  // After parsing, whether given or not: a program without its data stops
  // here, naming where it looked, before anything starts.
  app.parse_complete_callback([] {  // not callback(): the programs keep that slot
    try {
      data_dir();
    } catch (const std::runtime_error& e) {
      throw CLI::ValidationError("--data-dir", e.what());
    }
  });
  return app
      .add_option_function<std::string>(
          "--data-dir",
          [](const std::string& dir) {
            // Absolute: a child started in another working directory finds it too.
            ::setenv(kDataDirEnvVar, std::filesystem::absolute(dir).string().c_str(), 1);
          },
          std::string("Data directory: QoS profiles, scenarios, models (default $") + kDataDirEnvVar +
              ", then <prefix>/share/atc-doda, then the source tree of a build directory)")
      ->check(CLI::ExistingDirectory);
}

}  // namespace atc
