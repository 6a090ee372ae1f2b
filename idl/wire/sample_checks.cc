#include "idl/wire/sample_checks.h"

#include <cmath>

namespace atc::wire {
namespace {

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::string check_state(const msg::AircraftState& s, const Sector& sector, std::uint64_t run_id) {
  if (s.run_id() != run_id) return "state of another run (" + std::to_string(s.run_id()) + ")";
  if (s.step() < 0) return "negative step";
  for (double v : {s.t_s(), s.along_track_m(), s.x_m(), s.y_m(), s.lat_deg(), s.lon_deg(), s.heading_deg(),
                   s.tas_mps(), s.cas_mps(), s.accel_mps2()}) {
    if (!finite(v)) return "non-finite field";
  }
  if (s.route_index() >= sector.routes().size()) return "unknown route " + std::to_string(s.route_index());
  const Route& r = sector.routes().route(s.route_index());
  if (s.along_track_m() < 0.0 || s.along_track_m() > r.length_m) return "along-track distance off the route";
  const Performance& p = sector.performance();
  if (s.tas_mps() < 0.5 * p.tas_min_mps || s.tas_mps() > 1.5 * p.tas_max_mps) return "speed out of range";
  if (std::abs(std::abs(s.accel_mps2()) - p.accel_mps2) > 1e-9 && s.accel_mps2() != 0.0) return "bad acceleration";
  const Eigen::Vector2d on_route = r.position_at(s.along_track_m());
  if ((on_route - Eigen::Vector2d(s.x_m(), s.y_m())).norm() > 1.0) return "position not on its route";
  return "";
}

std::string check_advisory(const msg::SpeedAdvisory& a, std::uint64_t run_id, std::int64_t step) {
  if (a.run_id() != run_id) return "advisory of another run (" + std::to_string(a.run_id()) + ")";
  if (a.step() != step) {
    return (a.step() < step ? "stale advisory (step " : "advisory for a future step (") + std::to_string(a.step()) +
           ", now " + std::to_string(step) + ")";
  }
  const auto v = static_cast<std::uint32_t>(a.action());
  if (v > 2) return "action outside the enumeration (" + std::to_string(v) + ")";
  float sum = 0.0f;
  for (float s : {a.share_slow_down(), a.share_hold(), a.share_speed_up()}) {
    if (!std::isfinite(s) || s < 0.0f || s > 1.0f) return "share out of [0, 1]";
    sum += s;
  }
  if (std::abs(sum - 1.0f) > 1e-3f) return "shares do not sum to 1";
  return "";
}

}  // namespace atc::wire
