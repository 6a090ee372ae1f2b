#include "airspace_sim/cli/config_file.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>

namespace atc {
namespace {

constexpr std::size_t kMaxConfigBytes = 1 << 20;  // a configuration is a few hundred bytes
constexpr std::size_t kMaxQuoted = 40;            // bytes of the file quoted in a message

/// At most kMaxQuoted bytes of `s` (not cutting a character), "..." if cut.
std::string clip(std::string s) {
  if (s.size() <= kMaxQuoted) return s;
  std::size_t cut = kMaxQuoted;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "...";
}

bool is_bare_key_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

/// Valid UTF-8, no NUL: a text file.
bool is_text(std::string_view t) {
  for (std::size_t i = 0; i < t.size();) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c == 0) return false;
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > t.size() || (n == 2 && c < 0xC2)) return false;
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(t[i + k]) & 0xC0) != 0x80) return false;
    }
    i += n;
  }
  return true;
}

/// Appends code point `cp` as UTF-8.
void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

bool is_number(const std::string& token) {
  static const std::regex number(
      R"([+-]?(inf|nan)|[+-]?(0|[1-9](_?[0-9])*)((\.[0-9](_?[0-9])*)?([eE][+-]?[0-9](_?[0-9])*)?))");
  return std::regex_match(token, number);
}

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  std::vector<ConfigEntry> parse() {
    if (t_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // a byte-order mark
    check_control_characters();
    std::vector<ConfigEntry> entries;
    while (i_ < t_.size()) {
      skip_blanks();
      if (at_line_end()) {
        next_line();
        continue;
      }
      entries.push_back(entry());
    }
    return entries;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ConfigFileError(line_, what); }

  /// Up to kMaxQuoted bytes of the file from `from` to the end of its line.
  std::string quote(std::size_t from) const {
    std::size_t end = t_.find('\n', from);
    if (end == std::string_view::npos) end = t_.size();
    if (end > from && t_[end - 1] == '\r') --end;
    return clip(std::string(t_.substr(from, end - from)));
  }

  /// TOML has no control character but tab and line ends, even in comments.
  void check_control_characters() {
    int line = 1;
    for (std::size_t k = 0; k < t_.size(); ++k) {
      const auto c = static_cast<unsigned char>(t_[k]);
      if (c == '\n') ++line;
      const bool crlf = c == '\r' && k + 1 < t_.size() && t_[k + 1] == '\n';
      if ((c < 0x20 && c != '\t' && c != '\n' && !crlf) || c == 0x7F) {
        char code[8];
        std::snprintf(code, sizeof code, "0x%02X", c);
        throw ConfigFileError(line, std::string("control character ") + code +
                                        " (a TOML file has none but tabs and line ends)");
      }
    }
  }

  bool at_end() const { return i_ >= t_.size(); }
  char peek() const { return at_end() ? '\0' : t_[i_]; }
  bool at_line_end() const { return at_end() || peek() == '\n' || peek() == '\r' || peek() == '#'; }
  void skip_blanks() {
    while (!at_end() && (peek() == ' ' || peek() == '\t')) ++i_;
  }
  /// Past the comment, if any, and the end of this line.
  void next_line() {
    while (!at_end() && peek() != '\n') ++i_;
    if (!at_end()) {
      ++i_;
      ++line_;
    }
  }
  /// Blanks, comments and line ends (inside a list).
  void skip_space_and_lines() {
    for (;;) {
      skip_blanks();
      if (at_end() || !at_line_end()) return;
      next_line();
    }
  }

  ConfigEntry entry() {
    ConfigEntry e;
    e.line = line_;
    const std::size_t start = i_;
    if (peek() == '[') fail("tables ([...]) are not used: every key is an option name, at the top level");
    if (peek() == '"' || peek() == '\'') fail("quoted keys are not used: a key is an option name without --");
    while (!at_end() && is_bare_key_char(peek())) e.key += t_[i_++];
    if (e.key.empty()) fail("expected KEY = VALUE, got '" + quote(start) + "'");
    skip_blanks();
    if (peek() == '.') fail("'" + quote(start) + "': dotted keys are not used: a key is an option name without --");
    if (at_line_end()) fail("'" + e.key + "' has no value: write " + e.key + " = VALUE");
    if (peek() != '=') fail("expected = after '" + e.key + "', got '" + quote(i_) + "'");
    ++i_;
    skip_blanks();
    if (at_line_end()) fail("'" + e.key + "' has no value after =");
    if (peek() == '[') {
      list(e);
    } else {
      e.values.push_back(scalar(e.key, e.kind));
    }
    skip_blanks();
    if (!at_line_end()) fail("unexpected '" + quote(i_) + "' after the value of '" + e.key + "'");
    next_line();
    return e;
  }

  /// At `KEY =`: the next entry, so an open list above was not closed.
  bool at_assignment() const {
    std::size_t k = i_;
    while (k < t_.size() && is_bare_key_char(t_[k])) ++k;
    if (k == i_) return false;
    while (k < t_.size() && (t_[k] == ' ' || t_[k] == '\t')) ++k;
    return k < t_.size() && t_[k] == '=';
  }

  void list(ConfigEntry& e) {
    const int opened = line_;
    e.kind = ConfigEntry::Kind::kList;
    const auto not_closed = [&](const std::string& more) {
      throw ConfigFileError(opened, "the list of '" + e.key + "' is not closed: a ] is missing" + more);
    };
    // A list may span lines, so a missing ] shows only at the next key or the end.
    const auto check_next_key = [&] {
      if (line_ != opened && at_assignment()) not_closed(" (line " + std::to_string(line_) + " is the next key)");
    };
    ++i_;  // [
    for (;;) {
      skip_space_and_lines();
      if (at_end()) not_closed("");
      if (peek() == ']') break;
      if (peek() == '[') fail("'" + e.key + "': lists of lists are not used");
      check_next_key();
      ConfigEntry::Kind kind;
      e.values.push_back(scalar(e.key, kind));
      skip_space_and_lines();
      if (at_end()) not_closed("");
      if (peek() == ',') {
        ++i_;
      } else if (peek() != ']') {
        check_next_key();
        fail("expected , or ] in the list of '" + e.key + "', got '" + quote(i_) + "'");
      }
    }
    ++i_;  // ]
  }

  std::string scalar(const std::string& key, ConfigEntry::Kind& kind) {
    if (peek() == '"' || peek() == '\'') {
      kind = ConfigEntry::Kind::kString;
      return string_value(key);
    }
    if (peek() == '{') fail("'" + key + "': inline tables ({...}) are not used");
    std::string token;
    while (!at_end() && peek() != ' ' && peek() != '\t' && peek() != ',' && peek() != ']' && !at_line_end()) {
      token += t_[i_++];
    }
    if (token == "true" || token == "false") {
      kind = ConfigEntry::Kind::kBool;
      return token;
    }
    if (is_number(token)) {
      kind = ConfigEntry::Kind::kNumber;
      std::erase(token, '_');
      return token;
    }
    fail("'" + key + "': '" + clip(token) +
         "' is not a value (a string needs quotes: \"...\"; a number, digits; a flag, true or false)");
  }

  std::string string_value(const std::string& key) {
    const char q = t_[i_];
    if (t_.substr(i_, 3) == std::string(3, q)) fail("'" + key + "': multi-line strings are not used");
    ++i_;
    std::string s;
    for (;;) {
      if (at_end() || peek() == '\n' || peek() == '\r') {
        fail("'" + key + "': the string is not closed on its line (a " + std::string(1, q) + " is missing)");
      }
      const char c = t_[i_++];
      if (c == q) return s;
      if (c != '\\' || q == '\'') {
        s += c;
        continue;
      }
      const char x = peek();
      ++i_;
      switch (x) {
        case '"': s += '"'; break;
        case '\\': s += '\\'; break;
        case 't': s += '\t'; break;
        case 'u':
        case 'U': {
          const std::size_t n = x == 'u' ? 4 : 8;
          const std::string hex(t_.substr(i_, n));
          if (hex.size() != n || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
            fail("'" + key + "': \\" + std::string(1, x) + " needs " + std::to_string(n) + " hex digits");
          }
          const auto cp = static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16));
          if ((cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) {
            fail("'" + key + "': \\" + std::string(1, x) + hex + " is not a character");
          }
          if (cp < 0x20 || (cp >= 0x7F && cp <= 0x9F)) {
            fail("'" + key + "': \\" + std::string(1, x) + hex + " is a control character, not allowed in a value");
          }
          append_utf8(s, cp);
          i_ += n;
          break;
        }
        case 'b':
        case 'f':
        case 'n':
        case 'r':
          fail("'" + key + "': \\" + std::string(1, x) + " is a control character, not allowed in a value");
        default:
          fail("'" + key + "': unknown escape \\" + (x >= 0x20 && x < 0x7F ? std::string(1, x) : std::string("?")) +
               " (TOML has \\\" \\\\ \\t \\uXXXX \\UXXXXXXXX; or use '...', which has none)");
      }
    }
  }

  std::string_view t_;
  std::size_t i_ = 0;
  int line_ = 1;
};

/// CLI11's config reader, replaced: parses with the parser above and checks
/// each key against the app's options. Keeps what it read, for messages.
class TomlReader final : public CLI::Config {
 public:
  struct Used {
    std::string option;  // "--sims"
    int line;
  };

  explicit TomlReader(const CLI::App& app) : app_(app) {}

  std::string to_config(const CLI::App* app, bool default_also, bool write_description,
                        std::string prefix) const override {
    return CLI::ConfigTOML().to_config(app, default_also, write_description, std::move(prefix));
  }

  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    read_ = true;
    std::string text(kMaxConfigBytes + 1, '\0');
    input.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(input.gcount()));
    if (input.bad()) throw ConfigFileError(0, std::string("cannot read it (") + std::strerror(errno) + ")");
    const bool too_large = text.size() > kMaxConfigBytes;
    // (a large file's last bytes read may cut a character)
    if (!is_text(too_large ? std::string_view(text).substr(0, kMaxConfigBytes - 4) : text)) {
      throw ConfigFileError(0, "not a text file");
    }
    if (too_large) throw ConfigFileError(0, "not a configuration file (more than 1 MB)");
    std::vector<CLI::ConfigItem> out;
    std::map<std::string, int> seen;  // key -> line
    for (ConfigEntry& e : parse_config_text(text)) {
      const CLI::Option* op = app_.get_option_no_throw("--" + e.key);
      if (op == nullptr || !op->get_configurable()) {
        throw ConfigFileError(e.line, "unknown key '" + e.key + "' (keys are the option names without --; see --help)");
      }
      if (const auto [it, fresh] = seen.emplace(e.key, e.line); !fresh) {
        throw ConfigFileError(e.line, "'" + e.key + "' is set twice (also on line " + std::to_string(it->second) + ")");
      }
      const bool flag = op->get_expected_min() == 0;  // as CLI11 tells a flag
      if (flag && e.kind != ConfigEntry::Kind::kBool) {
        throw ConfigFileError(e.line, "'" + e.key + "' is a flag: true or false");
      }
      if (!flag && e.kind == ConfigEntry::Kind::kBool) {
        throw ConfigFileError(e.line, "'" + e.key + "' takes a value, not " + e.values.front());
      }
      if (e.kind == ConfigEntry::Kind::kList && op->get_items_expected_max() <= 1) {
        throw ConfigFileError(e.line, "'" + e.key + "' takes one value, not a list");
      }
      if (e.kind == ConfigEntry::Kind::kList && e.values.empty()) {
        throw ConfigFileError(e.line, "'" + e.key + "' has an empty list");
      }
      // An option also on the command line keeps that value: CLI11 ignores this one.
      if (op->empty()) used_.push_back({"--" + e.key, e.line});
      out.push_back({{}, e.key, std::move(e.values)});
    }
    return out;
  }

  bool read() const { return read_; }
  /// The line of the file that set the option named in a CLI11 message
  /// (the first named), 0 if none did.
  int line_named_in(const std::string& message) const {
    std::size_t best = std::string::npos;
    int line = 0;
    for (const Used& u : used_) {
      for (std::size_t p = message.find(u.option); p != std::string::npos; p = message.find(u.option, p + 1)) {
        const std::size_t end = p + u.option.size();
        const bool whole = (p == 0 || !is_bare_key_char(message[p - 1])) &&
                           (end == message.size() || !is_bare_key_char(message[end]));
        if (whole && p < best) {
          best = p;
          line = u.line;
        }
        if (whole) break;
      }
    }
    return line;
  }

 private:
  const CLI::App& app_;
  // What the last from_config read: CLI11 calls it, const, during parse.
  mutable bool read_ = false;
  mutable std::vector<Used> used_;
};

/// Replaces bytes that are not printable ASCII (a command-line value may hold any).
std::string printable(const std::string& s) {
  std::string out;
  for (const char c : s) out += c >= 0x20 && c < 0x7F ? c : '?';
  return out;
}

}  // namespace

std::vector<ConfigEntry> parse_config_text(std::string_view text) { return Parser(text).parse(); }

CLI::Option* add_config_option(CLI::App& app, const std::string& help) {
  CLI::Option* o = app.set_config("--config", "", help);
  app.config_formatter(std::make_shared<TomlReader>(app));
  app.allow_config_extras(CLI::config_extras_mode::error);  // unreachable: the reader refuses unknown keys
  return o;
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
  const auto reader = std::dynamic_pointer_cast<TomlReader>(app.get_config_formatter());
  const CLI::Option* config = app.get_config_ptr();
  const auto file = [&] { return config != nullptr && config->count() > 0 ? config->as<std::string>() : std::string(); };
  const auto config_error = [&](int line, const std::string& what) {
    const std::string where = line > 0 ? file() + ":" + std::to_string(line) : file();
    std::fprintf(stderr, "%s: --config %s: %s\n", program.c_str(), printable(where).c_str(), what.c_str());
    return 2;
  };
  try {
    app.parse(argc, argv);
  } catch (const ConfigFileError& e) {
    return config_error(e.line(), e.what());
  } catch (const CLI::FileError&) {  // CLI11 could not open it
    std::error_code ec;
    const std::string why = std::filesystem::is_directory(file(), ec) ? "a directory"
                            : !std::filesystem::exists(file(), ec)   ? "no such file"
                                                                     : "permission denied";
    return config_error(0, "cannot read it (" + why + ")");
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success) || reader == nullptr || !reader->read()) {
      return app.exit(e);
    }
    // An error in a value the file gave names its option: say where.
    if (const int line = reader->line_named_in(e.what()); line > 0) return config_error(line, e.what());
    if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
      return config_error(0, std::string(e.what()) + ": neither the file nor the command line sets it");
    }
    return app.exit(e);  // the command line's
  }
  return std::nullopt;
}

}  // namespace atc
