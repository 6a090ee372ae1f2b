// Compiled with -ffp-contract=fast (see doda/CMakeLists.txt) so that
// acc += w * x is one fused multiply-add where the ISA level has one.
#include "doda/nn/small_matmul.h"

#include <array>
#include <cstring>
#include <utility>

#include "doda/nn/register_file.h"

namespace atc::nn {
namespace {

constexpr int kLanes = isa::kFloatsPerVector;
// One vector register of the level: zmm, ymm or xmm.
using Vec = float __attribute__((vector_size(sizeof(float) * kLanes)));

/// Vector registers a tile of kRows row vectors x kCols columns keeps live:
/// its accumulators, one broadcast column value, the weight vectors when
/// several columns reuse them (a single column takes them as memory
/// operands) and, without FMA, the product before its addition.
constexpr int live_registers(int rows, int cols) {
  return rows * cols + (cols > 1 ? rows : 1) + 1 + (isa::kFusedMultiplyAdd ? 0 : 1);
}

/// kRows consecutive row vectors x kCols columns of Y. Enough independent
/// accumulators (kRows * kCols >= 8, 4 FMA latency x 2 ports) hide the FMA
/// latency; each still sums over k in order, so blocking never changes a
/// result.
template <int kRows, int kCols>
void tile(const float* w, int rows, int inner, const float* x, float* y) {
  static_assert(live_registers(kRows, kCols) <= isa::kVectorRegisters, "tile does not fit the register file");
  // Fully unrolled, so that the compiler keeps acc and wv in registers
  // (without it GCC 12 kept some tiles' accumulators on the stack).
  Vec acc[kRows][kCols];
#pragma GCC unroll 16
  for (int r = 0; r < kRows; ++r) {
#pragma GCC unroll 16
    for (int j = 0; j < kCols; ++j) acc[r][j] = Vec{};
  }
  for (int k = 0; k < inner; ++k) {
    const float* wk = w + static_cast<long>(k) * rows;
    Vec wv[kRows];
#pragma GCC unroll 16
    for (int r = 0; r < kRows; ++r) std::memcpy(&wv[r], wk + kLanes * r, sizeof(Vec));
#pragma GCC unroll 16
    for (int j = 0; j < kCols; ++j) {
      const float xj = x[k + static_cast<long>(j) * inner];
#pragma GCC unroll 16
      for (int r = 0; r < kRows; ++r) acc[r][j] += wv[r] * xj;
    }
  }
#pragma GCC unroll 16
  for (int j = 0; j < kCols; ++j) {
#pragma GCC unroll 16
    for (int r = 0; r < kRows; ++r) {
      std::memcpy(y + kLanes * r + static_cast<long>(j) * rows, &acc[r][j], sizeof(Vec));
    }
  }
}

using TileFn = void (*)(const float*, int, int, const float*, float*);

/// Tile shapes by register file: row vectors per tile for a tile of `cols`
/// columns (index = cols, up to the widest tile).
template <int kRegisters>
struct TileShapes;

// 32 zmm (v4): up to 24 accumulators, their weight vectors and a broadcast
// (two row vectors per tile from 7 columns on: a single one made the loads
// the bottleneck, one weight load and a broadcast per multiply-add).
template <>
struct TileShapes<32> {
  static constexpr std::array<int, 13> kRowVectors{0, 8, 8, 4, 4, 4, 4, 2, 2, 2, 2, 2, 2};
};

// 16 ymm (v3) or xmm (v2, baseline): at most 12 accumulators, 2 weight
// vectors, a broadcast and (without FMA) a product; one column keeps 8
// accumulators and reads its weights from memory.
template <>
struct TileShapes<16> {
  static constexpr std::array<int, 7> kRowVectors{0, 8, 4, 2, 2, 2, 2};
};

constexpr auto kRowVectors = TileShapes<isa::kVectorRegisters>::kRowVectors;
constexpr int kMaxCols = static_cast<int>(kRowVectors.size()) - 1;

template <int... kCols>
constexpr std::array<TileFn, sizeof...(kCols) + 1> widest_tiles(std::integer_sequence<int, kCols...>) {
  return {nullptr, &tile<kRowVectors[kCols + 1], kCols + 1>...};
}
template <int... kCols>
constexpr std::array<TileFn, sizeof...(kCols) + 1> single_row_vector_tiles(std::integer_sequence<int, kCols...>) {
  return {nullptr, &tile<1, kCols + 1>...};
}
constexpr auto kTiles = widest_tiles(std::make_integer_sequence<int, kMaxCols>{});
constexpr auto kSingleRowVector = single_row_vector_tiles(std::make_integer_sequence<int, kMaxCols>{});

static_assert(16 % kLanes == 0, "rows % 16 == 0 must cover whole row vectors");

}  // namespace

void small_matmul(const float* w, int rows, int inner, const float* x, int cols, float* y) {
  // Columns in as few tiles as the widest allows, of equal widths (25 on v4:
  // 9, 8, 8, not 12, 12, 1), each streaming W once.
  const int tiles = (cols + kMaxCols - 1) / kMaxCols;
  for (int t = 0, j = 0; t < tiles; ++t) {
    const int n = (cols - j + (tiles - t) - 1) / (tiles - t);
    const float* xj = x + static_cast<long>(j) * inner;
    float* yj = y + static_cast<long>(j) * rows;
    const int step = kLanes * kRowVectors[static_cast<std::size_t>(n)];
    int r = 0;
    for (; r + step <= rows; r += step) kTiles[static_cast<std::size_t>(n)](w + r, rows, inner, xj, yj + r);
    for (; r < rows; r += kLanes) kSingleRowVector[static_cast<std::size_t>(n)](w + r, rows, inner, xj, yj + r);
    j += n;
  }
}

}  // namespace atc::nn
