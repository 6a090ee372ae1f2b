#include "supervisor/lan/launch_args.h"

#include <algorithm>
#include <map>
#include <system_error>

namespace atc {
namespace {

namespace fs = std::filesystem;

enum class Kind { kValue, kFlag, kReplaced, kOutputFile, kInputFile, kCase };

/// The options airspace_sim and aircraft_agent take from a supervisor.
const std::map<std::string, Kind>& allowed_options() {
  static const std::map<std::string, Kind> kOptions{
      {"--qos", Kind::kReplaced},           {"--domain", Kind::kReplaced},       {"--secure", Kind::kReplaced},
      {"--stats", Kind::kOutputFile},       {"--trace", Kind::kOutputFile},      {"--model", Kind::kInputFile},
      {"--data-dir", Kind::kInputFile},     {"--case", Kind::kCase},             {"--seed", Kind::kValue},
      {"--run-id", Kind::kValue},           {"--aircraft-id", Kind::kValue},     {"--incarnation", Kind::kValue},
      {"--sim-pid", Kind::kValue},          {"--supervisor-pid", Kind::kValue},  {"--advisory-timeout", Kind::kValue},
      {"--time-scale", Kind::kValue},       {"--deadline", Kind::kValue},        {"--density", Kind::kValue},
      {"--interarrival", Kind::kValue},     {"--aircraft", Kind::kValue},        {"--on-los", Kind::kValue},
      {"--policy", Kind::kValue},           {"--doda-n", Kind::kValue},          {"--doda-m", Kind::kValue},
      {"--doda-p", Kind::kValue},           {"--doda-a", Kind::kValue},          {"--doda-action", Kind::kValue},
      {"--doda-vote", Kind::kValue},        {"--first-sweep-timeout", Kind::kValue},
      {"--start-timeout", Kind::kValue},    {"--linger", Kind::kValue},          {"--realtime", Kind::kFlag},
  };
  return kOptions;
}

bool shipped_case(const std::string& c) {
  return (c.size() == 1 && c[0] >= 'A' && c[0] <= 'D') || c.starts_with("steady:");
}

/// Whether `path` (resolved, links followed) lies inside one of `dirs`.
bool inside(const fs::path& path, const std::vector<fs::path>& dirs) {
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec) return false;
  for (const fs::path& d : dirs) {
    const fs::path root = fs::weakly_canonical(d, ec);
    if (ec) continue;
    const auto [r, p] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
    if (r == root.end()) return true;
  }
  return false;
}

}  // namespace

std::string vet_launch_args(const std::vector<std::string>& args, const LaunchArgPolicy& policy, std::vector<std::string>& out) {
  out.clear();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.starts_with("--") && a.find('=') != std::string::npos) {
      return "argument '" + a + "': the --option=value form is not accepted";
    }
    const auto it = allowed_options().find(a);
    if (it == allowed_options().end()) return "argument '" + a + "' is not an option this launcher passes on";
    const Kind kind = it->second;
    if (kind == Kind::kFlag) {
      out.push_back(a);
      continue;
    }
    if (i + 1 >= args.size()) return "option " + a + " has no value";
    const std::string& v = args[++i];
    switch (kind) {
      case Kind::kReplaced:
        break;  // the launcher's own, added below
      case Kind::kOutputFile: {
        const std::string name = fs::path(v).filename().string();
        if (name.empty() || name == "." || name == "..") return "option " + a + " '" + v + "' names no file";
        out.insert(out.end(), {a, (policy.run_dir / name).string()});
        break;
      }
      case Kind::kCase:
        if (shipped_case(v)) {
          out.insert(out.end(), {a, v});
          break;
        }
        [[fallthrough]];
      case Kind::kInputFile:
        if (!inside(v, policy.allowed_dirs)) {
          return "option " + a + " '" + v + "' is outside the launcher's allowed directories (atc_launcher --allow-dir)";
        }
        out.insert(out.end(), {a, v});
        break;
      default:
        out.insert(out.end(), {a, v});
    }
  }
  out.insert(out.end(), {"--qos", policy.qos, "--domain", std::to_string(policy.domain)});
  if (!policy.keystore.empty()) out.insert(out.end(), {"--secure", policy.keystore});
  return "";
}

}  // namespace atc
