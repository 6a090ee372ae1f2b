#include "idl/wire/mapping.h"

#include "airspace_sim/geo/isa.h"

namespace atc::wire {

msg::AircraftState to_msg(const TrackReport& r, const Sector& sector, std::uint64_t run_id) {
  msg::AircraftState s;
  const Route& route = sector.routes().route(r.route);
  const LatLon ll = sector.projection().to_latlon(r.position_m);
  s.aircraft_id(r.id);
  s.run_id(run_id);
  s.step(r.step);
  s.t_s(static_cast<double>(r.step) * sector.decision_interval_s());
  s.route_index(static_cast<std::uint16_t>(r.route));
  s.along_track_m(r.along_track_m);
  s.x_m(r.position_m.x());
  s.y_m(r.position_m.y());
  s.lat_deg(ll.lat_deg);
  s.lon_deg(ll.lon_deg);
  s.heading_deg(route.heading_deg);
  s.tas_mps(r.tas_mps);
  s.cas_mps(isa::tas_to_cas(r.tas_mps, sector.performance().altitude_m));
  s.accel_mps2(r.accel_mps2);
  return s;
}

msg::RadarSweep to_sweep(std::int64_t step, std::span<const TrackReport> reports, const Sector& sector,
                         std::uint64_t run_id) {
  msg::RadarSweep sweep;
  sweep.run_id(run_id);
  sweep.step(step);
  sweep.t_s(static_cast<double>(step) * sector.decision_interval_s());
  sweep.phase(msg::RunPhase::RUN_STEP);
  sweep.reports().reserve(reports.size());
  for (const TrackReport& r : reports) sweep.reports().push_back(to_msg(r, sector, run_id));
  return sweep;
}

TrackReport from_msg(const msg::AircraftState& s) {
  TrackReport r;
  r.id = s.aircraft_id();
  r.step = s.step();
  r.route = s.route_index();
  r.along_track_m = s.along_track_m();
  r.position_m = {s.x_m(), s.y_m()};
  r.tas_mps = s.tas_mps();
  r.accel_mps2 = s.accel_mps2();
  return r;
}

msg::SpeedAction to_msg(Action a) {
  switch (a) {
    case Action::kSlowDown: return msg::SpeedAction::SLOW_DOWN;
    case Action::kHold: return msg::SpeedAction::HOLD;
    case Action::kSpeedUp: return msg::SpeedAction::SPEED_UP;
  }
  return msg::SpeedAction::HOLD;
}

std::optional<Action> from_msg(msg::SpeedAction a) {
  switch (a) {
    case msg::SpeedAction::SLOW_DOWN: return Action::kSlowDown;
    case msg::SpeedAction::HOLD: return Action::kHold;
    case msg::SpeedAction::SPEED_UP: return Action::kSpeedUp;
  }
  return std::nullopt;
}

msg::SeparationEvent to_msg(const SeparationEvent& e, const Sector& sector, std::uint64_t run_id) {
  msg::SeparationEvent m;
  const LatLon a = sector.projection().to_latlon(e.loss.position_a_m);
  const LatLon b = sector.projection().to_latlon(e.loss.position_b_m);
  m.run_id(run_id);
  m.step(e.step);
  m.t_s(e.t_s);
  m.aircraft_a(e.loss.a);
  m.aircraft_b(e.loss.b);
  m.dist_m(e.loss.dist_m);
  m.x_a_m(e.loss.position_a_m.x());
  m.y_a_m(e.loss.position_a_m.y());
  m.x_b_m(e.loss.position_b_m.x());
  m.y_b_m(e.loss.position_b_m.y());
  m.lat_a_deg(a.lat_deg);
  m.lon_a_deg(a.lon_deg);
  m.lat_b_deg(b.lat_deg);
  m.lon_b_deg(b.lon_deg);
  return m;
}

SeparationEvent from_msg(const msg::SeparationEvent& m) {
  SeparationEvent e;
  e.step = m.step();
  e.t_s = m.t_s();
  e.loss.a = m.aircraft_a();
  e.loss.b = m.aircraft_b();
  e.loss.dist_m = m.dist_m();
  e.loss.position_a_m = {m.x_a_m(), m.y_a_m()};
  e.loss.position_b_m = {m.x_b_m(), m.y_b_m()};
  return e;
}

msg::AircraftLifecycle lifecycle_msg(const AircraftState& a, msg::LifecycleEvent event, std::int64_t step,
                                     double t_s, std::uint64_t run_id) {
  msg::AircraftLifecycle m;
  m.aircraft_id(a.id);
  m.run_id(run_id);
  m.event(event);
  m.step(step);
  m.t_s(t_s);
  m.route_index(static_cast<std::uint16_t>(a.route));
  m.speed_changes(static_cast<std::uint32_t>(a.speed_changes));
  m.holds_forced(static_cast<std::uint32_t>(a.holds_forced));
  return m;
}

}  // namespace atc::wire
