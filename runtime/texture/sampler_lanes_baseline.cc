// The batched sampler's loops for the baseline instruction set of the target.
#define PS1X_LANES_NS baseline
#define PS1X_LANES_ATTR
#include "runtime/texture/sampler_lanes.inc"

namespace ps1x::tex::lanes {

Lavapipe2dFn BaselineLavapipe2d() {
  return &baseline::Lavapipe2d;
}

}  // namespace ps1x::tex::lanes
