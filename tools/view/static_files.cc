#include "tools/view/static_files.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace atc::view {
namespace {

namespace fs = std::filesystem;

struct Entry {
  const char* name;
  const char* content_type;
};
constexpr Entry kFiles[] = {
    {"index.html", "text/html; charset=utf-8"},
    {"view.js", "text/javascript; charset=utf-8"},
    {"view.css", "text/css; charset=utf-8"},
};

}  // namespace

StaticFiles::StaticFiles(const std::string& dir) {
  for (const Entry& e : kFiles) {
    const fs::path path = fs::path(dir) / e.name;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("page file " + path.string() + " cannot be read (--web-dir names the folder)");
    std::ostringstream s;
    s << in.rdbuf();
    files_["/" + std::string(e.name)] = {s.str(), e.content_type};
  }
  files_["/"] = files_.at("/index.html");
}

const StaticFile* StaticFiles::find(const std::string& target) const {
  // The query string is the page's (?sim=&step=), not a different file.
  const std::string path = target.substr(0, target.find('?'));
  const auto it = files_.find(path);
  return it == files_.end() ? nullptr : &it->second;
}

std::string StaticFiles::default_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = exe.parent_path() / "web";
    if (fs::exists(beside / "index.html")) return beside.string();
    const fs::path installed = exe.parent_path().parent_path() / "share" / "atc-doda" / "view";
    if (fs::exists(installed / "index.html")) return installed.string();
    return beside.string();
  }
  return "web";
}

}  // namespace atc::view
