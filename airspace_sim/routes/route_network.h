#pragma once
/// @file
/// The sector's straight routes in the local frame and every pairwise
/// crossing, computed once per scenario.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "airspace_sim/geo/local_projection.h"

namespace atc {

/// A straight route in the local frame (metres).
struct Route {
  std::string name;
  Eigen::Vector2d start_m;
  Eigen::Vector2d exit_m;
  Eigen::Vector2d direction;  // unit vector start -> exit
  double length_m = 0.0;
  double heading_deg = 0.0;   // true track, clockwise from north

  /// Position after flying `along_track_m` from the start.
  Eigen::Vector2d position_at(double along_track_m) const { return start_m + direction * along_track_m; }
};

/// Where two routes cross: along-track distances from each route's start.
struct Crossing {
  Eigen::Vector2d point_m;
  double along_a_m = 0.0;  // on the first route of the pair asked for
  double along_b_m = 0.0;  // on the second
  double angle_deg = 0.0;  // between the two directions, 0..180
};

class RouteNetwork final {
 public:
  RouteNetwork(std::vector<Route> routes);

  int size() const { return static_cast<int>(routes_.size()); }
  const Route& route(int index) const { return routes_.at(static_cast<std::size_t>(index)); }
  const std::vector<Route>& routes() const { return routes_; }

  /// The crossing of routes a and b (a != b), along_a on a, along_b on b;
  /// nullopt when the segments do not cross.
  const std::optional<Crossing>& crossing(int a, int b) const {
    return crossings_[static_cast<std::size_t>(a * size() + b)];
  }
  int crossing_count() const;
  double max_length_m() const { return max_length_m_; }

 private:
  std::vector<Route> routes_;
  std::vector<std::optional<Crossing>> crossings_;  // size() x size(), row = first route
  double max_length_m_ = 0.0;
};

/// Builds a route from projected end points.
Route make_route(std::string name, const Eigen::Vector2d& start_m, const Eigen::Vector2d& exit_m);

}  // namespace atc
