#pragma once
/// @file
/// Sample statistics for result tables: mean with a Student-t 95% interval.

#include <span>

namespace atc {

struct MeanCi {
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation
  double half_width = 0.0;  // 95% CI half-width (t, n-1 dof); 0 when n < 2
  int n = 0;
  double min = 0.0;
  double max = 0.0;
};

MeanCi mean_ci95(std::span<const double> values);

/// Two-sided Student-t quantile for confidence `level` (e.g. 0.95) and `dof`.
double t_quantile(double level, int dof);

}  // namespace atc
