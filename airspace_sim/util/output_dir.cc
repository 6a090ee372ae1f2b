#include "airspace_sim/util/output_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace atc {

void prepare_output_dir(const std::string& dir, std::string_view option) {
  const std::string what = std::string(option) + " " + dir + ": ";
  if (dir.empty()) throw std::invalid_argument(std::string(option) + ": an output directory is required");
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw std::invalid_argument(what + "exists and is not a directory");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::invalid_argument(what + "cannot create the directory (" + ec.message() + ")");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw std::invalid_argument(what + "cannot write into it (" + std::strerror(errno) + ")");
  }
}

}  // namespace atc
