#pragma once
/// @file
/// Paired comparisons of two policies flown on the same seeds (the same
/// traffic): the mean difference with its 95% CI, the paired t-test and the
/// Wilcoxon signed-rank test (normal approximation with tie and continuity
/// corrections), both two-sided.

#include <span>

namespace atc {

struct PairedComparison {
  int n = 0;                    // pairs
  double mean_difference = 0.0; // mean of (a - b)
  double ci95_half_width = 0.0;
  double t_statistic = 0.0;
  double t_p_value = 1.0;       // paired t-test
  double wilcoxon_z = 0.0;
  double wilcoxon_p_value = 1.0;
  int nonzero_pairs = 0;        // pairs that differ (the signed-rank test's n)
};

/// Compares a[i] with b[i]. Requires a.size() == b.size() (throws
/// std::invalid_argument otherwise).
PairedComparison compare_paired(std::span<const double> a, std::span<const double> b);

}  // namespace atc
