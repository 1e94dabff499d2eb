// The GPU side of `ps1x check`: a GpuRunner that translates the scene's shader to GLSL for the
// request's numeric model and sampler variant, compiles it to SPIR-V in process, and draws it
// on a headless Vulkan device (lavapipe by default) with input capture.
#pragma once

#include "runtime/compare/cross_check.h"

namespace ps1x::compare {

/// The runner. Every call uses one device per process, created on the first call.
GpuRunner VulkanRunner();

}  // namespace ps1x::compare
