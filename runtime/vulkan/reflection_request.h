// Builds a DrawRequest for a translated ps.1.x shader from its backend::Reflection: one
// varying per interpolated input the shader reads, one combined image sampler per sampled
// stage, and the uniform block and push constants (each constant and bump value the shader
// reads, at the offsets the reflection reports) only when the shader reads them; for a traced
// variant also the trace buffer; and the post-shader values and the fog input (varying "fog")
// where the reflection has them (a StorageBuffer at the reflection's trace binding and size).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "backend/reflection.h"
#include "runtime/texture/texture.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/result.h"

namespace ps1x::vulkan {

/// An input as an affine gradient over the quad (equal corners for a constant).
struct InputGradient {
  Float4 top_left{0, 0, 0, 0};
  Float4 top_right{0, 0, 0, 0};
  Float4 bottom_left{0, 0, 0, 0};
};

/// The API-side state of one draw, in the ps.1.x vocabulary.
struct ShaderBindings {
  std::array<std::optional<InputGradient>, 2> colors;     ///< v0, v1
  std::array<std::optional<InputGradient>, 6> texcoords;  ///< t0..t5 (coordinate sets)
  std::array<Float4, 8> constants{};                      ///< c0..c7 as the API sets them
  tex::StageArray stages{};  ///< textures, samplers and bump-environment values
  /// The fog input (x), when the shader fogs, and the alpha-test and fog values.
  std::optional<InputGradient> fog;
  backend::PostValues post{};
};

/// The request for `spirv` (the shader `reflection` describes) at width x height. Errors are
/// kInvalidRequest naming the input or stage the bindings lack.
Result<DrawRequest> MakeDrawRequest(const backend::Reflection& reflection,
                                    std::vector<uint32_t> spirv, const ShaderBindings& bindings,
                                    uint32_t width, uint32_t height);

}  // namespace ps1x::vulkan
