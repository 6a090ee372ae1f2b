#pragma once
/// @file
/// Non-learned policies, the reference rows of every table.

#include <memory>
#include <string>

#include "airspace_sim/policy/policy.h"

namespace atc {

/// Always keeps the current speed: the sector as it would fly uncontrolled.
class HoldPolicy final : public Policy {
 public:
  std::string name() const override { return "hold"; }

 private:
  Decision do_decide(const DecisionContext&) override { return certain(Action::kHold); }
};

/// Uniformly random advisory, drawn from (seed, aircraft, step).
class RandomPolicy final : public Policy {
 public:
  std::string name() const override { return "random"; }

 private:
  Decision do_decide(const DecisionContext& ctx) override;
};

/// Settings of the MVP-style resolver.
struct MvpConfig {
  double zone_factor = 1.2;   // protected zone = LoS radius * this
  double deadband_mps = 3.0;  // speed differences below this are held
  bool resume_nominal = true; // return to the initial speed when conflict-free
};

/// Speed-only Modified Voltage Potential (BlueSky's MVP with RMETHH SPD):
/// for every predicted conflict (CPA within the look-ahead inside the
/// protected zone) the ownship is pushed away from the intruder's position
/// at CPA by intrusion / tcpa; the sum is projected on the ownship's track and
/// turned into slow down / hold / speed up. Conflict-free aircraft return to
/// their nominal speed when that speed is conflict-free too.
class MvpPolicy final : public Policy {
 public:
  explicit MvpPolicy(MvpConfig config = {}) : config_(config) {}
  std::string name() const override { return "mvp"; }

 private:
  Decision do_decide(const DecisionContext& ctx) override;
  MvpConfig config_;
};

}  // namespace atc
