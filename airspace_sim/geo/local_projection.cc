#include "airspace_sim/geo/local_projection.h"

#include <cmath>

#include "airspace_sim/geo/units.h"

namespace atc {
namespace {
constexpr double kEarthRadiusM = 6371000.0;  // mean radius
}

LocalProjection::LocalProjection(LatLon centre)
    : centre_(centre), cos_lat0_(std::cos(units::deg_to_rad(centre.lat_deg))) {}

Eigen::Vector2d LocalProjection::to_local_m(LatLon p) const {
  return {kEarthRadiusM * cos_lat0_ * units::deg_to_rad(p.lon_deg - centre_.lon_deg),
          kEarthRadiusM * units::deg_to_rad(p.lat_deg - centre_.lat_deg)};
}

LatLon LocalProjection::to_latlon(const Eigen::Vector2d& p_m) const {
  return {centre_.lat_deg + units::rad_to_deg(p_m.y() / kEarthRadiusM),
          centre_.lon_deg + units::rad_to_deg(p_m.x() / (kEarthRadiusM * cos_lat0_))};
}

}  // namespace atc
