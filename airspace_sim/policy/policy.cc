#include "airspace_sim/policy/policy.h"

#include <stdexcept>

namespace atc {

Decision Policy::decide(const DecisionContext& ctx) {
  if (ctx.ownship.id != ctx.aircraft) {
    throw std::invalid_argument("Policy::decide: ownship report is for aircraft " +
                                std::to_string(ctx.ownship.id) + ", not " + std::to_string(ctx.aircraft));
  }
  return do_decide(ctx);
}

Decision certain(Action action) {
  Decision d;
  d.action = action;
  d.shares = {0.0f, 0.0f, 0.0f};
  d.shares[static_cast<std::size_t>(index_of(action))] = 1.0f;
  return d;
}

}  // namespace atc
