#include <gtest/gtest.h>

#include <Eigen/Core>

#include "doda/nn/small_matmul.h"

namespace atc::nn {
namespace {

// Agrees with Eigen's product, and a column's result is the same bits
// whether it is computed alone or among others (batch independence).
TEST(SmallMatmul, MatchesEigenAndIsIndependentOfTheBatch) {
  for (int rows : {16, 128, 256}) {
    for (int cols : {1, 2, 3, 5, 7, 12, 13, 25, 40}) {
      const int inner = 256;
      Eigen::MatrixXf w = Eigen::MatrixXf::Random(rows, inner), x = Eigen::MatrixXf::Random(inner, cols);
      Eigen::MatrixXf y(rows, cols);
      small_matmul(w.data(), rows, inner, x.data(), cols, y.data());
      const Eigen::MatrixXf ref = w * x;
      EXPECT_LT((y - ref).cwiseAbs().maxCoeff(), 1e-4f) << rows << "x" << cols;
      for (int j = 0; j < cols; ++j) {
        Eigen::VectorXf alone(rows);
        small_matmul(w.data(), rows, inner, x.col(j).data(), 1, alone.data());
        ASSERT_EQ(alone, y.col(j)) << "column " << j << " of " << cols << ", rows " << rows;
      }
    }
  }
}

}  // namespace
}  // namespace atc::nn
