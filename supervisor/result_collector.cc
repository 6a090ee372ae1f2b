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

bool ResultCollector::finished() const { return final_ && active_count() == 0; }

SimulationResult ResultCollector::result(int index, std::uint64_t seed) const {
  std::vector<AircraftOutcome> outcomes;
  for (const auto& [id, o] : aircraft_) outcomes.push_back(o);
  SimulationResult r = summarize(std::move(outcomes), violations_, index, seed, step_, t_s_);
  r.reports_lost = reports_lost_;
  r.samples_rejected = advisories_rejected_;
  return r;
}

}  // namespace atc
