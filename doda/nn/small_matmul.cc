// Compiled with -ffp-contract=fast (see doda/CMakeLists.txt) so that
// acc += w * x is one fused multiply-add.
#include "doda/nn/small_matmul.h"

#include <algorithm>
#include <cstring>

namespace atc::nn {
namespace {

// 16 floats: one AVX-512 register, two AVX2 registers.
using Vec16 = float __attribute__((vector_size(64)));

/// kRows consecutive 16-row blocks x kCols columns of Y. Enough independent
/// accumulators (kRows * kCols >= 8) hide the FMA latency; each still sums
/// over k in order, so blocking never changes a result.
template <int kRows, int kCols>
void tile(const float* w, int rows, int inner, const float* x, float* y) {
  Vec16 acc[kRows][kCols];
  for (auto& row : acc) {
    for (auto& a : row) a = Vec16{};
  }
  for (int k = 0; k < inner; ++k) {
    const float* wk = w + static_cast<long>(k) * rows;
    Vec16 wv[kRows];
    for (int r = 0; r < kRows; ++r) std::memcpy(&wv[r], wk + 16 * r, sizeof(Vec16));
    for (int j = 0; j < kCols; ++j) {
      const float xj = x[k + static_cast<long>(j) * inner];
      for (int r = 0; r < kRows; ++r) acc[r][j] += wv[r] * xj;
    }
  }
  for (int j = 0; j < kCols; ++j) {
    for (int r = 0; r < kRows; ++r) std::memcpy(y + 16 * r + static_cast<long>(j) * rows, &acc[r][j], sizeof(Vec16));
  }
}

using TileFn = void (*)(const float*, int, int, const float*, float*);

/// Row blocks per tile for a tile of `cols` columns (index = cols).
constexpr int kRowBlocks[] = {0, 8, 4, 4, 2, 2, 2, 1, 1, 1, 1, 1, 1};
constexpr TileFn kTiles[] = {nullptr,     tile<8, 1>, tile<4, 2>, tile<4, 3>,  tile<2, 4>,  tile<2, 5>, tile<2, 6>,
                             tile<1, 7>, tile<1, 8>, tile<1, 9>, tile<1, 10>, tile<1, 11>, tile<1, 12>};
constexpr TileFn kSingleBlock[] = {nullptr,     tile<1, 1>, tile<1, 2>, tile<1, 3>,  tile<1, 4>,  tile<1, 5>, tile<1, 6>,
                                   tile<1, 7>, tile<1, 8>, tile<1, 9>, tile<1, 10>, tile<1, 11>, tile<1, 12>};

}  // namespace

void small_matmul(const float* w, int rows, int inner, const float* x, int cols, float* y) {
  for (int j = 0; j < cols; j += 12) {
    const int n = std::min(12, cols - j);
    const float* xj = x + static_cast<long>(j) * inner;
    float* yj = y + static_cast<long>(j) * rows;
    const int step = 16 * kRowBlocks[n];
    int r = 0;
    for (; r + step <= rows; r += step) kTiles[n](w + r, rows, inner, xj, yj + r);
    for (; r < rows; r += 16) kSingleBlock[n](w + r, rows, inner, xj, yj + r);
  }
}

}  // namespace atc::nn
