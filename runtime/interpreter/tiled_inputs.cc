#include "runtime/interpreter/tiled_inputs.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

namespace ps1x::interp::tiled {

GradientTable MakeGradientTable(const Gradient& g, int width, int height) {
  // The operations of Gradient::At, split by the axis they depend on (this library is built
  // without contraction).
  GradientTable t;
  for (int c = 0; c < 4; ++c) {
    const float dx = g.top_right[c] - g.top_left[c];
    const float dy = g.bottom_left[c] - g.top_left[c];
    t.col[c].resize(size_t(width));
    for (int x = 0; x < width; ++x) {
      const float u = (float(x) + 0.5f) / float(width);
      const float a = u * dx;
      t.col[c][size_t(x)] = g.top_left[c] + a;
    }
    t.row[c].resize(size_t(height));
    for (int y = 0; y < height; ++y) {
      const float v = (float(y) + 0.5f) / float(height);
      t.row[c][size_t(y)] = v * dy;
    }
  }
  return t;
}

TileInputs MakeTileInputs(const Inputs& in) {
  TileInputs t;
  t.width = in.width;
  for (int i = 0; i < kNumColors; ++i)
    if (in.colors[i].gradient)
      t.colors[i] = MakeGradientTable(*in.colors[i].gradient, in.width, in.height);
  for (int i = 0; i < kNumTexcoords; ++i)
    if (in.texcoords[i].gradient)
      t.texcoords[i] = MakeGradientTable(*in.texcoords[i].gradient, in.width, in.height);
  return t;
}

bool LoadInput(const KernelTable& k, const PixelInput& in, const GradientTable* table, int width,
               size_t first, int n, float* const* dst) {
  if (!in.pixels.empty()) {
    static_assert(sizeof(Float4) == 4 * sizeof(float));
    const Float4* px = in.pixels.data() + first;
    if (n == kTile) {
      k.gather(px->data(), dst[0], dst[1], dst[2], dst[3]);
      return true;
    }
    for (int lane = 0; lane < n; ++lane)
      for (int c = 0; c < 4; ++c) dst[c][lane] = px[lane][c];
    return true;
  }
  if (!in.gradient || !table) return false;
  const size_t w = size_t(width);
  size_t y = first / w, x = first % w;
  if (n == kTile && x + kTile <= w) {
    // The whole tile lies in one row.
    for (int c = 0; c < 4; ++c) k.gradient_tile(&table->col[c][x], table->row[c][y], dst[c]);
    return true;
  }
  for (int i = 0; i < n; ++y, x = 0) {
    const int len = int(std::min(size_t(n - i), w - x));
    for (int c = 0; c < 4; ++c) {
      const float* col = &table->col[c][x];
      const float row = table->row[c][y];
      for (int j = 0; j < len; ++j) dst[c][i + j] = col[j] + row;
    }
    i += len;
  }
  return true;
}

namespace {

bool AllSame(const std::vector<float>& v) {
  for (float x : v)
    if (std::bit_cast<uint32_t>(x) != std::bit_cast<uint32_t>(v[0])) return false;
  return true;
}

// `v` extended with its last value to a whole number of tiles.
std::vector<float> PaddedToTiles(const std::vector<float>& v) {
  std::vector<float> p = v;
  p.resize((v.size() + kTile - 1) / kTile * kTile, v.back());
  return p;
}

}  // namespace

FinishedGradient FinishGradient(const KernelTable& k, int q, const FinishParams& p,
                                const GradientTable& t) {
  FinishedGradient f;
  for (int c = 0; c < 4; ++c) {
    if (t.col[c].empty() || t.row[c].empty()) continue;
    if (AllSame(t.col[c])) {
      const std::vector<float> row = PaddedToTiles(t.row[c]);
      f.by_row[c].resize(row.size());
      for (size_t y = 0; y < row.size(); y += kTile)
        k.gradient_color_rows[q](t.col[c][0], &row[y], &f.by_row[c][y], p);
    } else if (AllSame(t.row[c])) {
      const std::vector<float> col = PaddedToTiles(t.col[c]);
      f.by_col[c].resize(col.size());
      for (size_t x = 0; x < col.size(); x += kTile)
        k.gradient_color[q](&col[x], t.row[c][0], &f.by_col[c][x], p);
    }
  }
  return f;
}

bool LoadGradientTile(GradientFinishKernel f, const FinishParams& p, const PixelInput& in,
                      const GradientTable* table, const FinishedGradient* finished, int width,
                      size_t first, int n, float* const* dst) {
  if (!f || !in.pixels.empty() || !in.gradient || !table || n != kTile) return false;
  const size_t w = size_t(width), y = first / w, x = first % w;
  if (x + kTile > w) return false;
  for (int c = 0; c < 4; ++c) {
    if (finished && !finished->by_row[c].empty())
      std::fill_n(dst[c], kTile, finished->by_row[c][y]);
    else if (finished && !finished->by_col[c].empty())
      std::memcpy(dst[c], &finished->by_col[c][x], sizeof(float) * kTile);
    else
      f(&table->col[c][x], table->row[c][y], dst[c], p);
  }
  return true;
}

}  // namespace ps1x::interp::tiled
