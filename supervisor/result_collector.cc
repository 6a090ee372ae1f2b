#include "supervisor/result_collector.h"

#include "idl/wire/mapping.h"

namespace atc {

bool ResultCollector::on_lifecycle(const msg::AircraftLifecycle& e) {
  if (e.run_id() != run_id_) return false;
  AircraftOutcome& o = aircraft_[e.aircraft_id()];
  o.id = e.aircraft_id();
  o.route = e.route_index();
  switch (e.event()) {
    case msg::LifecycleEvent::SPAWNED:
      o.spawn_t_s = e.t_s();
      break;
    case msg::LifecycleEvent::EXITED:
    case msg::LifecycleEvent::LOST_SEPARATION:
      o.end_t_s = e.t_s();
      o.status = e.event() == msg::LifecycleEvent::EXITED ? FlightStatus::kExited : FlightStatus::kLostSeparation;
      o.speed_changes = static_cast<int>(e.speed_changes());
      o.holds_forced = static_cast<int>(e.holds_forced());
      break;
  }
  return true;
}

bool ResultCollector::on_separation(const msg::SeparationEvent& e) {
  if (e.run_id() != run_id_) return false;
  violations_.push_back(wire::from_msg(e));
  return true;
}

bool ResultCollector::on_clock(const msg::SimClock& c) {
  if (c.run_id() != run_id_) return false;
  step_ = c.step();
  t_s_ = c.t_s();
  reports_lost_ = c.reports_lost();
  advisories_rejected_ = c.advisories_rejected();
  if (c.phase() == msg::RunPhase::RUN_FINISHED || c.phase() == msg::RunPhase::RUN_ABORTED) {
    final_ = true;
    aborted_ = c.phase() == msg::RunPhase::RUN_ABORTED;
  }
  return true;
}

bool ResultCollector::is_active(AircraftId id) const {
  const auto it = aircraft_.find(id);
  return it != aircraft_.end() && it->second.status == FlightStatus::kActive;
}

bool ResultCollector::has_ended(AircraftId id) const {
  const auto it = aircraft_.find(id);
  return it != aircraft_.end() && it->second.status != FlightStatus::kActive;
}

int ResultCollector::active_count() const {
  int n = 0;
  for (const auto& [id, o] : aircraft_) n += o.status == FlightStatus::kActive ? 1 : 0;
  return n;
}

int ResultCollector::ended_count() const { return static_cast<int>(aircraft_.size()) - active_count(); }

// The final clock can overtake lifecycle events still being repaired (other
// topics, other writers' queues): wait for every scheduled aircraft's end.
bool ResultCollector::finished() const {
  return final_ && active_count() == 0 && static_cast<std::size_t>(ended_count()) >= expected_aircraft_;
}

bool ResultCollector::on_sweep(const msg::RadarSweep& s) {
  if (s.run_id() != run_id_ || s.phase() != msg::RunPhase::RUN_STEP || s.step() < 0) return false;
  std::vector<TrackPoint>& points = tracks_by_step_[s.step()];
  points.clear();
  for (const msg::AircraftState& r : s.reports()) points.push_back(track_point(wire::from_msg(r)));
  return true;
}

std::vector<std::int64_t> ResultCollector::missing_sweeps() const {
  std::vector<std::int64_t> missing;
  for (std::int64_t k = 0; k < step_; ++k) {
    if (!tracks_by_step_.contains(k)) missing.push_back(k);
  }
  return missing;
}

SimulationResult ResultCollector::result(int index, std::uint64_t seed) const {
  std::vector<AircraftOutcome> outcomes;
  for (const auto& [id, o] : aircraft_) outcomes.push_back(o);
  SimulationResult r = summarize(std::move(outcomes), violations_, index, seed, step_, t_s_);
  r.reports_lost = reports_lost_;
  r.samples_rejected = advisories_rejected_;
  for (const auto& [step, points] : tracks_by_step_) r.tracks.insert(r.tracks.end(), points.begin(), points.end());
  return r;
}

}  // namespace atc
