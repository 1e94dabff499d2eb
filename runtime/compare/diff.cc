#include "runtime/compare/diff.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace ps1x::compare {
namespace {

bool DiscardedAt(const interp::Output& f, size_t i) {
  return i < f.discarded.size() && f.discarded[i] != 0;
}

std::optional<float> DepthAt(const interp::Output& f, size_t i) {
  if (!f.depth_written || i >= f.depth.size()) return std::nullopt;
  return f.depth[i];
}

}  // namespace

PixelPair PairAt(const interp::Output& reference, const interp::Output& gpu, int x, int y) {
  PixelPair p;
  p.x = x;
  p.y = y;
  size_t i = size_t(y) * size_t(reference.width) + size_t(x);
  p.reference = reference.rgba8[i];
  p.gpu = gpu.rgba8[i];
  if (i < reference.color.size()) p.reference_color = reference.color[i];
  p.reference_discarded = DiscardedAt(reference, i);
  p.gpu_discarded = DiscardedAt(gpu, i);
  p.reference_depth = DepthAt(reference, i);
  p.gpu_depth = DepthAt(gpu, i);
  for (int c = 0; c < 4; ++c)
    p.max_abs_diff_8bit =
        std::max(p.max_abs_diff_8bit, std::abs(int(p.reference[c]) - int(p.gpu[c])));
  return p;
}

Result<DiffResult> DiffFrames(const interp::Output& reference, const interp::Output& gpu,
                              const DiffOptions& options) {
  DiffResult d;
  const size_t n = size_t(reference.width) * size_t(reference.height);
  if (reference.width != gpu.width || reference.height != gpu.height ||
      reference.rgba8.size() != n || gpu.rgba8.size() != n) {
    return Error{ErrorKind::kInvalidRequest,
                 "the frames differ in size (reference " + std::to_string(reference.width) + "x" +
                     std::to_string(reference.height) + ", gpu " + std::to_string(gpu.width) + "x" +
                     std::to_string(gpu.height) + ")"};
  }
  d.width = reference.width;
  d.height = reference.height;
  d.pixels = n;
  d.pixel_max_diff.assign(n, 0);
  d.mismatch_mask.assign(n, 0);
  d.discard_mask.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    int pixel_max = 0;
    for (int c = 0; c < 4; ++c) {
      int diff = std::abs(int(reference.rgba8[i][c]) - int(gpu.rgba8[i][c]));
      ++d.histogram[size_t(diff)];
      pixel_max = std::max(pixel_max, diff);
    }
    d.pixel_max_diff[i] = uint8_t(pixel_max);
    d.max_abs_diff_8bit = std::max(d.max_abs_diff_8bit, pixel_max);
    if (pixel_max > 0) ++d.differing;
    bool mismatch = pixel_max > options.tolerance_8bit;

    const bool ref_kill = DiscardedAt(reference, i);
    const bool gpu_kill = DiscardedAt(gpu, i);
    if (ref_kill != gpu_kill) {
      d.discard_mask[i] = 1;
      ++d.discard_mismatches;
      mismatch = true;
    }
    std::optional<float> rd = DepthAt(reference, i);
    std::optional<float> gd = DepthAt(gpu, i);
    if (rd && gd && !ref_kill && !gpu_kill) {
      // Bitwise-equal depths (NaN included) agree; otherwise compare the distance.
      if (std::bit_cast<uint32_t>(*rd) != std::bit_cast<uint32_t>(*gd)) {
        double dd = std::fabs(double(*rd) - double(*gd));
        if (std::isnan(dd)) dd = std::numeric_limits<double>::infinity();
        d.max_abs_diff_depth = std::max(d.max_abs_diff_depth, dd);
        if (!(dd <= double(options.depth_tolerance))) {
          ++d.depth_mismatches;
          mismatch = true;
        }
      }
    }
    if (mismatch) {
      d.mismatch_mask[i] = 1;
      ++d.mismatched;
      if (!d.first_mismatch)
        d.first_mismatch =
            PairAt(reference, gpu, int(i % size_t(d.width)), int(i / size_t(d.width)));
    }
  }
  return d;
}

std::vector<uint8_t> HeatMap(const DiffResult& diff) {
  std::vector<uint8_t> out(diff.pixels * 4, 0);
  for (size_t i = 0; i < diff.pixels; ++i) {
    uint8_t* p = &out[i * 4];
    p[3] = 255;
    const int d = diff.pixel_max_diff[i];
    if (diff.discard_mask[i]) {
      p[0] = 255, p[2] = 255;
    } else if (diff.mismatch_mask[i] && d == 0) {
      p[1] = 255, p[2] = 255;  // only the depth differs
    } else if (diff.mismatch_mask[i]) {
      p[0] = 255;
      p[1] = uint8_t(255 - std::min(255, 32 * d));
    } else if (d > 0) {
      p[2] = 160;
    }
  }
  return out;
}

uint32_t UlpDistance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<uint32_t>::max();
  if (a == b) return 0;
  // Map the float bit patterns onto a monotonic integer line.
  auto key = [](float f) -> int64_t {
    int32_t i = std::bit_cast<int32_t>(f);
    return i < 0 ? -int64_t(i & 0x7fffffff) : int64_t(i);
  };
  int64_t d = key(a) - key(b);
  if (d < 0) d = -d;
  return d > int64_t(std::numeric_limits<uint32_t>::max()) ? std::numeric_limits<uint32_t>::max()
                                                           : uint32_t(d);
}

InputDeviation CompareInput(const std::string& name, std::span<const tex::Float4> captured,
                            const scene::Input& analytic, int width, int height) {
  InputDeviation dev;
  dev.name = name;
  const size_t n = std::min(captured.size(), size_t(width) * size_t(height));
  dev.pixels = n;
  for (size_t i = 0; i < n; ++i) {
    const int x = int(i % size_t(width)), y = int(i / size_t(width));
    const scene::Vec4 expected = analytic.At(x, y, width, height);
    bool differs = false;
    for (int c = 0; c < 4; ++c) {
      const float got = captured[i][c];
      if (std::bit_cast<uint32_t>(got) == std::bit_cast<uint32_t>(expected[c])) continue;
      uint32_t ulps = UlpDistance(got, expected[c]);
      if (ulps == 0) continue;  // +0 and -0
      differs = true;
      dev.max_ulps = std::max(dev.max_ulps, ulps);
      float ad = std::fabs(got - expected[c]);
      if (std::isnan(ad)) ad = std::numeric_limits<float>::infinity();
      dev.max_abs_diff = std::max(dev.max_abs_diff, ad);
    }
    if (differs) ++dev.differing;
  }
  return dev;
}

}  // namespace ps1x::compare
