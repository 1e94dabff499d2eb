// Print: the post-shader steps of a generated shader (backend/post_shader.h): the fog blend of
// the RGBA8 codes and the alpha test, and the declarations they add.
#pragma once

#include <string>

#include "backend/glsl/numeric_helpers.h"
#include "backend/reflection.h"

namespace ps1x::glsl {

/// The name of the fog input variable.
inline constexpr const char* kFogInput = "ps1x_fog";

/// The instance of the uniform block: kUniformInstance, or "ps1x_uf" when the push-constant
/// block holds the bump data and is itself named kUniformInstance (the uniform block then
/// holds only the post-shader values).
const char* UniformBlockInstance(const backend::Reflection& r);

/// The uniform block's post-shader members, each line ending in '\n'.
std::string PrintPostShaderUniforms(const backend::Reflection& r);

/// The fog blend of the output codes `k` (a vec4 of RGBA8 codes, modified in place) and the
/// alpha test of the code `alpha` (a float expression); empty when both are off.
std::string PrintFog(const backend::Reflection& r, const std::string& k);
std::string PrintAlphaTest(const backend::Reflection& r, const std::string& alpha);

}  // namespace ps1x::glsl
