// The GPU side of `ps1x check` and of ps1x::CheckScene: a GpuRunner over the GPU scene runner
// (vulkan::DrawScene), which translates the scene's shader to GLSL for the request's numeric
// model and sampler variant, compiles it to SPIR-V in process, and draws it on a headless
// Vulkan device (lavapipe by default) with input capture.
#pragma once

#include "runtime/compare/cross_check.h"

namespace ps1x::vulkan {
class Context;
struct DrawnFrame;
}  // namespace ps1x::vulkan

namespace ps1x::compare {

/// The runner on `context`, or, when it is null, on the process's device
/// (vulkan::ProcessContext, created on the first call). A given context must outlive the
/// runner.
GpuRunner VulkanRunner(vulkan::Context* context = nullptr);

/// A frame the GPU scene runner drew, in the interpreter's layout. The render target holds
/// only the UNORM value, so `color` is rgba8 / 255 (r0 itself is not read back).
interp::Output InterpreterFrame(vulkan::DrawnFrame frame);

}  // namespace ps1x::compare
