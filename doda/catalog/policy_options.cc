#include "doda/catalog/policy_options.h"

#include <map>
#include <sstream>

namespace atc {
namespace {

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

std::string known_policies() {
  std::string known;
  for (const std::string& n : policy_names()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

void add_policy_options(CLI::App& app, PolicyOptions& p, bool required) {
  auto* opt = app.add_option("--policy", p.name, "Policy: " + known_policies());
  if (required) opt->required();
  app.add_option("--model", p.model_path, "Model file of the learned policies (default: the shipped case-A model)");
  app.add_option("--doda-n", p.doda.dropout_passes, "DODA: MC-dropout passes n (default 5)");
  app.add_option("--doda-m", p.doda.disturbed_states, "DODA: disturbed states m (default 5)");
  app.add_option("--doda-p", p.doda.dropout_p, "DODA: dropout probability p at execution (default 0.2)");
  app.add_option("--doda-a", p.doda.noise_amplitude, "DODA: state noise amplitude a, U(-a, a) (default 0.1)");
  app.add_option("--doda-action", p.doda.action,
                 "How each pass (and the plain agent) turns its policy into an action: sample (default, the paper's) "
                 "or argmax")
      ->transform(CLI::CheckedTransformer(std::map<std::string, doda::ActionRule>{
          {"sample", doda::ActionRule::kSample}, {"argmax", doda::ActionRule::kArgmax}}));
  app.add_option("--doda-vote", p.doda.vote,
                 "How passes are combined: hard (default, the paper's majority vote of their actions) or soft "
                 "(the mean of their probabilities)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, doda::VoteRule>{{"hard", doda::VoteRule::kHard}, {"soft", doda::VoteRule::kSoft}}));
}

std::vector<std::string> policy_args(const PolicyOptions& p) {
  std::vector<std::string> a{"--policy", p.name};
  if (!p.model_path.empty()) a.insert(a.end(), {"--model", p.model_path});
  a.insert(a.end(), {"--doda-n", std::to_string(p.doda.dropout_passes), "--doda-m",
                     std::to_string(p.doda.disturbed_states), "--doda-p", text(p.doda.dropout_p), "--doda-a",
                     text(p.doda.noise_amplitude), "--doda-action", doda::rule_name(p.doda.action), "--doda-vote",
                     doda::rule_name(p.doda.vote)});
  return a;
}

}  // namespace atc
