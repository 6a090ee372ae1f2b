#include "tools/experiment/fingerprint.h"

#include "doda/catalog/policy_catalog.h"

namespace atc {

bool isa_matters(const std::string& policy) { return is_learned(policy); }

nlohmann::ordered_json numbers_fingerprint(const ExperimentSpec& spec, const Cell& cell, const std::string& model_id) {
  nlohmann::ordered_json j;
  j["cell"] = {cell.scenario, cell.density, cell.profile, cell.policy};
  j["simulations"] = spec.simulations;
  j["seed"] = spec.seed;
  j["runtime"] = spec.runtime == Runtime::kDistributed ? "distributed" : "in-process";
  if (is_learned(cell.policy)) {
    j["model"] = model_id;
    const auto& d = spec.policy_options.doda;
    j["doda"] = {d.dropout_passes, d.disturbed_states, d.dropout_p, d.noise_amplitude};
    // Only where not the paper's reading, so that cells made before the
    // option keep their fingerprint.
    if (d.action != doda::ActionRule::kSample) j["doda_action"] = doda::rule_name(d.action);
    if (d.vote != doda::VoteRule::kHard) j["doda_vote"] = doda::rule_name(d.vote);
  }
  j["trajectories"] = spec.trajectories;
  if (isa_matters(cell.policy)) j["isa"] = ATC_ISA_LEVEL;
  // Omitted at revision 1, so that the committed cells keep their fingerprint.
  if (kNumericsRevision != 1) j["numerics"] = kNumericsRevision;
  return j;
}

nlohmann::ordered_json made_with() {
  nlohmann::ordered_json j;
  j["isa"] = ATC_ISA_LEVEL;
  j["numerics"] = kNumericsRevision;
  j["version"] = ATC_VERSION;
  return j;
}

std::string fingerprint_differences(const std::string& stored, const nlohmann::ordered_json& now) {
  nlohmann::json then = nlohmann::json::parse(stored, nullptr, false);
  if (then.is_discarded() || !then.is_object()) return "fingerprint: unreadable";
  // The older format named the ISA level of every cell.
  const bool learned = now.contains("model");
  if (!learned) then.erase("isa");
  const nlohmann::json here = now;
  std::string out;
  const auto add = [&](const std::string& key, const nlohmann::json& a, const nlohmann::json& b) {
    out += (out.empty() ? "" : "; ") + key + ": " + (a.is_null() ? std::string("none") : a.dump()) + " there, " +
           (b.is_null() ? std::string("none") : b.dump()) + " here";
  };
  for (const auto& [key, value] : here.items()) {
    if (!then.contains(key) || then[key] != value) add(key, then.value(key, nlohmann::json()), value);
  }
  for (const auto& [key, value] : then.items()) {
    if (!here.contains(key)) add(key, value, nlohmann::json());
  }
  return out;
}

std::string recorded_isa(const std::string& cell_json) {
  const nlohmann::json j = nlohmann::json::parse(cell_json, nullptr, false);
  if (j.is_discarded()) return "";
  if (j.contains("made_with")) return j["made_with"].value("isa", "");
  const nlohmann::json f = nlohmann::json::parse(j.value("fingerprint", ""), nullptr, false);
  return f.is_discarded() ? "" : f.value("isa", "");
}

}  // namespace atc
