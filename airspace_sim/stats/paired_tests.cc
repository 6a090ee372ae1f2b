#include "airspace_sim/stats/paired_tests.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "airspace_sim/stats/summary_stats.h"

namespace atc {

PairedComparison compare_paired(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) throw std::invalid_argument("compare_paired: samples of different sizes");
  PairedComparison c;
  c.n = static_cast<int>(a.size());
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const MeanCi m = mean_ci95(d);
  c.mean_difference = m.mean;
  c.ci95_half_width = m.half_width;
  if (c.n >= 2 && m.sd > 0.0) {
    c.t_statistic = m.mean / (m.sd / std::sqrt(static_cast<double>(c.n)));
    const boost::math::students_t t(static_cast<double>(c.n - 1));
    c.t_p_value = 2.0 * boost::math::cdf(boost::math::complement(t, std::abs(c.t_statistic)));
  } else if (c.n >= 2 && m.mean != 0.0) {  // every pair differs by the same amount
    c.t_p_value = 0.0;
  }

  // Wilcoxon signed-rank on the nonzero differences, average ranks for ties.
  std::vector<double> nz;
  for (double v : d) {
    if (v != 0.0) nz.push_back(v);
  }
  c.nonzero_pairs = static_cast<int>(nz.size());
  if (nz.empty()) return c;
  std::vector<std::size_t> order(nz.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return std::abs(nz[x]) < std::abs(nz[y]); });
  std::vector<double> rank(nz.size());
  double tie_term = 0.0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && std::abs(nz[order[j + 1]]) == std::abs(nz[order[i]])) ++j;
    const double r = 0.5 * static_cast<double>(i + j) + 1.0;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = r;
    i = j + 1;
  }
  double w_plus = 0.0;
  for (std::size_t i = 0; i < nz.size(); ++i) w_plus += nz[i] > 0 ? rank[i] : 0.0;
  const double n = static_cast<double>(nz.size());
  const double mean_w = n * (n + 1) / 4.0;
  const double var_w = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
  if (var_w <= 0.0) return c;
  const double dev = std::abs(w_plus - mean_w) - 0.5;  // continuity correction
  c.wilcoxon_z = std::copysign(std::max(dev, 0.0) / std::sqrt(var_w), w_plus - mean_w);
  const boost::math::normal z;
  c.wilcoxon_p_value = 2.0 * boost::math::cdf(boost::math::complement(z, std::abs(c.wilcoxon_z)));
  return c;
}

}  // namespace atc
