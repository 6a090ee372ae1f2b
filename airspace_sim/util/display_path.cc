#include "airspace_sim/util/display_path.h"

namespace atc {

std::string display_path(const std::string& path) {
  const std::string root = std::string(ATC_SOURCE_DIR) + "/";
  return path.compare(0, root.size(), root) == 0 ? path.substr(root.size()) : path;
}

}  // namespace atc
