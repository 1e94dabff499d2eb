#include "runtime/vulkan/reflection_request.h"

#include <cstring>
#include <string>

#include "frontend/semantics/semantics.h"

namespace ps1x::vulkan {
namespace {

void Put(std::vector<uint8_t>& block, uint32_t offset, const Float4& v) {
  std::memcpy(block.data() + offset, v.data(), sizeof(Float4));
}

}  // namespace

Result<DrawRequest> MakeDrawRequest(const backend::Reflection& reflection,
                                    std::vector<uint32_t> spirv, const ShaderBindings& bindings,
                                    uint32_t width, uint32_t height) {
  DrawRequest req;
  req.width = width;
  req.height = height;
  req.fragment_spirv = std::move(spirv);
  req.writes_depth = reflection.writes_depth;
  req.discards = reflection.discards;

  for (const backend::InputUse& in : reflection.inputs) {
    const bool color = in.kind == backend::InputUse::Kind::kColor;
    const std::string name = (color ? "v" : "t") + std::to_string(in.index);
    const int limit = color ? 2 : 6;
    if (in.index < 0 || in.index >= limit)
      return Error{ErrorKind::kInvalidRequest,
                   "the shader reads input " + name + ", which does not exist"};
    const auto& g = color ? bindings.colors[in.index] : bindings.texcoords[in.index];
    if (!g)
      return Error{ErrorKind::kInvalidRequest,
                   "the shader reads input " + name + ", which the draw does not supply"};
    Varying v;
    v.name = name;
    v.location = in.location;
    v.top_left = g->top_left;
    v.top_right = g->top_right;
    v.bottom_left = g->bottom_left;
    req.varyings.push_back(std::move(v));
  }

  for (const backend::StageUse& s : reflection.stages) {
    if (!s.sampled) continue;
    const std::string name = "texture stage " + std::to_string(s.stage);
    if (s.stage < 0 || s.stage >= tex::kMaxStages)
      return Error{ErrorKind::kInvalidRequest, name + " does not exist"};
    const tex::StageState& st = bindings.stages[s.stage];
    if (!st.texture)
      return Error{ErrorKind::kInvalidRequest,
                   "the shader samples " + name + ", which has no texture"};
    if (st.texture->type != s.type)
      return Error{
          ErrorKind::kInvalidRequest,
          "the texture bound to " + name + " does not have the type the shader was translated for"};
    req.textures.push_back(TextureBinding{s.set, s.binding, st.texture, st.sampler});
  }

  if (reflection.has_uniform_block) {
    if (reflection.uniform_size < backend::kUniformSizeConstantsOnly)
      return Error{ErrorKind::kInvalidRequest, "the reflection's uniform block is too small"};
    UniformBuffer ub;
    ub.set = reflection.uniform_set;
    ub.binding = reflection.uniform_binding;
    ub.data.assign(reflection.uniform_size, 0);
    // The API values after D3D's clamp to [-1, 1] (semantics.h LoadConstant: NaN loads as
    // -1, +-inf as +-1), so no NaN or infinity reaches the device, where min and max of a NaN
    // are undefined. The shader clamps again (a no-op) and quantizes.
    for (int i = 0; i < backend::kMaxConstants; ++i) {
      Float4 c = bindings.constants[i];
      for (float& x : c) x = sem::Clamp(x, -1.0f, 1.0f);
      Put(ub.data, backend::kConstantsOffset + 16 * i, c);
    }
    if (reflection.uniform_size >= backend::kUniformSizeWithBump) {
      for (int s = 0; s < backend::kMaxStages; ++s) {
        const tex::StageState& st = bindings.stages[s];
        Put(ub.data, backend::kBumpEnvOffset + 16 * s, st.bumpenv);
        Put(ub.data, backend::kBumpLumOffset + 16 * s, {st.lscale, st.loffset, 0, 0});
      }
    }
    req.uniforms = std::move(ub);
  }
  if (reflection.trace.present)
    req.storage =
        StorageBuffer{reflection.trace.set, reflection.trace.binding, reflection.trace.size};
  return req;
}

}  // namespace ps1x::vulkan
