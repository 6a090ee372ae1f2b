#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include <Eigen/Core>

#include "doda/nn/register_file.h"
#include "doda/nn/small_matmul.h"

namespace atc::nn {
namespace {

// The kernel's arithmetic written out: each output summed over the inner
// dimension in order, one fused multiply-add per term on levels with FMA
// (v3, v4), a rounded product then a sum without (v2, baseline; the tests
// are compiled with -ffp-contract=off, so a * b + c stays two roundings).
Eigen::MatrixXf in_order_reference(const Eigen::MatrixXf& w, const Eigen::MatrixXf& x) {
  Eigen::MatrixXf y(w.rows(), x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      float acc = 0.0f;
      for (Eigen::Index k = 0; k < w.cols(); ++k) {
        acc = isa::kFusedMultiplyAdd ? std::fma(w(i, k), x(k, j), acc) : acc + w(i, k) * x(k, j);
      }
      y(i, j) = acc;
    }
  }
  return y;
}

Eigen::MatrixXf product(const Eigen::MatrixXf& w, const Eigen::MatrixXf& x) {
  Eigen::MatrixXf y(w.rows(), x.cols());
  small_matmul(w.data(), static_cast<int>(w.rows()), static_cast<int>(w.cols()), x.data(),
               static_cast<int>(x.cols()), y.data());
  return y;
}

// Every tile shape of every level: all column counts up to two tiles and a
// half of the widest (12 columns on v4, 6 on v3 and below), row counts that
// leave remainders after the widest row blocks, the network's inner sizes.
constexpr int kRowCounts[] = {16, 48, 128, 144, 256};
constexpr int kInnerSizes[] = {1, 5, 7, 128, 256};
constexpr int kMaxTestedCols = 30;

// On this build's ISA level the kernel equals the in-order sum bit for bit:
// on v4 that is the arithmetic the shipped model's committed results were
// made with, whatever tile shapes compute it.
TEST(SmallMatmul, EqualsTheInOrderSumBitForBitOnThisIsaLevel) {
  for (int rows : kRowCounts) {
    for (int inner : kInnerSizes) {
      for (int cols = 1; cols <= kMaxTestedCols; ++cols) {
        const Eigen::MatrixXf w = Eigen::MatrixXf::Random(rows, inner), x = Eigen::MatrixXf::Random(inner, cols);
        ASSERT_EQ(product(w, x), in_order_reference(w, x))
            << rows << "x" << inner << " times " << inner << "x" << cols << " on " << isa::kLevel;
      }
    }
  }
}

// Against Eigen's GEMM (the reference kernel, Kernel::kReference) every
// element is within the forward error bound of a sum of `inner` products,
// 2 * inner * FLT_EPSILON * sum_k |w_ik x_kj|, on every level.
TEST(SmallMatmul, MatchesEigenWithinTheSummationErrorBound) {
  for (int rows : kRowCounts) {
    for (int cols : {1, 2, 3, 5, 7, 12, 13, 25, 40}) {
      const int inner = 256;
      const Eigen::MatrixXf w = Eigen::MatrixXf::Random(rows, inner), x = Eigen::MatrixXf::Random(inner, cols);
      const Eigen::MatrixXf y = product(w, x);
      const Eigen::MatrixXf ref = w * x;
      const Eigen::MatrixXf bound = 2.0f * static_cast<float>(inner) * FLT_EPSILON * (w.cwiseAbs() * x.cwiseAbs());
      for (Eigen::Index j = 0; j < cols; ++j) {
        for (Eigen::Index i = 0; i < rows; ++i) {
          ASSERT_LE(std::abs(y(i, j) - ref(i, j)), bound(i, j)) << "(" << i << ", " << j << ") of " << rows << "x" << cols;
        }
      }
    }
  }
}

// A column's result is the same bits whether it is computed alone or among
// others (batch independence), on every level.
TEST(SmallMatmul, AColumnsResultIsIndependentOfItsBatch) {
  for (int rows : kRowCounts) {
    for (int cols = 1; cols <= kMaxTestedCols; ++cols) {
      const int inner = 256;
      const Eigen::MatrixXf w = Eigen::MatrixXf::Random(rows, inner), x = Eigen::MatrixXf::Random(inner, cols);
      const Eigen::MatrixXf y = product(w, x);
      for (int j = 0; j < cols; ++j) {
        ASSERT_EQ(product(w, x.col(j)), y.col(j)) << "column " << j << " of " << cols << ", rows " << rows;
      }
    }
  }
}

}  // namespace
}  // namespace atc::nn
