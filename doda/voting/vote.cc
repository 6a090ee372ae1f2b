#include "doda/voting/vote.h"

namespace atc::doda {

Action majority_vote(const Counts& votes, const Shares& mass) {
  // Candidates in tie-break order: hold, slow down, speed up.
  constexpr std::array<Action, kActionCount> order{Action::kHold, Action::kSlowDown, Action::kSpeedUp};
  Action best = order[0];
  for (Action a : order) {
    const auto i = static_cast<std::size_t>(index_of(a));
    const auto b = static_cast<std::size_t>(index_of(best));
    if (votes[i] > votes[b] || (votes[i] == votes[b] && mass[i] > mass[b])) best = a;
  }
  return best;
}

Action draw(const Shares& p, double u) {
  double cumulative = 0.0;
  for (int i = 0; i < kActionCount - 1; ++i) {
    cumulative += p[static_cast<std::size_t>(i)];
    if (u < cumulative) return action_at(i);
  }
  // The last action takes the rest, including rounding of the sum.
  for (int i = kActionCount - 1; i > 0; --i) {
    if (p[static_cast<std::size_t>(i)] > 0.0f) return action_at(i);
  }
  return action_at(0);
}

Action most_probable(const Shares& p) {
  constexpr std::array<Action, kActionCount> order{Action::kHold, Action::kSlowDown, Action::kSpeedUp};
  Action best = order[0];
  for (Action a : order) {
    if (p[static_cast<std::size_t>(index_of(a))] > p[static_cast<std::size_t>(index_of(best))]) best = a;
  }
  return best;
}

Shares shares_of(const Counts& votes) {
  const int total = votes[0] + votes[1] + votes[2];
  Shares s{};
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = total > 0 ? static_cast<float>(votes[i]) / total : 0.0f;
  return s;
}

}  // namespace atc::doda
