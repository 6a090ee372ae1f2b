#include "airspace_sim/scenario/procedural.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "airspace_sim/geo/local_projection.h"
#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/scenario/scenario_error.h"
#include "airspace_sim/scenario/scenario_file.h"

namespace atc {
namespace {

constexpr double kMetresPerNm = 1852.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Where generated sectors sit (the shipped cases' area): only the local
// geometry matters to the simulation.
constexpr LatLon kCentre{41.5, -93.0};
// A route that neither crosses another nor runs parallel to it must pass
// no closer than this, or the pair is a near-miss geometry with no crossing.
constexpr double kMinMissNm = 10.0;
// Entry points this close to another route put a new aircraft on top of
// its traffic; exits this close make two exit areas one.
constexpr double kMinEntryClearanceNm = 10.0;
constexpr int kMaxAttempts = 10000;

struct Segment {
  Eigen::Vector2d a, b;  // entry, exit (m)
  Eigen::Vector2d dir() const { return (b - a).normalized(); }
};

double point_segment_m(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d d = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (s.a + t * d)).norm();
}

double cross2(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

bool segments_cross(const Segment& s, const Segment& t) {
  const Eigen::Vector2d r = s.b - s.a, q = t.b - t.a;
  const double den = cross2(r, q);
  if (std::abs(den) < 1e-9) return false;  // parallel
  const double u = cross2(t.a - s.a, q) / den, v = cross2(t.a - s.a, r) / den;
  return u > 0.0 && u < 1.0 && v > 0.0 && v < 1.0;
}

double segment_distance_m(const Segment& s, const Segment& t) {
  if (segments_cross(s, t)) return 0.0;
  return std::min({point_segment_m(s.a, t), point_segment_m(s.b, t), point_segment_m(t.a, s), point_segment_m(t.b, s)});
}

double track_angle_deg(const Segment& s, const Segment& t) {
  return std::acos(std::clamp(s.dir().dot(t.dir()), -1.0, 1.0)) * kDegPerRad;
}

SectorSignature signature_of(const std::vector<Segment>& segs) {
  SectorSignature sig;
  sig.routes = static_cast<int>(segs.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      if (segments_cross(segs[i], segs[j])) sig.crossing_deg.push_back(track_angle_deg(segs[i], segs[j]));
    }
  }
  std::sort(sig.crossing_deg.begin(), sig.crossing_deg.end());
  return sig;
}

void check_spec(const ProceduralSpec& s) {
  const auto fail = [](const std::string& why) { throw ScenarioError({{"", 0, 0, "procedural", why}}); };
  if (s.min_routes < 2 || s.max_routes < s.min_routes || s.max_routes > 8) fail("routes must satisfy 2 <= min <= max <= 8");
  if (!(s.min_crossing_deg > 0.0 && s.min_crossing_deg < s.max_crossing_deg && s.max_crossing_deg < 180.0))
    fail("crossing angles must satisfy 0 < min < max < 180 deg");
  if (!(s.min_route_nm >= 50.0 && s.max_route_nm >= s.min_route_nm)) fail("route lengths must satisfy 50 <= min <= max nm");
  if (!(s.min_lo_s > 0.0 && s.max_lo_s >= s.min_lo_s && s.min_width_s >= 0.0 && s.max_width_s >= s.min_width_s))
    fail("inter-arrival ranges must be positive and ordered");
  if (!(s.parallel_probability >= 0.0 && s.parallel_probability <= 1.0)) fail("parallel_probability must be in [0, 1]");
  if (s.total_aircraft < 1) fail("total_aircraft must be at least 1");
}

// One candidate drawn from stream (seed, index, attempt); empty when its
// geometry breaks a rule.
std::vector<Segment> draw_geometry(CounterRng& rng, const ProceduralSpec& spec) {
  const int n = spec.min_routes + static_cast<int>(rng.uniform01() * (spec.max_routes - spec.min_routes + 1));
  const auto in_disc = [&] {
    const double r = spec.crossing_radius_nm * kMetresPerNm * std::sqrt(rng.uniform01());
    const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
    return Eigen::Vector2d(r * std::cos(phi), r * std::sin(phi));
  };
  std::vector<Segment> segs;
  std::vector<double> headings;
  for (int r = 0; r < n; ++r) {
    double heading = 0.0;
    Eigen::Vector2d through;
    if (r == 0) {
      heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
      through = in_disc();
    } else {
      const int ref = std::min(r - 1, static_cast<int>(rng.uniform01() * r));
      const Segment& rs = segs[static_cast<std::size_t>(ref)];
      if (rng.uniform01() < spec.parallel_probability) {
        heading = headings[static_cast<std::size_t>(ref)] + (rng.uniform01() < 0.5 ? 0.0 : std::numbers::pi);
        const Eigen::Vector2d normal(-rs.dir().y(), rs.dir().x());
        const double gap_m = rng.uniform(spec.min_parallel_gap_nm, spec.min_parallel_gap_nm + 25.0) * kMetresPerNm;
        through = 0.5 * (rs.a + rs.b) + (rng.uniform01() < 0.5 ? -gap_m : gap_m) * normal;
      } else {
        const double angle = rng.uniform(spec.min_crossing_deg, spec.max_crossing_deg) / kDegPerRad;
        heading = headings[static_cast<std::size_t>(ref)] + (rng.uniform01() < 0.5 ? -angle : angle);
        through = in_disc();
      }
    }
    const Eigen::Vector2d dir(std::sin(heading), std::cos(heading));  // heading from north, clockwise
    const double length_m = rng.uniform(spec.min_route_nm, spec.max_route_nm) * kMetresPerNm;
    const double before = rng.uniform(0.35, 0.65) * length_m;
    segs.push_back({through - before * dir, through + (length_m - before) * dir});
    headings.push_back(heading);
  }
  for (std::size_t i = 0; i < segs.size(); ++i) {
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      const Segment &s = segs[i], &t = segs[j];
      if (segments_cross(s, t)) {
        const double angle = track_angle_deg(s, t);
        if (angle < spec.min_crossing_deg || angle > spec.max_crossing_deg) return {};
      } else {
        const double angle = track_angle_deg(s, t);
        const bool parallel = angle < 1.0 || angle > 179.0;
        const double need_nm = parallel ? spec.min_parallel_gap_nm : kMinMissNm;
        if (segment_distance_m(s, t) < need_nm * kMetresPerNm) return {};
      }
      if (point_segment_m(s.a, t) < kMinEntryClearanceNm * kMetresPerNm ||
          point_segment_m(t.a, s) < kMinEntryClearanceNm * kMetresPerNm ||
          (s.b - t.b).norm() < kMinEntryClearanceNm * kMetresPerNm) {
        return {};
      }
    }
  }
  return segs;
}

}  // namespace

SectorSignature sector_signature(const Scenario& scenario) {
  LatLon centre{0.0, 0.0};
  if (scenario.centre) {
    centre = *scenario.centre;
  } else {
    for (const RouteSpec& r : scenario.routes) {
      centre.lat_deg += (r.start.lat_deg + r.exit.lat_deg) / (2.0 * static_cast<double>(scenario.routes.size()));
      centre.lon_deg += (r.start.lon_deg + r.exit.lon_deg) / (2.0 * static_cast<double>(scenario.routes.size()));
    }
  }
  const LocalProjection proj(centre);
  std::vector<Segment> segs;
  for (const RouteSpec& r : scenario.routes) segs.push_back({proj.to_local_m(r.start), proj.to_local_m(r.exit)});
  return signature_of(segs);
}

bool resembles(const SectorSignature& a, const SectorSignature& b, double tolerance_deg) {
  if (a.routes != b.routes || a.crossing_deg.size() != b.crossing_deg.size()) return false;
  for (std::size_t i = 0; i < a.crossing_deg.size(); ++i) {
    if (std::abs(a.crossing_deg[i] - b.crossing_deg[i]) > tolerance_deg) return false;
  }
  return true;
}

std::vector<SectorSignature> evaluation_signatures() {
  std::vector<SectorSignature> out;
  for (const char* c : {"A", "B", "C", "D"}) out.push_back(sector_signature(load_scenario(c)));
  return out;
}

Scenario procedural_sector(std::uint64_t seed, std::uint64_t index, const std::vector<SectorSignature>& excluded,
                           const ProceduralSpec& spec) {
  check_spec(spec);
  const LocalProjection proj(kCentre);
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    CounterRng rng(seed, RngPurpose::kProceduralSector, index, static_cast<std::uint64_t>(attempt));
    const std::vector<Segment> segs = draw_geometry(rng, spec);
    if (segs.empty()) continue;
    const SectorSignature sig = signature_of(segs);
    if (std::any_of(excluded.begin(), excluded.end(),
                    [&](const SectorSignature& e) { return resembles(sig, e, spec.resemblance_deg); })) {
      continue;
    }
    Scenario s;
    const std::string id = std::to_string(seed) + ":" + std::to_string(index);
    s.name = "procedural_" + std::to_string(seed) + "_" + std::to_string(index);
    s.source = "procedural:" + id;
    s.description = "procedural sector " + id + ": " + std::to_string(segs.size()) + " routes, " +
                    std::to_string(sig.crossing_deg.size()) + " crossings";
    s.centre = kCentre;
    for (std::size_t r = 0; r < segs.size(); ++r) {
      s.routes.push_back({"r" + std::to_string(r), proj.to_latlon(segs[r].a), proj.to_latlon(segs[r].b)});
    }
    const double lo_s = rng.uniform(spec.min_lo_s, spec.max_lo_s);
    s.traffic.total_aircraft = spec.total_aircraft;
    s.traffic.density = "custom";
    s.traffic.interarrival = {lo_s, lo_s + rng.uniform(spec.min_width_s, spec.max_width_s)};
    return s;
  }
  throw ScenarioError({{"", 0, 0, "procedural",
                        "no sector satisfies the rules after " + std::to_string(kMaxAttempts) + " draws (sector " +
                            std::to_string(index) + " of seed " + std::to_string(seed) + ")"}});
}

}  // namespace atc
