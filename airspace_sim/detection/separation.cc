#include "airspace_sim/detection/separation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace atc {

std::vector<SeparationLoss> find_separation_losses(std::span<const PositionSample> aircraft,
                                                   double radius_m) {
  std::vector<std::size_t> order(aircraft.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return aircraft[i].position_m.x() < aircraft[j].position_m.x();
  });
  std::vector<SeparationLoss> losses;
  const double r2 = radius_m * radius_m;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const PositionSample& p = aircraft[order[i]];
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const PositionSample& q = aircraft[order[j]];
      if (q.position_m.x() - p.position_m.x() >= radius_m) break;
      const double d2 = (q.position_m - p.position_m).squaredNorm();
      if (d2 < r2) {
        const bool p_first = p.id < q.id;
        const PositionSample& a = p_first ? p : q;
        const PositionSample& b = p_first ? q : p;
        losses.push_back({a.id, b.id, std::sqrt(d2), a.position_m, b.position_m});
      }
    }
  }
  std::sort(losses.begin(), losses.end(), [](const SeparationLoss& x, const SeparationLoss& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return losses;
}

}  // namespace atc
