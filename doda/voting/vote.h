#pragma once
/// @file
/// Vote counting and categorical draws for DODA.
///
/// Tie rule (documented in doda/README.md): the most votes wins; among tied
/// actions, the one with the larger probability mass behind it (the summed
/// policy probabilities of the voters, a soft vote); if still tied, hold
/// before slow down before speed up, so a dead heat never changes speed.

#include <array>

#include "airspace_sim/traffic/action.h"

namespace atc::doda {

using Counts = std::array<int, kActionCount>;
using Shares = std::array<float, kActionCount>;

/// The winning action of a vote.
Action majority_vote(const Counts& votes, const Shares& mass);

/// The action of a categorical draw from `p` (sums to 1) with `u` in [0, 1).
Action draw(const Shares& p, double u);

/// The most probable action of `p`; ties as in majority_vote (hold first).
Action most_probable(const Shares& p);

/// Counts as shares of their total.
Shares shares_of(const Counts& votes);

}  // namespace atc::doda
