#pragma once
/// @file
/// Reading human-edited YAML files with messages a user can act on: every
/// problem names the file, line, column and field path ("routes[1].exit");
/// unknown keys are errors (a typo never passes silently); semantic problems
/// found later are placed at the line of their field. Used by scenario and
/// experiment files.

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "airspace_sim/scenario/scenario_error.h"

namespace atc {

/// Walks a YAML tree, remembering where each field was so that semantic
/// errors found later can point at a line.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  void error(const YAML::Node& at, const std::string& field, const std::string& message) {
    const YAML::Mark m = at.Mark();
    diagnostics_.push_back({source_, m.line >= 0 ? m.line + 1 : 0,
                            m.column >= 0 ? m.column + 1 : 0, field, message});
  }
  void error_at(const YAML::Mark& m, const std::string& field, const std::string& message) {
    diagnostics_.push_back({source_, m.line + 1, m.column + 1, field, message});
  }

  /// `node` must be a map whose keys are all in `allowed`.
  bool expect_map(const YAML::Node& node, const std::string& field,
                  const std::set<std::string>& allowed) {
    if (!node.IsMap()) {
      error(node, field, "expected a mapping of fields");
      return false;
    }
    remember(field, node);
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.contains(key)) {
        std::string known;
        for (const std::string& a : allowed) known += (known.empty() ? "" : ", ") + a;
        error(kv.first, join(field, key), "unknown field (known: " + known + ")");
      } else {
        remember(join(field, key), kv.second);
      }
    }
    return true;
  }

  void read(const YAML::Node& map, const std::string& field, const char* key, double& out,
            bool required = false) {
    const YAML::Node n = map[key];
    const std::string path = join(field, key);
    if (!n) {
      if (required) error(map, path, "missing (required)");
      return;
    }
    if (!n.IsScalar()) {
      error(n, path, "expected a number");
      return;
    }
    const std::string text = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
      error(n, path, "expected a finite number, got '" + text + "'");
      return;
    }
    out = v;
  }

  void read(const YAML::Node& map, const std::string& field, const char* key, int& out,
            bool required = false) {
    double v = out;
    const std::size_t before = diagnostics_.size();
    read(map, field, key, v, required);
    if (diagnostics_.size() != before || !map[key]) return;
    if (v != std::floor(v) || std::abs(v) > 1e9) {
      error(map[key], join(field, key), "expected a whole number, got '" + map[key].Scalar() + "'");
      return;
    }
    out = static_cast<int>(v);
  }

  void read(const YAML::Node& map, const std::string& field, const char* key, std::string& out,
            bool required = false) {
    const YAML::Node n = map[key];
    const std::string path = join(field, key);
    if (!n) {
      if (required) error(map, path, "missing (required)");
      return;
    }
    if (!n.IsScalar()) {
      error(n, path, "expected text");
      return;
    }
    out = n.Scalar();
  }

  /// A list of text items (a single scalar counts as a list of one).
  void read(const YAML::Node& map, const std::string& field, const char* key, std::vector<std::string>& out,
            bool required = false) {
    const YAML::Node n = map[key];
    const std::string path = join(field, key);
    if (!n) {
      if (required) error(map, path, "missing (required): a list");
      return;
    }
    out.clear();
    if (n.IsScalar()) {
      out.push_back(n.Scalar());
      return;
    }
    if (!n.IsSequence()) {
      error(n, path, "expected a list");
      return;
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) {
        error(n[i], path + "[" + std::to_string(i) + "]", "expected text");
        continue;
      }
      out.push_back(n[i].Scalar());
    }
    if (out.empty()) error(n, path, "must not be empty");
  }

  /// The mark of the longest recorded prefix of `field`.
  void attach_location(Diagnostic& d) const {
    std::string f = d.field;
    while (true) {
      auto it = marks_.find(f);
      if (it != marks_.end()) {
        d.line = it->second.line + 1;
        d.column = it->second.column + 1;
        return;
      }
      const auto cut = f.find_last_of(".[");
      if (cut == std::string::npos) return;
      f.erase(cut);
    }
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  void remember(const std::string& field, const YAML::Node& n) {
    if (n.Mark().line >= 0) marks_[field] = n.Mark();
  }

  const std::string& source() const { return source_; }
  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

 private:
  std::string source_;
  std::vector<Diagnostic> diagnostics_;
  std::map<std::string, YAML::Mark> marks_;
};


}  // namespace atc
