#include "doda/catalog/policy_catalog.h"

#include <stdexcept>

#include "airspace_sim/policy/baseline_policies.h"
#include "doda/nn/model_file.h"
#include "doda/voting/doda_policy.h"

namespace atc {

std::vector<std::string> policy_names() { return {"hold", "random", "mvp", "baseline", "do", "da", "da+do"}; }

bool is_learned(const std::string& name) { return doda::mode_from_name(name).has_value(); }

PolicyBundle make_policy(const PolicyOptions& options) {
  if (options.name == "hold") return {[] { return std::make_unique<HoldPolicy>(); }, "", {}};
  if (options.name == "random") return {[] { return std::make_unique<RandomPolicy>(); }, "uniform over the 3 advisories", {}};
  if (options.name == "mvp") {
    return {[] { return std::make_unique<MvpPolicy>(); }, "speed-only MVP, zone 1.2 x LoS radius, resume nominal speed", {}};
  }
  const auto mode = doda::mode_from_name(options.name);
  if (!mode) {
    std::string known;
    for (const std::string& n : policy_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown policy '" + options.name + "' (known: " + known + ")");
  }
  doda::DodaConfig config = options.doda;
  config.mode = *mode;
  config.check();
  const std::string path = options.model_path.empty() ? nn::default_model_path() : options.model_path;
  auto model = std::make_shared<const nn::Model>(nn::load_model(path));
  const nn::ModelInfo& info = model->info;
  const std::string details = doda::describe(config) + "; model " + nn::model_id(*model) + " (" + info.training_case +
                              ", seed " + std::to_string(info.training_seed) + ", " + std::to_string(info.episodes) +
                              " episodes)";
  return {[model, config] { return std::make_unique<doda::DodaPolicy>(model, config); }, details, info.observation};
}

PolicyFactory make_policy_factory(const PolicyOptions& options) { return make_policy(options).factory; }

}  // namespace atc
