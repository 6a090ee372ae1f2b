#pragma once
/// @file
/// Errors in scenarios and options: each names where (file, line, field) and
/// what is wrong, so a user can fix the input without reading code.

#include <stdexcept>
#include <string>
#include <vector>

namespace atc {

struct Diagnostic {
  std::string file;   // empty for options given on the command line
  int line = 0;       // 1-based; 0 when unknown
  int column = 0;     // 1-based; 0 when unknown
  std::string field;  // e.g. "routes[1].exit.lat_deg"
  std::string message;

  /// "file:line:column: field: message"
  std::string format() const;
};

/// One or more problems found in an input; what() lists them one per line.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace atc
