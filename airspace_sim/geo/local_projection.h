#pragma once
/// @file
/// The sector's local flat-earth frame: an equirectangular projection about
/// the sector centre, x east and y north in metres. Over a 250 nm sector the
/// distance error against the great circle stays under 0.3%.

#include <Eigen/Core>

namespace atc {

/// A geographic position in degrees (WGS-84 latitude, longitude).
struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

class LocalProjection final {
 public:
  /// Projection about `centre`.
  explicit LocalProjection(LatLon centre);

  /// Local position (x east, y north) in metres.
  Eigen::Vector2d to_local_m(LatLon p) const;
  /// Inverse of to_local_m.
  LatLon to_latlon(const Eigen::Vector2d& p_m) const;

  LatLon centre() const { return centre_; }

 private:
  LatLon centre_;
  double cos_lat0_;
};

}  // namespace atc
