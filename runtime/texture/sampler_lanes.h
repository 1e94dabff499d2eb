// The batched CPU sampler: tex::Sample over many lanes at once, for the tiled executor. The
// coordinates and results are structure of arrays (one array per component, as a tile holds
// its registers). SampleLanes decides once per call what tex::Sample decides per lookup (the
// texture type, the filter, the FilterMath, the address mode of each axis, power-of-two sizes,
// whether the stage is bound) and runs a loop specialized for those decisions. The 2d
// FilterMath::kLavapipe lookups (point and linear, every address mode) have such loops,
// compiled for the baseline instruction set and, on x86-64, for AVX2 with FMA (picked at run
// time); every other lookup goes through tex::SampleTexture lane by lane. The arithmetic is
// sampler.h's, operation for operation (fma only where sampler.h writes fma, and an FMA
// instruction computes what std::fma computes), so every lane gets the bits tex::Sample gives.
#pragma once

#include <cstdint>

#include "frontend/semantics/numeric_model.h"
#include "runtime/texture/texture.h"

namespace ps1x::tex {

/// Which compiled variant of the specialized loops SampleLanes runs.
enum class LaneIsa : uint8_t {
  kBest,      ///< AVX2 with FMA where the build and the CPU have it, else the baseline
  kBaseline,  ///< the baseline instruction set (SSE2 on x86-64)
};

/// For each lane i < n: (out[0][i], .., out[3][i]) = Sample(stage, c, filter) with
/// c = (coord[0][i], .., coord[3][i]). The out arrays must not overlap the coord arrays.
void SampleLanes(const StageState& stage, const FilterModel& filter, const float* const coord[4],
                 int n, float* const out[4], LaneIsa isa = LaneIsa::kBest);

/// Whether LaneIsa::kBest runs the AVX2 and FMA variant on this machine.
bool HasAvx2Lanes();

namespace lanes {
/// One compiled variant of the 2d FilterMath::kLavapipe loops (sampler_lanes.inc).
using Lavapipe2dFn = void (*)(const Texture& texture, const SamplerState& sampler,
                              const float* const coord[4], int n, float* const out[4]);
Lavapipe2dFn BaselineLavapipe2d();
/// Null where the build or the CPU has no AVX2 and FMA.
Lavapipe2dFn Avx2Lavapipe2d();
}  // namespace lanes

}  // namespace ps1x::tex
