// The coordinates of a tile's texture fetches (tiled_executor.cc): what tex::SampleLanes reads.
#pragma once

#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled {

/// dst[ch][i] = SampleCoordinate(src[ch][i]) for the 4 channels of lanes [0, n).
inline void SampleCoordinates(const float (*src)[kTile], float (*dst)[kTile], int n) {
  for (int ch = 0; ch < 4; ++ch)
    for (int i = 0; i < n; ++i) dst[ch][i] = sem::SampleCoordinate(src[ch][i]);
}

}  // namespace ps1x::interp::tiled
