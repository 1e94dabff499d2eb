// The coordinates of a tile's texture fetches (tiled_executor.cc): what tex::SampleLanes reads.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled {

/// sem::SampleCoordinate of one value on its bit pattern: |x| < kMinNormal is
/// (bits & 0x7fffffff) < 0x00800000, false for NaN as the float compare is (its magnitude bits
/// are above infinity's), and an integer select vectorizes.
inline float SampleCoordinateBits(float x) {
  static_assert(std::bit_cast<uint32_t>(sem::kMinNormal) == 0x00800000u);
  const uint32_t u = std::bit_cast<uint32_t>(x);
  return std::bit_cast<float>((u & 0x7fffffffu) < 0x00800000u ? 0u : u);
}

/// dst[ch][i] = sem::SampleCoordinate(src[ch][i]) for the 4 channels of every lane of a tile
/// (a fixed count, so that the loop vectorizes; lanes past the pixels are not read), by the
/// kernel of `k` (KernelTable::sample_coordinates).
inline void SampleCoordinates(const KernelTable& k, const float* const* src, float* const* dst) {
  for (int ch = 0; ch < 4; ++ch) k.sample_coordinates(src[ch], dst[ch]);
}

}  // namespace ps1x::interp::tiled
