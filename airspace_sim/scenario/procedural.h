#pragma once
/// @file
/// Procedurally generated sectors, for training an agent that has to fly
/// sectors it has never seen: 2 to 4 straight routes through a common area,
/// crossing at angles drawn over a range, of varied lengths and entry
/// spacing. Sector i of generator seed s is a pure function of (s, i).
///
/// The evaluation sectors (cases A-D) can never be drawn: every candidate
/// whose crossing-angle signature resembles one of them is redrawn, so an
/// agent trained on these sectors is evaluated on geometry it was not
/// trained on. Selected as `--case procedural:I` or `procedural:S:I`.

#include <cstdint>
#include <vector>

#include "airspace_sim/scenario/scenario.h"

namespace atc {

/// The ranges sectors are drawn from.
struct ProceduralSpec {
  int min_routes = 2;
  int max_routes = 4;
  /// Angle between the tracks of two crossing routes: from a shallow
  /// same-direction merge to a near head-on crossing. Below 15 deg two
  /// routes stay within a few nm of each other for tens of nm, which is a
  /// merge, not a crossing; above 165 deg, a head-on encounter that speed
  /// control alone cannot resolve.
  double min_crossing_deg = 15.0;
  double max_crossing_deg = 165.0;
  /// Chance that a route runs parallel to an earlier one (same or opposite
  /// direction, at least `min_parallel_gap_nm` away), as case B's r0 and r1.
  double parallel_probability = 0.2;
  double min_parallel_gap_nm = 15.0;
  double min_route_nm = 100.0;
  double max_route_nm = 250.0;
  /// The crossing points lie within this radius of the sector centre.
  double crossing_radius_nm = 25.0;
  /// Inter-arrival window [lo, hi] with lo drawn in [min_lo_s, max_lo_s] and
  /// hi - lo in [min_width_s, max_width_s]: spans the paper's high density
  /// (156-180 s) to beyond its default (180-360 s).
  double min_lo_s = 150.0;
  double max_lo_s = 300.0;
  double min_width_s = 20.0;
  double max_width_s = 180.0;
  int total_aircraft = 30;
  /// Two sectors resemble each other when their signatures have the same
  /// number of routes and of crossings and every sorted crossing angle lies
  /// within this of the other's.
  double resemblance_deg = 8.0;
};

/// What tells sectors apart for the exclusion rule: route count and the
/// sorted angles (deg, 0-180) between the tracks of every pair of routes
/// that cross.
struct SectorSignature {
  int routes = 0;
  std::vector<double> crossing_deg;
};

/// The signature of `scenario`'s route geometry.
SectorSignature sector_signature(const Scenario& scenario);

/// True when a and b are alike within `tolerance_deg` (see ProceduralSpec).
bool resembles(const SectorSignature& a, const SectorSignature& b, double tolerance_deg);

/// The signatures of the shipped evaluation cases A-D (read from their files).
std::vector<SectorSignature> evaluation_signatures();

/// Sector `index` of generator `seed`: never resembles any of `excluded`.
/// Throws ScenarioError if the spec is inconsistent.
Scenario procedural_sector(std::uint64_t seed, std::uint64_t index, const std::vector<SectorSignature>& excluded,
                           const ProceduralSpec& spec = {});

}  // namespace atc
