#pragma once
/// @file
/// Configuration files (`--config FILE`, TOML; keys are the option names
/// without --), read by a parser of our own instead of CLI11's. CLI11's
/// reader takes nearly anything (`sims = [1` becomes an empty list, a '#'
/// inside quotes starts a comment, a binary file's bytes reach its
/// messages), names neither file nor line, and exits with its own codes
/// (103, 105, 110, 114). Here every error in the file exits 2 with
/// "FILE:LINE: what is wrong" and echoes no unprintable byte.
///
/// The TOML a configuration needs, and nothing else:
///   key = value            # a comment
/// where value is a string ("..." with TOML's escapes, or '...'), a number
/// (TOML integer or float, inf, nan), true/false (flags only) or a list
/// [v, v, ...] (which may span lines). Tables, dotted or quoted keys,
/// inline tables, dates and multi-line strings are refused, each by name.

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace atc {

/// What is wrong with a configuration file, at `line` (0: the file as a whole).
class ConfigFileError : public std::runtime_error {
 public:
  ConfigFileError(int line, const std::string& what) : std::runtime_error(what), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

/// One `key = value` of a configuration file.
struct ConfigEntry {
  enum class Kind { kString, kNumber, kBool, kList };
  std::string key;
  int line = 0;
  Kind kind = Kind::kString;
  std::vector<std::string> values;  // one, unless a list; numbers without their '_'
};

/// Parses a configuration file's bytes (syntax only: keys are not checked
/// against any program's options). Throws ConfigFileError.
std::vector<ConfigEntry> parse_config_text(std::string_view text);

/// Adds `--config FILE` to `app`, read by the parser above; every key must
/// name one of app's options (added before or after this call).
CLI::Option* add_config_option(CLI::App& app, const std::string& help);

/// Parses the command line (and the --config file) with `app`. Returns
/// nothing to go on, or the code to exit with: 0 after --help, 2 after any
/// error in the configuration file (printed "PROGRAM: --config FILE:LINE:
/// ..."), CLI11's codes (100+) after an error on the command line.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program);

}  // namespace atc
