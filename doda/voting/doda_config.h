#pragma once
/// @file
/// DODA's settings (paper Table I defaults): which sub-modules run and their sizes.

#include <optional>
#include <string>
#include <string_view>

namespace atc::doda {

enum class Mode {
  kBaseline,  // the network as trained, dropout off, action drawn from its policy
  kDropout,   // DO: model safety, n MC-dropout passes
  kAugment,   // DA: state safety, m disturbed states, one pass each, majority vote
  kBoth,      // DA+DO: m disturbed states x n dropout passes
};

/// How one pass (and the plain agent) turns its policy into an action.
enum class ActionRule {
  kSample,  // a categorical draw from the pass's probabilities (the paper's reading, default)
  kArgmax,  // the most probable action (ties: hold, slow down, speed up)
};

/// How passes are combined.
enum class VoteRule {
  kHard,  // the paper's majority vote of the passes' actions (default)
  kSoft,  // the mean of the passes' probabilities, then the action rule on it
};

struct DodaConfig {
  Mode mode = Mode::kBoth;
  int dropout_passes = 5;       // n, size of MC-dropout
  int disturbed_states = 5;     // m, size of DA
  double dropout_p = 0.2;       // p, drop probability at execution
  double noise_amplitude = 0.1; // a: noise U(-a, a) on each normalised component
  ActionRule action = ActionRule::kSample;
  VoteRule vote = VoteRule::kHard;

  /// Throws std::invalid_argument naming the parameter for values outside
  /// n, m in [1, 1000], p in [0, 0.9], a in [0, 1].
  void check() const;
};

/// "baseline", "do", "da", "da+do" <-> Mode.
std::optional<Mode> mode_from_name(std::string_view name);
std::string mode_name(Mode mode);

/// "sample" / "argmax", "hard" / "soft" <-> the rules.
std::optional<ActionRule> action_rule_from_name(std::string_view name);
std::optional<VoteRule> vote_rule_from_name(std::string_view name);
std::string rule_name(ActionRule rule);
std::string rule_name(VoteRule rule);

/// "DA+DO n=5 m=5 p=0.2 a=0.1" (only the parameters the mode uses), then
/// " action=argmax" and " vote=soft" where not the paper's default, so that
/// the default's summaries read as before.
std::string describe(const DodaConfig& config);

}  // namespace atc::doda
