// A small headless Vulkan renderer that draws ps1x's shaders itself: for each draw a pipeline,
// descriptor sets, push constants, a uniform buffer, a vertex buffer and textures built from
// nothing but a CompileResult's SPIR-V and reflection and the VertexInterface of
// ps1x::MakePassThroughVertexShader. It shows what a renderer must do with the output of
// ps1x::Compile; it is not part of the library.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu.h"
#include "ps1x/ps1x.h"

namespace example {

/// Draws `shader` behind the vertex shader of `vertex` (made for the shader's reflection) over
/// a full-screen quad of inputs.width x inputs.height pixels with the inputs, constants and 2D
/// textures of `inputs`, into an RGBA8 UNORM target, and returns its pixels, row 0 at the top.
/// Both shaders must have been compiled with SPIR-V. Exits with a message on a Vulkan error.
std::vector<uint8_t> DrawQuad(const Gpu& gpu, const ps1x::CompileResult& shader,
                              const ps1x::VertexInterface& vertex, const ps1x::DrawInputs& inputs);

}  // namespace example
