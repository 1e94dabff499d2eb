// Pixel-by-pixel comparison of two rendered frames (the reference interpreter's and the GPU's),
// the diff heat map, and the deviation of captured interpolated inputs from a scene's analytic
// gradient.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "frontend/support/result.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene.h"

namespace ps1x::compare {

struct DiffOptions {
  /// A pixel mismatches when some channel differs by more than this many 8-bit units.
  int tolerance_8bit = 0;
  /// A pixel mismatches when both keep it and their depths differ by more than this (only
  /// when both frames carry depth).
  float depth_tolerance = 0.0f;
};

/// One pixel of both frames.
struct PixelPair {
  int x = 0;
  int y = 0;
  std::array<uint8_t, 4> reference{};
  std::array<uint8_t, 4> gpu{};
  tex::Float4 reference_color{};  ///< the reference's unclamped r0
  bool reference_discarded = false;
  bool gpu_discarded = false;
  std::optional<float> reference_depth;
  std::optional<float> gpu_depth;
  int max_abs_diff_8bit = 0;  ///< largest |reference - gpu| over the four channels
};

struct DiffResult {
  int width = 0;
  int height = 0;
  size_t pixels = 0;
  /// Pixels outside the tolerance: a channel off by more than tolerance_8bit, one frame
  /// discarding where the other keeps the pixel, or depth off by more than depth_tolerance.
  size_t mismatched = 0;
  size_t differing = 0;           ///< pixels with any channel difference at all
  size_t discard_mismatches = 0;  ///< pixels discarded by exactly one of the frames
  size_t depth_mismatches = 0;    ///< kept pixels whose depths differ beyond the tolerance
  int max_abs_diff_8bit = 0;      ///< over every channel of every pixel
  double max_abs_diff_depth = 0;  ///< over pixels both frames keep (0 without depth)
  /// histogram[d]: channel values (4 per pixel) that differ by exactly d 8-bit units.
  std::array<size_t, 256> histogram{};
  /// W*H, row 0 first: the pixel's largest channel difference.
  std::vector<uint8_t> pixel_max_diff;
  /// W*H, row 0 first: 1 where the pixel mismatches.
  std::vector<uint8_t> mismatch_mask;
  /// W*H: 1 where exactly one frame discards the pixel.
  std::vector<uint8_t> discard_mask;
  std::optional<PixelPair> first_mismatch;  ///< the first in row-major order
};

/// Compares `gpu` against `reference`. The frames must have the same size (else an
/// ErrorKind::kInvalidRequest error). A frame without a discard mask keeps every pixel.
Result<DiffResult> DiffFrames(const interp::Output& reference, const interp::Output& gpu,
                              const DiffOptions& options);

/// Both frames' values at pixel (x, y) (inside both frames).
PixelPair PairAt(const interp::Output& reference, const interp::Output& gpu, int x, int y);

/// The heat map of a diff as W x H RGBA8 pixels (row 0 first), alpha always 255:
///   equal                         black           (0, 0, 0)
///   different within tolerance    dark blue       (0, 0, 160)
///   mismatch by d 8-bit units     yellow to red:  (255, 255 - g, 0), g = min(255, 32 * d)
///                                 (d = 1 yellow, d >= 8 pure red)
///   discarded by only one frame   magenta         (255, 0, 255)
///   depth mismatch only           cyan            (0, 255, 255)
std::vector<uint8_t> HeatMap(const DiffResult& diff);

/// How far one captured input is from the scene's analytic value at each pixel centre.
struct InputDeviation {
  std::string name;        ///< "v0", "t2"
  size_t pixels = 0;       ///< pixels compared
  size_t differing = 0;    ///< pixels where some component differs at all (bitwise)
  float max_abs_diff = 0;  ///< largest |captured - analytic| over all components
  /// Largest difference in units in the last place of float32 (0 = bit-identical).
  uint32_t max_ulps = 0;
};

/// Compares `captured` (W*H values, row 0 first) with `analytic` evaluated by
/// scene::Input::At at every pixel centre.
InputDeviation CompareInput(const std::string& name, std::span<const tex::Float4> captured,
                            const scene::Input& analytic, int width, int height);

/// Distance in float32 units in the last place (0 for equal values, +0 and -0 equal; a NaN on
/// either side gives the maximum).
uint32_t UlpDistance(float a, float b);

}  // namespace ps1x::compare
