// In-process GLSL 450 -> SPIR-V (glslang) for the runtime's own shaders: the full-screen-quad
// vertex shader and the input-capture fragment shader. Also usable for hand-written test
// shaders. Never shells out.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "runtime/vulkan/result.h"

namespace ps1x::vulkan {

enum class ShaderStage { kVertex, kFragment };

/// Compiles Vulkan-flavoured GLSL 450 to SPIR-V 1.0. Errors are ErrorKind::kShaderCompile
/// with glslang's log in the message.
Result<std::vector<uint32_t>> CompileGlsl(std::string_view source, ShaderStage stage);

}  // namespace ps1x::vulkan
