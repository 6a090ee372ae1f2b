#pragma once
/// @file
/// Y = W X for the network's execution-time shapes: W a column-major weight
/// matrix whose row count is a multiple of 16, X a few columns (one decision
/// has 1 to 25). Eigen's GEMM packs W on every call, which at these widths
/// costs more than the arithmetic; here each 16-row block of W streams from
/// cache once per tile of up to 12 columns, with the tile's 16 x 12
/// accumulators in vector registers.
///
/// Every output element is summed over the inner dimension in order, one
/// fused multiply-add per term, whatever the number of columns: a state's
/// result does not depend on what else shares its batch.

namespace atc::nn {

/// Y (rows x cols, leading dimension rows) = W (rows x inner, column-major,
/// leading dimension rows) * X (inner x cols, leading dimension inner).
/// Requires rows % 16 == 0.
void small_matmul(const float* w, int rows, int inner, const float* x, int cols, float* y);

}  // namespace atc::nn
