#include "tools/experiment/experiment_spec.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "airspace_sim/scenario/density.h"
#include "airspace_sim/scenario/scenario_file.h"
#include "airspace_sim/scenario/yaml_reader.h"
#include "airspace_sim/util/data_dir.h"

namespace atc {
namespace {

namespace fs = std::filesystem;

template <typename Check>
void check_items(YamlReader& r, const YAML::Node& root, const char* key, const std::vector<std::string>& items,
                 Check ok) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string why = ok(items[i]);
    if (!why.empty()) {
      const YAML::Node n = root[key];
      r.error(n.IsSequence() ? n[i] : n, std::string(key) + "[" + std::to_string(i) + "]", why);
    }
  }
}

}  // namespace

std::string Cell::name() const {
  std::string s = fs::path(scenario).stem().string();
  if (s.rfind("case_", 0) == 0) s = s.substr(5);
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s + "_" + density + "_" + fs::path(profile).stem().string() + "_" + policy;
}

std::vector<Cell> ExperimentSpec::cells() const {
  std::vector<Cell> out;
  for (const std::string& c : cases) {
    for (const std::string& d : densities) {
      for (const std::string& p : profiles) {
        for (const std::string& pol : policies) out.push_back({c, d, p, pol});
      }
    }
  }
  return out;
}

std::string profile_path(const std::string& profile) {
  if (profile.find('/') != std::string::npos || profile.ends_with(".xml")) return profile;
  return data_path(DataItem::kQosProfiles) + "/" + profile + ".xml";
}

ExperimentSpec load_experiment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError({{path, 0, 0, "", "cannot open the experiment file"}});
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ScenarioError({{path, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg}});
  }
  YamlReader r(path);
  ExperimentSpec s;
  s.source = path;
  if (!r.expect_map(root, "", {"name", "description", "runtime", "cases", "densities", "profiles", "policies",
                               "simulations", "seed", "reference", "model", "doda", "trajectories", "domain"})) {
    throw ScenarioError(r.diagnostics());
  }
  r.read(root, "", "name", s.name, true);
  r.read(root, "", "description", s.description);
  std::string runtime = "in-process";
  r.read(root, "", "runtime", runtime);
  if (runtime == "distributed") {
    s.runtime = Runtime::kDistributed;
  } else if (runtime != "in-process") {
    r.error(root["runtime"], "runtime", "expected in-process or distributed, got '" + runtime + "'");
  }
  r.read(root, "", "cases", s.cases, true);
  r.read(root, "", "densities", s.densities);
  r.read(root, "", "profiles", s.profiles);
  r.read(root, "", "policies", s.policies, true);
  r.read(root, "", "simulations", s.simulations);
  double seed = 1;  // read as a number; exact as a double up to 2^53
  r.read(root, "", "seed", seed);
  if (seed >= 0 && seed <= 9007199254740992.0 && seed == std::floor(seed)) {
    s.seed = static_cast<std::uint64_t>(seed);
  } else {
    r.error(root["seed"], "seed", "must be a whole number in [0, 2^53]");
  }
  r.read(root, "", "reference", s.reference);
  r.read(root, "", "model", s.policy_options.model_path);
  r.read(root, "", "domain", s.domain);
  std::string trajectories = "false";
  r.read(root, "", "trajectories", trajectories);
  if (trajectories != "true" && trajectories != "false") {
    r.error(root["trajectories"], "trajectories", "expected true or false, got '" + trajectories + "'");
  }
  s.trajectories = trajectories == "true";
  if (s.trajectories && s.runtime == Runtime::kDistributed) {
    // The plots are drawn from the in-process cells' tracks; a distributed
    // cell's equal them (supervisor --record-tracks writes its tracks.csv).
    r.error(root["trajectories"], "trajectories", "plots are drawn from in-process cells: use runtime: in-process");
  }
  if (const YAML::Node d = root["doda"]; d && r.expect_map(d, "doda", {"n", "m", "p", "a", "action", "vote"})) {
    r.read(d, "doda", "n", s.policy_options.doda.dropout_passes);
    r.read(d, "doda", "m", s.policy_options.doda.disturbed_states);
    r.read(d, "doda", "p", s.policy_options.doda.dropout_p);
    r.read(d, "doda", "a", s.policy_options.doda.noise_amplitude);
    std::string action = doda::rule_name(s.policy_options.doda.action), vote = doda::rule_name(s.policy_options.doda.vote);
    r.read(d, "doda", "action", action);
    r.read(d, "doda", "vote", vote);
    if (const auto a = doda::action_rule_from_name(action)) {
      s.policy_options.doda.action = *a;
    } else {
      r.error(d["action"], "doda", "action must be sample or argmax, got '" + action + "'");
    }
    if (const auto v = doda::vote_rule_from_name(vote)) {
      s.policy_options.doda.vote = *v;
    } else {
      r.error(d["vote"], "doda", "vote must be hard or soft, got '" + vote + "'");
    }
  }
  if (s.simulations < 1 || s.simulations > 100000) r.error(root["simulations"], "simulations", "must be in [1, 100000]");
  if (s.domain < 0 || s.domain > 115) r.error(root["domain"], "domain", "must be in [0, 115]");
  check_items(r, root, "cases", s.cases, [](const std::string& c) {
    try {
      load_scenario(c);
      return std::string();
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
  });
  check_items(r, root, "densities", s.densities, [](const std::string& d) {
    return density_preset(d) ? std::string() : "unknown density '" + d + "' (known: default, high, low)";
  });
  check_items(r, root, "profiles", s.profiles, [](const std::string& p) {
    return fs::is_regular_file(profile_path(p)) ? std::string() : "no QoS profile " + profile_path(p);
  });
  const std::vector<std::string> known = policy_names();
  check_items(r, root, "policies", s.policies, [&](const std::string& p) {
    return std::find(known.begin(), known.end(), p) != known.end() ? std::string()
                                                                   : "unknown policy '" + p + "' (known: " + [&] {
                                                                       std::string k;
                                                                       for (const auto& n : known) k += (k.empty() ? "" : ", ") + n;
                                                                       return k;
                                                                     }() + ")";
  });
  if (!s.reference.empty() && std::find(s.policies.begin(), s.policies.end(), s.reference) == s.policies.end()) {
    r.error(root["reference"] ? root["reference"] : root, "reference", "'" + s.reference + "' is not among the policies");
  }
  try {
    s.policy_options.doda.check();
  } catch (const std::invalid_argument& e) {
    r.error(root["doda"] ? root["doda"] : root, "doda", e.what());
  }
  if (!r.diagnostics().empty()) throw ScenarioError(r.diagnostics());
  return s;
}

}  // namespace atc
