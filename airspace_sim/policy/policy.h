#pragma once
/// @file
/// A speed-advisory policy: one aircraft's decision at one decision step,
/// from what that aircraft knows. Policies hold no simulation state, so one
/// instance can serve any aircraft in turn; instances are not thread-safe
/// (they may keep scratch buffers), so each thread makes its own from a
/// PolicyFactory.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "airspace_sim/observation/observation.h"
#include "airspace_sim/sector/sector.h"
#include "airspace_sim/surveillance/track_report.h"
#include "airspace_sim/traffic/action.h"

namespace atc {

/// Inputs of one decision.
struct DecisionContext {
  const Sector& sector;
  std::uint64_t seed;                    // simulation seed; draws are keyed (seed, aircraft, step, i)
  AircraftId aircraft;
  std::int64_t step;
  const TrackReport& ownship;            // own navigation (true state)
  std::span<const TrackReport> traffic;  // surveillance picture, may include the ownship
  const Observation& observation;        // normalised state built from the two above
};

/// Output of one decision.
struct Decision {
  Action action = Action::kHold;
  /// Vote shares (DODA) or probabilities (plain policy) behind the action,
  /// indexed by Action; they sum to 1.
  std::array<float, kActionCount> shares{0.0f, 1.0f, 0.0f};
};

class Policy {
 public:
  virtual ~Policy() = default;
  Policy() = default;
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;

  /// Name as selected on the command line, e.g. "hold", "da+do".
  virtual std::string name() const = 0;

  /// Decides for `ctx.aircraft`. Throws std::invalid_argument if the context
  /// is inconsistent (ownship id differs from the aircraft).
  Decision decide(const DecisionContext& ctx);

 private:
  virtual Decision do_decide(const DecisionContext& ctx) = 0;
};

using PolicyFactory = std::function<std::unique_ptr<Policy>()>;

/// Decision of a deterministic rule: all weight on one action.
Decision certain(Action action);

}  // namespace atc
