// The coordinates of a tile's texture fetches (tiled_executor.cc): what tex::SampleLanes reads.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled {

/// dst[ch][i] = sem::SampleCoordinate(src[ch][i]) for the 4 channels of every lane of a tile
/// (a fixed count, so that the loop vectorizes; lanes past the pixels are not read). On the bit
/// patterns: |x| < kMinNormal is (bits & 0x7fffffff) < 0x00800000, false for NaN as the float
/// compare is (its magnitude bits are above infinity's), and an integer select vectorizes.
inline void SampleCoordinates(const float* const* src, float* const* dst) {
  static_assert(std::bit_cast<uint32_t>(sem::kMinNormal) == 0x00800000u);
  for (int ch = 0; ch < 4; ++ch) {
    uint32_t u[kTile];
    std::memcpy(u, src[ch], sizeof u);
    for (uint32_t& x : u) x = (x & 0x7fffffffu) < 0x00800000u ? 0u : x;
    std::memcpy(dst[ch], u, sizeof u);
  }
}

}  // namespace ps1x::interp::tiled
