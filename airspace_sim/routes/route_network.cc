#include "airspace_sim/routes/route_network.h"

#include <algorithm>
#include <cmath>

#include "airspace_sim/geo/units.h"

namespace atc {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::optional<Crossing> intersect(const Route& a, const Route& b) {
  const Eigen::Vector2d da = a.exit_m - a.start_m;
  const Eigen::Vector2d db = b.exit_m - b.start_m;
  const double denom = cross2(da, db);
  if (std::abs(denom) < 1e-9 * da.norm() * db.norm()) return std::nullopt;  // parallel
  const Eigen::Vector2d w = b.start_m - a.start_m;
  const double ta = cross2(w, db) / denom;
  const double tb = cross2(w, da) / denom;
  if (ta < 0.0 || ta > 1.0 || tb < 0.0 || tb > 1.0) return std::nullopt;
  Crossing c;
  c.along_a_m = ta * a.length_m;
  c.along_b_m = tb * b.length_m;
  c.point_m = a.position_at(c.along_a_m);
  const double cosine = std::clamp(a.direction.dot(b.direction), -1.0, 1.0);
  c.angle_deg = units::rad_to_deg(std::acos(cosine));
  return c;
}

}  // namespace

Route make_route(std::string name, const Eigen::Vector2d& start_m, const Eigen::Vector2d& exit_m) {
  Route r;
  r.name = std::move(name);
  r.start_m = start_m;
  r.exit_m = exit_m;
  r.length_m = (exit_m - start_m).norm();
  r.direction = (exit_m - start_m) / r.length_m;
  double hdg = units::rad_to_deg(std::atan2(r.direction.x(), r.direction.y()));
  r.heading_deg = hdg < 0.0 ? hdg + 360.0 : hdg;
  return r;
}

RouteNetwork::RouteNetwork(std::vector<Route> routes) : routes_(std::move(routes)) {
  const int n = size();
  crossings_.resize(static_cast<std::size_t>(n * n));
  for (int a = 0; a < n; ++a) {
    max_length_m_ = std::max(max_length_m_, routes_[static_cast<std::size_t>(a)].length_m);
    for (int b = 0; b < n; ++b) {
      if (a != b) crossings_[static_cast<std::size_t>(a * n + b)] = intersect(route(a), route(b));
    }
  }
}

int RouteNetwork::crossing_count() const {
  int count = 0;
  for (int a = 0; a < size(); ++a) {
    for (int b = a + 1; b < size(); ++b) count += crossing(a, b).has_value() ? 1 : 0;
  }
  return count;
}

}  // namespace atc
