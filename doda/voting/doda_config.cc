#include "doda/voting/doda_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace atc::doda {

void DodaConfig::check() const {
  if (dropout_passes < 1 || dropout_passes > 1000) {
    throw std::invalid_argument("--doda-n: dropout passes must be in [1, 1000], got " + std::to_string(dropout_passes));
  }
  if (disturbed_states < 1 || disturbed_states > 1000) {
    throw std::invalid_argument("--doda-m: disturbed states must be in [1, 1000], got " + std::to_string(disturbed_states));
  }
  if (!(dropout_p >= 0.0 && dropout_p <= 0.9)) {
    throw std::invalid_argument("--doda-p: dropout probability must be in [0, 0.9], got " + std::to_string(dropout_p));
  }
  if (!(noise_amplitude >= 0.0 && noise_amplitude <= 1.0)) {
    throw std::invalid_argument("--doda-a: noise amplitude must be in [0, 1], got " + std::to_string(noise_amplitude));
  }
}

std::optional<Mode> mode_from_name(std::string_view name) {
  if (name == "baseline") return Mode::kBaseline;
  if (name == "do") return Mode::kDropout;
  if (name == "da") return Mode::kAugment;
  if (name == "da+do") return Mode::kBoth;
  return std::nullopt;
}

std::string mode_name(Mode mode) {
  switch (mode) {
    case Mode::kBaseline: return "baseline";
    case Mode::kDropout: return "do";
    case Mode::kAugment: return "da";
    case Mode::kBoth: return "da+do";
  }
  return "?";
}

std::optional<ActionRule> action_rule_from_name(std::string_view name) {
  if (name == "sample") return ActionRule::kSample;
  if (name == "argmax") return ActionRule::kArgmax;
  return std::nullopt;
}

std::optional<VoteRule> vote_rule_from_name(std::string_view name) {
  if (name == "hard") return VoteRule::kHard;
  if (name == "soft") return VoteRule::kSoft;
  return std::nullopt;
}

std::string rule_name(ActionRule rule) { return rule == ActionRule::kArgmax ? "argmax" : "sample"; }
std::string rule_name(VoteRule rule) { return rule == VoteRule::kSoft ? "soft" : "hard"; }

std::string describe(const DodaConfig& c) {
  std::ostringstream s;
  switch (c.mode) {
    case Mode::kBaseline:
      s << "plain D2MAV-A, dropout off, "
        << (c.action == ActionRule::kArgmax ? "most probable action" : "action drawn from the policy");
      break;
    case Mode::kDropout: s << "DO n=" << c.dropout_passes << " p=" << c.dropout_p; break;
    case Mode::kAugment: s << "DA m=" << c.disturbed_states << " a=" << c.noise_amplitude; break;
    case Mode::kBoth:
      s << "DA+DO n=" << c.dropout_passes << " m=" << c.disturbed_states << " p=" << c.dropout_p
        << " a=" << c.noise_amplitude;
      break;
  }
  if (c.mode != Mode::kBaseline && c.action == ActionRule::kArgmax) s << " action=argmax";
  if (c.mode != Mode::kBaseline && c.vote == VoteRule::kSoft) s << " vote=soft";
  return s.str();
}

}  // namespace atc::doda
