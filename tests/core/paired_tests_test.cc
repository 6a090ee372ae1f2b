#include <gtest/gtest.h>

#include <cmath>

#include "airspace_sim/stats/paired_tests.h"
#include "airspace_sim/stats/summary_stats.h"

namespace atc {
namespace {

// Reference values from scipy 1.10: stats.ttest_rel(a, b) and
// stats.wilcoxon(a, b, zero_method='wilcox', correction=True, method='approx').
TEST(PairedTests, MatchesReferenceValues) {
  const std::vector<double> a{29, 30, 28, 30, 27, 30, 29, 30, 26, 30};
  const std::vector<double> b{26, 28, 28, 27, 25, 30, 24, 28, 26, 27};
  const PairedComparison c = compare_paired(a, b);
  // differences: 3 2 0 3 2 0 5 2 0 3 -> mean 2.0, sd 1.633
  EXPECT_EQ(c.n, 10);
  EXPECT_NEAR(c.mean_difference, 2.0, 1e-12);
  EXPECT_NEAR(c.t_statistic, 3.8729833462074175, 1e-9);
  EXPECT_NEAR(c.t_p_value, 0.003771557558705979, 1e-9);
  EXPECT_EQ(c.nonzero_pairs, 7);
  // W+ = 28 (all positive), n = 7, ties {2,2,2},{3,3,3}: z = (28-14-0.5)/sqrt(35-1) = 2.3152
  EXPECT_NEAR(c.wilcoxon_z, 2.3152, 1e-3);
  EXPECT_NEAR(c.wilcoxon_p_value, 0.02060029908628238, 1e-9);
}

TEST(PairedTests, NoDifferenceIsNotSignificant) {
  const std::vector<double> a{1, 2, 3, 4}, b{1, 2, 3, 4};
  const PairedComparison c = compare_paired(a, b);
  EXPECT_EQ(c.mean_difference, 0.0);
  EXPECT_EQ(c.t_p_value, 1.0);
  EXPECT_EQ(c.wilcoxon_p_value, 1.0);
  EXPECT_THROW(compare_paired(a, std::vector<double>{1.0}), std::invalid_argument);
}

TEST(SummaryStats, StudentTInterval) {
  const std::vector<double> v{28, 30, 29, 27, 30};
  const MeanCi m = mean_ci95(v);
  EXPECT_NEAR(m.mean, 28.8, 1e-12);
  EXPECT_NEAR(m.sd, 1.30384, 1e-5);
  EXPECT_NEAR(m.half_width, 2.776445 * 1.30384 / std::sqrt(5.0), 1e-4);  // t(0.975, 4) = 2.776445
}

}  // namespace
}  // namespace atc
