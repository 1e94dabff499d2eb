// The first difference between two interpreter outputs, for the tests that compare two ways of
// computing the same image (tiled_test.cc, io_test.cc).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "runtime/interpreter/interpreter.h"

namespace ps1x::interp::testing {

inline uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

/// "" when `a` and `b` are the same bit for bit: every channel of r0 by its bit pattern, NaNs
/// included, the codes, the discard flags and the depth; else what differs first, and where.
inline std::string Difference(const Output& a, const Output& b) {
  if (a.width != b.width || a.height != b.height) return "the image sizes differ";
  if (a.depth_written != b.depth_written) return "depth_written differs";
  if (a.color.size() != b.color.size() || a.rgba8.size() != b.rgba8.size() ||
      a.discarded.size() != b.discarded.size() || a.depth.size() != b.depth.size())
    return "the output arrays differ in size";
  for (size_t p = 0; p < a.rgba8.size(); ++p) {
    const std::string at = " at pixel " + std::to_string(p);
    for (int ch = 0; ch < 4; ++ch) {
      if (p < a.color.size() && Bits(a.color[p][ch]) != Bits(b.color[p][ch]))
        return "r0." + std::string(1, "rgba"[ch]) + at + ": " + std::to_string(a.color[p][ch]) +
               " vs " + std::to_string(b.color[p][ch]);
      if (a.rgba8[p][ch] != b.rgba8[p][ch]) return "rgba8" + at;
    }
    if (a.discarded[p] != b.discarded[p]) return "discarded" + at;
    if (a.depth_written && Bits(a.depth[p]) != Bits(b.depth[p])) return "depth" + at;
  }
  return "";
}

}  // namespace ps1x::interp::testing
