#pragma once
/// @file
/// Y = W X for the network's execution-time shapes: W a column-major weight
/// matrix whose row count is a multiple of 16, X a few columns (one decision
/// has 1 to 25). Eigen's GEMM packs W on every call, which at these widths
/// costs more than the arithmetic; here W streams from cache once per tile
/// of columns, with the tile's accumulators in vector registers.
///
/// Tile shapes fit the register file of the ISA level the build is compiled
/// for (ATC_ISA, register_file.h), chosen at compile time: on x86-64-v4 up
/// to 2 zmm row vectors x 12 columns (24 accumulators of 32 registers), on
/// x86-64-v3 up to 2 ymm x 6 (12 of 16), on v2 and baseline the same in
/// SSE2 xmm registers, which every x86-64 has.
///
/// Every output element is summed over the inner dimension in order, one
/// fused multiply-add per term (v2 and baseline have no FMA: a rounded
/// product, then the sum), whatever the number of columns and the tile
/// shapes: a state's result does not depend on what else shares its batch,
/// and v3 and v4 give the same bits.

namespace atc::nn {

/// Y (rows x cols, leading dimension rows) = W (rows x inner, column-major,
/// leading dimension rows) * X (inner x cols, leading dimension inner).
/// Requires rows % 16 == 0.
void small_matmul(const float* w, int rows, int inner, const float* x, int cols, float* y);

}  // namespace atc::nn
