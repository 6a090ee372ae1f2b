#include "airspace_sim/observation/observation.h"

#include <algorithm>
#include <cmath>

namespace atc {
namespace {

float clip01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

struct Candidate {
  const TrackReport* track;
  double dist_m;
  double own_to_crossing_m;
  double intruder_to_crossing_m;
};

/// The features an aircraft contributes about itself (first four of both vectors).
void own_features(const Sector& sector, const TrackReport& t, double inv_max_d, float* out) {
  const Performance& perf = sector.performance();
  const Route& route = sector.routes().route(t.route);
  const int n_routes = sector.routes().size();
  out[0] = clip01((route.length_m - t.along_track_m) * inv_max_d);
  out[1] = clip01((t.tas_mps - perf.tas_min_mps) / (perf.tas_max_mps - perf.tas_min_mps));
  out[2] = n_routes > 1 ? clip01(static_cast<double>(t.route) / (n_routes - 1)) : 0.0f;
  out[3] = t.accel_mps2 > 0.0 ? 1.0f : (t.accel_mps2 < 0.0 ? 0.0f : 0.5f);
}

}  // namespace

void observe(const Sector& sector, const ObservationConfig& config, const TrackReport& own,
             std::span<const TrackReport> traffic, Observation& out) {
  const RouteNetwork& routes = sector.routes();
  const double inv_max_d = 1.0 / routes.max_length_m();

  own_features(sector, own, inv_max_d, out.ownship.data());
  out.ownship(4) = clip01(sector.los_radius_m() * inv_max_d);

  // Same-route aircraft ahead and behind, crossing-route aircraft before the crossing.
  std::vector<Candidate> ahead, behind, crossing;
  for (const TrackReport& t : traffic) {
    if (t.id == own.id) continue;
    const double dist = (t.position_m - own.position_m).norm();
    if (dist > config.range_m) continue;
    if (t.route == own.route) {
      (t.along_track_m >= own.along_track_m ? ahead : behind).push_back({&t, dist, 0.0, 0.0});
      continue;
    }
    const std::optional<Crossing>& c = routes.crossing(own.route, t.route);
    if (!c) continue;
    const double own_left = c->along_a_m - own.along_track_m;
    const double intruder_left = c->along_b_m - t.along_track_m;
    if (own_left <= 0.0 || intruder_left <= 0.0) continue;  // one has passed the crossing
    crossing.push_back({&t, dist, own_left, intruder_left});
  }
  const auto nearer = [](const Candidate& a, const Candidate& b) {
    return a.dist_m != b.dist_m ? a.dist_m < b.dist_m : a.track->id < b.track->id;
  };
  std::sort(ahead.begin(), ahead.end(), nearer);
  std::sort(behind.begin(), behind.end(), nearer);
  if (static_cast<int>(ahead.size()) > config.same_route_ahead) ahead.resize(static_cast<std::size_t>(config.same_route_ahead));
  if (static_cast<int>(behind.size()) > config.same_route_behind) behind.resize(static_cast<std::size_t>(config.same_route_behind));
  std::vector<Candidate> all = std::move(crossing);
  all.insert(all.end(), ahead.begin(), ahead.end());
  all.insert(all.end(), behind.begin(), behind.end());
  std::sort(all.begin(), all.end(), nearer);
  if (static_cast<int>(all.size()) > config.max_intruders) all.resize(static_cast<std::size_t>(config.max_intruders));

  const auto k = static_cast<Eigen::Index>(all.size());
  out.intruders.resize(kIntruderFeatures, k);
  out.intruder_ids.resize(all.size());
  out.nearest_intruder_m = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < k; ++i) {
    const Candidate& c = all[static_cast<std::size_t>(i)];
    float* col = out.intruders.col(i).data();
    own_features(sector, *c.track, inv_max_d, col);
    col[4] = clip01(c.dist_m * inv_max_d);
    col[5] = clip01(c.own_to_crossing_m * inv_max_d);
    col[6] = clip01(c.intruder_to_crossing_m * inv_max_d);
    out.intruder_ids[static_cast<std::size_t>(i)] = c.track->id;
    out.nearest_intruder_m = std::min(out.nearest_intruder_m, c.dist_m);
  }
}

Observation observe(const Sector& sector, const ObservationConfig& config, const TrackReport& own,
                    std::span<const TrackReport> traffic) {
  Observation out;
  observe(sector, config, own, traffic, out);
  return out;
}

}  // namespace atc
