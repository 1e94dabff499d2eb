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

/// A colour input's gradient with its load (_sat, quantization: kernel gradient_color[q] of a
/// KernelTable) applied ahead along one axis, per channel where the other axis's term is the
/// same float everywhere: by_row[c][y] = finish(col[c][0] + row[c][y]) where every col[c][x]
/// is col[c][0] (bit for bit), else by_col[c][x] = finish(col[c][x] + row[c][0]) where every
/// row[c][y] is row[c][0]; both empty for a channel that varies along both axes. The values
/// come from the same kernels as the per-tile ones, on the same terms.
struct FinishedGradient {
  std::array<std::vector<float>, 4> by_col;
  std::array<std::vector<float>, 4> by_row;
};

FinishedGradient FinishGradient(const KernelTable& k, int q, const FinishParams& p,
                                const GradientTable& t);

/// LoadInput followed by `f` over each channel, for an input given as a gradient (no pixel
/// array) over a full tile that lies in one row: the gradient's kernel and `f` in one pass
/// (GradientFinishKernel), or the values of `finished` (FinishGradient for `f`; may be null)
/// where it has them. Returns false, writing nothing, for any other input or tile.
bool LoadGradientTile(GradientFinishKernel f, const FinishParams& p, const PixelInput& in,
                      const GradientTable* table, const FinishedGradient* finished, int width,
                      size_t first, int n, float* const* dst);

}  // namespace ps1x::interp::tiled
