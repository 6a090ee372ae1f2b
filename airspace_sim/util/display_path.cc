#include "airspace_sim/util/display_path.h"

#include <filesystem>

#include "airspace_sim/util/data_dir.h"

namespace atc {

std::string display_path(const std::string& path) {
  if (std::optional<std::string> data = data_relative_path(path)) return *data;
  // Any other file of the checkout a build directory's program runs from.
  if (const std::optional<std::string> src = source_tree_of_build()) {
    const std::string root = *src + "/";
    if (path.compare(0, root.size(), root) == 0) return path.substr(root.size());
  }
  return path;
}

}  // namespace atc
