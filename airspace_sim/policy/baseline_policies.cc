#include "airspace_sim/policy/baseline_policies.h"

#include <cmath>

#include "airspace_sim/detection/conflict_probe.h"
#include "airspace_sim/random/counter_rng.h"

namespace atc {

Decision RandomPolicy::do_decide(const DecisionContext& ctx) {
  CounterRng rng(ctx.seed, RngPurpose::kRandomPolicy, ctx.aircraft, static_cast<std::uint64_t>(ctx.step));
  Decision d = certain(action_at(static_cast<int>(rng.next_u64() % kActionCount)));
  d.shares = {1.0f / 3, 1.0f / 3, 1.0f / 3};
  return d;
}

Decision MvpPolicy::do_decide(const DecisionContext& ctx) {
  const Sector& sector = ctx.sector;
  const double zone_m = sector.los_radius_m() * config_.zone_factor;
  const double lookahead_s = sector.scenario().separation.lookahead_s;
  const Eigen::Vector2d dir = sector.routes().route(ctx.ownship.route).direction;
  const Eigen::Vector2d v_own = dir * ctx.ownship.tas_mps;

  bool conflict = false;
  Eigen::Vector2d dv = Eigen::Vector2d::Zero();
  for (const TrackReport& t : ctx.traffic) {
    if (t.id == ctx.aircraft) continue;
    const Eigen::Vector2d rel_p = t.position_m - ctx.ownship.position_m;
    const Eigen::Vector2d rel_v = sector.routes().route(t.route).direction * t.tas_mps - v_own;
    if (!predicts_conflict(rel_p, rel_v, zone_m, lookahead_s)) continue;
    conflict = true;
    const ClosestApproach cpa = closest_approach(rel_p, rel_v);
    const double tcpa = std::max(cpa.tcpa_s, 1.0);
    Eigen::Vector2d at_cpa = rel_p + rel_v * std::max(cpa.tcpa_s, 0.0);
    double dist = at_cpa.norm();
    if (dist < 10.0) {  // head-on or in-trail: push straight away from the intruder
      at_cpa = rel_p;
      dist = std::max(at_cpa.norm(), 1.0);
    }
    const double intrusion = zone_m - dist;
    dv -= at_cpa / dist * (intrusion / tcpa);
  }

  double wanted_mps = ctx.ownship.tas_mps;
  if (conflict) {
    wanted_mps += dv.dot(dir);
  } else if (config_.resume_nominal) {
    const double nominal = sector.performance().initial_tas_mps;
    bool nominal_free = true;
    for (const TrackReport& t : ctx.traffic) {
      if (t.id == ctx.aircraft) continue;
      const Eigen::Vector2d rel_v = sector.routes().route(t.route).direction * t.tas_mps - dir * nominal;
      if (predicts_conflict(t.position_m - ctx.ownship.position_m, rel_v, zone_m, lookahead_s)) {
        nominal_free = false;
        break;
      }
    }
    if (nominal_free) wanted_mps = nominal;
  }
  if (wanted_mps > ctx.ownship.tas_mps + config_.deadband_mps) return certain(Action::kSpeedUp);
  if (wanted_mps < ctx.ownship.tas_mps - config_.deadband_mps) return certain(Action::kSlowDown);
  return certain(Action::kHold);
}

}  // namespace atc
