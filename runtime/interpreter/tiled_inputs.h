// How the tiled executor reads its inputs (tiled_executor.cc): a per-pixel array is gathered
// into the tile's channel arrays, and a gradient (interp::Gradient) is evaluated per tile
// from a table made once per image. Gradient::At's value at (x, y) is col(x) + row(y) per
// channel, with col(x) = TL + u(x) * dx and row(y) = v(y) * dy: the table holds both terms,
// computed by the operations of Gradient::At in its order, and a kernel adds them, so every
// value is the same float32 as Gradient::At's.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "runtime/interpreter/interpreter.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled {

/// A gradient's two terms, per channel: col[c][x] = TL + u(x) * dx, row[c][y] = v(y) * dy.
struct GradientTable {
  std::array<std::vector<float>, 4> col;
  std::array<std::vector<float>, 4> row;
};

GradientTable MakeGradientTable(const Gradient& g, int width, int height);

/// The tables of every gradient input of an image, shared by the tiles.
struct TileInputs {
  int width = 1;
  std::array<std::optional<GradientTable>, kNumColors> colors;
  std::array<std::optional<GradientTable>, kNumTexcoords> texcoords;
};

TileInputs MakeTileInputs(const Inputs& in);

/// Writes lanes [0, n) (n <= kTile) of the channel arrays `dst` with input `in` at pixels
/// [first, first + n): from its pixel array, else, where it is a gradient, from `table` (its
/// table). Returns false, writing nothing, when the input is its constant `value`.
bool LoadInput(const KernelTable& k, const PixelInput& in, const GradientTable* table, int width,
               size_t first, int n, float* const* dst);

/// LoadInput followed by `f` over each channel, for an input given as a gradient (no pixel
/// array) over a full tile that lies in one row: the gradient's kernel and `f` in one pass
/// (GradientFinishKernel). Returns false, writing nothing, for any other input or tile.
bool LoadGradientTile(GradientFinishKernel f, const FinishParams& p, const PixelInput& in,
                      const GradientTable* table, int width, size_t first, int n,
                      float* const* dst);

}  // namespace ps1x::interp::tiled
