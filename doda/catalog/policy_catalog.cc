#include "doda/catalog/policy_catalog.h"

#include <stdexcept>

#include "airspace_sim/policy/baseline_policies.h"

namespace atc {

std::vector<std::string> policy_names() { return {"hold", "random", "mvp"}; }

PolicyFactory make_policy_factory(const PolicyOptions& options) {
  if (options.name == "hold") return [] { return std::make_unique<HoldPolicy>(); };
  if (options.name == "random") return [] { return std::make_unique<RandomPolicy>(); };
  if (options.name == "mvp") return [] { return std::make_unique<MvpPolicy>(); };
  std::string known;
  for (const std::string& n : policy_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown policy '" + options.name + "' (known: " + known + ")");
}

std::string describe_policy(const PolicyOptions& options) {
  if (options.name == "mvp") return "speed-only MVP, zone 1.2 x LoS radius, resume nominal speed";
  return "";
}

}  // namespace atc
