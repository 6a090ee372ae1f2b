#pragma once
/// @file
/// The page's files (index.html, view.js, view.css), read once at start
/// from the directory installed beside the program (build: tools/view/web/,
/// installed: share/atc-doda/view/), and served from memory: no request can
/// name a path on disk.

#include <map>
#include <optional>
#include <string>

namespace atc::view {

struct StaticFile {
  std::string body;
  std::string content_type;
};

class StaticFiles final {
 public:
  /// Reads the page's files from `dir`; throws std::runtime_error naming a missing one.
  explicit StaticFiles(const std::string& dir);
  /// The file served at URL path `target` ("/" is index.html); nullptr if none.
  const StaticFile* find(const std::string& target) const;
  /// The default directory: web/ beside the running executable, else the
  /// installed share/atc-doda/view/ beside bin/.
  static std::string default_dir();

 private:
  std::map<std::string, StaticFile> files_;
};

}  // namespace atc::view
