#include "airspace_sim/util/data_dir.h"

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace atc {
namespace {

namespace fs = std::filesystem;

struct ItemFolders {
  DataItem item;
  const char* installed;
  const char* source;
};
// kPlots before kTrainPlots: an installed plots/ file reads back as the experiment's.
constexpr std::array<ItemFolders, 6> kFolders{{
    {DataItem::kQosProfiles, "qos", "deploy/qos"},
    {DataItem::kScenarios, "scenarios", "airspace_sim/scenarios"},
    {DataItem::kModels, "models", "doda/models"},
    {DataItem::kPlots, "plots", "tools/experiment/plots"},
    {DataItem::kTrainPlots, "plots", "doda/train"},
    {DataItem::kBench, "bench", "doda/bench"},
}};

const ItemFolders& folders_of(DataItem item) {
  for (const ItemFolders& f : kFolders) {
    if (f.item == item) return f;
  }
  throw std::logic_error("data_dir: unknown item");
}

fs::path own_directory() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

/// The source directory CMakeCache.txt of a build directory at or above
/// `dir` names (three levels: build/tests/runtime/x at most).
std::optional<fs::path> source_of_build_above(fs::path dir) {
  for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    std::ifstream cache(dir / "CMakeCache.txt");
    if (!cache) continue;
    const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
    for (std::string line; std::getline(cache, line);) {
      if (line.rfind(key, 0) == 0) return fs::path(line.substr(key.size()));
    }
    return std::nullopt;
  }
  return std::nullopt;
}

bool is_source_tree(const fs::path& p) { return fs::is_directory(p / "deploy/qos"); }
bool is_installed_tree(const fs::path& p) { return fs::is_directory(p / "qos"); }

}  // namespace

std::string DataDir::folder(DataItem item) const {
  const ItemFolders& f = folders_of(item);
  return (fs::path(root) / (source_layout ? f.source : f.installed)).string();
}

DataDir data_dir() {
  if (const char* env = std::getenv(kDataDirEnvVar); env != nullptr && *env != '\0') {
    const fs::path p = fs::absolute(env).lexically_normal();
    if (is_installed_tree(p)) return {p.string(), false};
    if (is_source_tree(p)) return {p.string(), true};
    throw std::runtime_error(std::string(kDataDirEnvVar) + "=" + env +
                             ": not a data directory (neither qos/ as in <prefix>/share/atc-doda nor deploy/qos/ as "
                             "in a checkout)");
  }
  const fs::path own = own_directory();
  const fs::path installed = (own.parent_path() / "share/atc-doda").lexically_normal();
  if (!own.empty() && is_installed_tree(installed)) return {installed.string(), false};
  if (const std::optional<fs::path> src = source_of_build_above(own); src && is_source_tree(*src)) {
    return {src->lexically_normal().string(), true};
  }
  throw std::runtime_error("no data directory (QoS profiles, scenarios, models): looked at $" +
                           std::string(kDataDirEnvVar) + " (unset), " + installed.string() +
                           " and a build directory's source tree above " + own.string() +
                           "; give --data-dir DIR or set " + kDataDirEnvVar);
}

std::string data_path(DataItem item) { return data_dir().folder(item); }

std::optional<std::string> source_tree_of_build() {
  const std::optional<fs::path> src = source_of_build_above(own_directory());
  if (!src || !is_source_tree(*src)) return std::nullopt;
  return src->lexically_normal().string();
}

std::optional<std::string> data_relative_path(const std::string& path) {
  DataDir d;
  try {
    d = data_dir();
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
  const fs::path p = fs::absolute(path).lexically_normal();
  for (const ItemFolders& f : kFolders) {
    const fs::path rel = p.lexically_relative(d.folder(f.item));
    if (rel.empty() || *rel.begin() == "..") continue;
    return (fs::path(f.source) / rel).string();
  }
  return std::nullopt;
}

}  // namespace atc
