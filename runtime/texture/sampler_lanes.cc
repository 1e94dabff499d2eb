#include "runtime/texture/sampler_lanes.h"

#include "runtime/texture/sampler.h"

namespace ps1x::tex {

bool HasAvx2Lanes() {
  return lanes::Avx2Lavapipe2d() != nullptr;
}

void SampleLanes(const StageState& stage, const FilterModel& filter, const float* const coord[4],
                 int n, float* const out[4], LaneIsa isa) {
  if (n <= 0) return;
  if (!stage.texture || !stage.texture->Valid()) {
    constexpr float kUnbound[4] = {0, 0, 0, 1};
    for (int c = 0; c < 4; ++c)
      for (int i = 0; i < n; ++i) out[c][i] = kUnbound[c];
    return;
  }
  const Texture& texture = *stage.texture;
  if (texture.type == TextureType::k2d && filter.math == FilterMath::kLavapipe) {
    lanes::Lavapipe2dFn fn = isa == LaneIsa::kBest ? lanes::Avx2Lavapipe2d() : nullptr;
    if (!fn) fn = lanes::BaselineLavapipe2d();
    return fn(texture, stage.sampler, coord, n, out);
  }
  for (int i = 0; i < n; ++i) {
    const float c[4] = {coord[0][i], coord[1][i], coord[2][i], coord[3][i]};
    const Float4 f = SampleTexture(texture, stage.sampler, c, filter);
    for (int ch = 0; ch < 4; ++ch) out[ch][i] = f[ch];
  }
}

}  // namespace ps1x::tex
