#include "tools/view/live_feed.h"

#include <algorithm>

#include "airspace_sim/geo/units.h"
#include "idl/wire/sample_checks.h"
#include "tools/view/conflicts.h"

namespace atc::view {
namespace {

constexpr std::size_t kMaxPendingEvents = 4096;
constexpr std::size_t kRunsKept = 3;

/// The advisory in effect as the radar shows it: the aircraft's current
/// acceleration (-0.5, 0 or +0.5 m/s^2). The agents' own atc/speed_advisory
/// samples never reach an observer on the one-host profile: agents announce
/// themselves only to the supervisor and the simulator (idl/wire/node.h).
Advisory advisory_of(double accel_mps2) {
  if (accel_mps2 > 0.01) return Advisory::kSpeedUp;
  if (accel_mps2 < -0.01) return Advisory::kSlowDown;
  return Advisory::kHold;
}

void keep_last(wire::dds::DataReaderQos& q, int depth) {
  q.history().kind = wire::dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_samples_per_instance = depth;
}

}  // namespace

LiveFeed::LiveFeed(wire::Node& node, wire::ReaderEvents& events, std::shared_ptr<const Sector> sector, FrameSink on_frame)
    : sector_(std::move(sector)), on_frame_(std::move(on_frame)) {
  sweeps_reader_ = node.reader<msg::RadarSweep>([](wire::dds::DataReaderQos& q) { keep_last(q, 8); });
  separation_ = node.reader<msg::SeparationEvent>();
  lifecycle_ = node.reader<msg::AircraftLifecycle>();
  events.watch_data(sweeps_reader_.raw());
  events.watch_data(separation_.raw());
  events.watch_data(lifecycle_.raw());
}

LiveFeed::SimState& LiveFeed::sim(std::uint64_t run_id) {
  auto it = sims_.find(run_id);
  if (it != sims_.end()) return it->second;
  if (sims_.size() >= kRunsKept) {
    auto oldest = std::min_element(sims_.begin(), sims_.end(),
                                   [](const auto& a, const auto& b) { return a.second.index < b.second.index; });
    sims_.erase(oldest);
  }
  SimState& s = sims_[run_id];
  s.index = next_index_++;
  // What arrived for this run before its first sweep.
  for (auto p = pending_.begin(); p != pending_.end();) {
    if (p->first == run_id) {
      p->second(s);
      p = pending_.erase(p);
    } else {
      ++p;
    }
  }
  return s;
}

void LiveFeed::drain() {
  // Events first: a sweep's frame shows the losses and exits known by then.
  std::vector<wire::Received<msg::AircraftLifecycle>> lifecycle;
  lifecycle_.take(lifecycle);
  for (const auto& e : lifecycle) on_lifecycle(e.data);
  std::vector<wire::Received<msg::SeparationEvent>> losses;
  separation_.take(losses);
  for (const auto& e : losses) on_loss(e.data);
  std::vector<wire::Received<msg::RadarSweep>> sweeps;
  sweeps_reader_.take(sweeps);
  for (const auto& s : sweeps) on_sweep(s.data);
}

void LiveFeed::on_loss(const msg::SeparationEvent& e) {
  ShownLoss l;
  l.step = e.step();
  l.a = e.aircraft_a();
  l.b = e.aircraft_b();
  l.dist_nm = units::m_to_nm(e.dist_m());
  l.x_a_nm = units::m_to_nm(e.x_a_m());
  l.y_a_nm = units::m_to_nm(e.y_a_m());
  l.x_b_nm = units::m_to_nm(e.x_b_m());
  l.y_b_nm = units::m_to_nm(e.y_b_m());
  const auto apply = [l](SimState& s) { s.losses.push_back(l); };
  if (auto it = sims_.find(e.run_id()); it != sims_.end()) {
    apply(it->second);
  } else {
    if (pending_.size() >= kMaxPendingEvents) pending_.pop_front();
    pending_.emplace_back(e.run_id(), apply);
  }
}

void LiveFeed::on_lifecycle(const msg::AircraftLifecycle& e) {
  if (e.event() != msg::LifecycleEvent::EXITED) return;
  const auto apply = [](SimState& s) { ++s.exits; };
  if (auto it = sims_.find(e.run_id()); it != sims_.end()) {
    apply(it->second);
  } else {
    // A late joiner also gets the last event of every aircraft of earlier
    // runs (transient-local): kept only until the run it names appears.
    if (pending_.size() >= kMaxPendingEvents) pending_.pop_front();
    pending_.emplace_back(e.run_id(), apply);
  }
}

void LiveFeed::on_sweep(const msg::RadarSweep& sw) {
  SimState& s = sim(sw.run_id());
  if (sw.step() < s.last_step) return;  // an old sweep repaired late: the page has moved on
  s.last_step = sw.step();
  ++sweeps_;
  SceneFrame f;
  f.sim = s.index;
  f.step = sw.step();
  f.t_s = sw.t_s();
  f.phase = sw.phase() == msg::RunPhase::RUN_FINISHED  ? "finished"
            : sw.phase() == msg::RunPhase::RUN_ABORTED ? "aborted"
                                                       : "step";
  std::vector<MovingAircraft> moving;
  for (const msg::AircraftState& r : sw.reports()) {
    if (!wire::check_state(r, *sector_, sw.run_id()).empty()) {
      ++rejected_;  // a foreign or broken writer's report, or another sector's: not drawn
      continue;
    }
    ShownAircraft a;
    a.id = r.aircraft_id();
    a.x_nm = units::m_to_nm(r.x_m());
    a.y_nm = units::m_to_nm(r.y_m());
    a.heading_deg = r.heading_deg();
    a.cas_kts = units::mps_to_kts(r.cas_mps());
    a.route = r.route_index();
    a.advisory = advisory_of(r.accel_mps2());
    f.aircraft.push_back(a);
    moving.push_back({a.id, {r.x_m(), r.y_m()}, velocity_mps(r.heading_deg(), r.tas_mps())});
  }
  f.conflicts = predicted_conflicts(moving, sector_->los_radius_m(), sector_->scenario().separation.lookahead_s);
  f.losses = s.losses;
  f.exits = s.exits;
  on_frame_(f);
}

}  // namespace atc::view
