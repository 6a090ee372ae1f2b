#include "airspace_sim/world/world.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "airspace_sim/traffic/kinematics.h"

namespace atc {

World::World(std::shared_ptr<const Sector> sector, std::uint64_t seed)
    : World(sector, make_spawn_schedule(sector->scenario(), seed)) {}

World::World(std::shared_ptr<const Sector> sector, std::vector<SpawnEvent> schedule)
    : sector_(std::move(sector)), schedule_(std::move(schedule)) {
  for (std::size_t i = 0; i < schedule_.size(); ++i) {
    if (schedule_[i].id != i || (i > 0 && schedule_[i].t_s < schedule_[i - 1].t_s) ||
        schedule_[i].route < 0 || schedule_[i].route >= sector_->routes().size()) {
      throw std::invalid_argument("World: spawn schedule must list ids 0..n-1 in time order on known routes");
    }
  }
  StepEvents ignored;
  spawn_due(ignored);  // the aircraft of t = 0
}

const AircraftState* World::find_active(AircraftId id) const {
  auto it = std::lower_bound(active_.begin(), active_.end(), id,
                             [](const AircraftState& a, AircraftId v) { return a.id < v; });
  return it != active_.end() && it->id == id ? &*it : nullptr;
}

AircraftState* World::find_mutable(AircraftId id) {
  return const_cast<AircraftState*>(std::as_const(*this).find_active(id));
}

TrackReport World::report(const AircraftState& a) const {
  const Route& route = sector_->routes().route(a.route);
  TrackReport r;
  r.id = a.id;
  r.step = step_;
  r.route = a.route;
  r.along_track_m = a.along_track_m;
  r.position_m = route.position_at(a.along_track_m);
  r.tas_mps = a.tas_mps;
  r.accel_mps2 = acceleration_mps2(a, sector_->performance());
  return r;
}

std::vector<TrackReport> World::truth_reports() const {
  std::vector<TrackReport> reports;
  reports.reserve(active_.size());
  for (const AircraftState& a : active_) reports.push_back(report(a));
  return reports;
}

void World::apply(AircraftId id, Action action) {
  AircraftState* a = find_mutable(id);
  if (a == nullptr) {
    throw std::invalid_argument("World::apply: aircraft " + std::to_string(id) + " is not active");
  }
  select_speed(*a, action, sector_->performance());
  if (action != Action::kHold) ++a->speed_changes;
}

void World::force_hold(AircraftId id) {
  AircraftState* a = find_mutable(id);
  if (a == nullptr) {
    throw std::invalid_argument("World::force_hold: aircraft " + std::to_string(id) + " is not active");
  }
  select_speed(*a, Action::kHold, sector_->performance());
  ++a->holds_forced;
}

void World::spawn_due(StepEvents& events) {
  const Performance& perf = sector_->performance();
  while (next_spawn_ < schedule_.size() && schedule_[next_spawn_].t_s <= t_s_ + 1e-9) {
    const SpawnEvent& e = schedule_[next_spawn_++];
    AircraftState a;
    a.id = e.id;
    a.route = e.route;
    a.tas_mps = e.initial_tas_mps.value_or(perf.initial_tas_mps);
    a.target_tas_mps = a.tas_mps;
    a.spawn_t_s = t_s_;
    active_.push_back(a);  // ids are given in spawn order, so active_ stays sorted
    events.spawned.push_back(a.id);
  }
}

void World::remove_at_los(std::span<const SeparationLoss> losses, StepEvents& events) {
  for (const SeparationLoss& loss : losses) {
    events.separation_losses.push_back({step_, t_s_, loss});
    for (AircraftId id : {loss.a, loss.b}) {
      AircraftState* a = find_mutable(id);
      if (a->status == FlightStatus::kActive) {
        a->status = FlightStatus::kLostSeparation;
        a->lost_separation = true;
        a->end_t_s = t_s_;
        events.lost.push_back(id);
      }
    }
  }
}

void World::track_los_episodes(std::span<const SeparationLoss> losses) {
  for (const SeparationLoss& loss : losses) {
    const auto [it, fresh] = open_losses_.try_emplace({loss.a, loss.b}, SeparationEvent{step_, t_s_, loss});
    if (!fresh && loss.dist_m < it->second.loss.dist_m) it->second.loss = loss;  // keeps the start
    find_mutable(loss.a)->lost_separation = true;
    find_mutable(loss.b)->lost_separation = true;
  }
}

void World::close_los_episodes(std::span<const SeparationLoss> losses, StepEvents& events) {
  // An episode ends when its pair is no longer in LoS, or when one of the two
  // has exited (in this integration step). `losses` is sorted by pair.
  for (auto it = open_losses_.begin(); it != open_losses_.end();) {
    const auto [a, b] = it->first;
    const bool still = std::binary_search(losses.begin(), losses.end(), SeparationLoss{a, b, 0.0, {}, {}},
                                          [](const SeparationLoss& x, const SeparationLoss& y) {
                                            return x.a != y.a ? x.a < y.a : x.b < y.b;
                                          });
    const bool both_flying = find_active(a)->status == FlightStatus::kActive &&
                             find_active(b)->status == FlightStatus::kActive;
    if (still && both_flying) {
      ++it;
      continue;
    }
    events.separation_losses.push_back(it->second);
    it = open_losses_.erase(it);
  }
}

StepEvents World::advance() {
  const Sector& s = *sector_;
  const Performance& perf = s.performance();
  StepEvents events;
  std::vector<PositionSample> positions;
  for (int k = 0; k < s.substeps_per_decision(); ++k) {
    for (AircraftState& a : active_) atc::advance(a, perf, s.dt_s());
    ++substep_;
    t_s_ = static_cast<double>(substep_) * s.dt_s();
    spawn_due(events);

    positions.clear();
    for (const AircraftState& a : active_) {
      positions.push_back({a.id, s.routes().route(a.route).position_at(a.along_track_m)});
    }
    const std::vector<SeparationLoss> losses = find_separation_losses(positions, s.los_radius_m());
    const bool keep_flying = s.scenario().separation.on_los == OnLos::kContinue;
    if (keep_flying) {
      track_los_episodes(losses);
    } else {
      remove_at_los(losses, events);
    }
    for (AircraftState& a : active_) {
      if (a.status == FlightStatus::kActive &&
          s.routes().route(a.route).length_m - a.along_track_m <= s.exit_radius_m()) {
        a.status = a.lost_separation ? FlightStatus::kLostSeparation : FlightStatus::kExited;
        a.end_t_s = t_s_;
        (a.lost_separation ? events.lost : events.exited).push_back(a.id);
      }
    }
    if (keep_flying) close_los_episodes(losses, events);
    // Move terminal aircraft out, keeping both lists ordered.
    auto ended = std::stable_partition(active_.begin(), active_.end(), [](const AircraftState& a) {
      return a.status == FlightStatus::kActive;
    });
    std::vector<AircraftState> done(ended, active_.end());
    std::stable_sort(done.begin(), done.end(), [](const AircraftState& a, const AircraftState& b) {
      return a.id < b.id;
    });
    ended_.insert(ended_.end(), done.begin(), done.end());
    active_.erase(ended, active_.end());
  }
  ++step_;
  return events;
}

}  // namespace atc
