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
  req.discards = reflection.MayDiscard();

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
    if (in.flat) v.interpolation = Interpolation::kFlat;
    v.top_left = g->top_left;
    v.top_right = g->top_right;
    v.bottom_left = g->bottom_left;
    req.varyings.push_back(std::move(v));
  }
  if (reflection.post.modes.fog != backend::FogMode::kOff) {
    if (!bindings.fog)
      return Error{ErrorKind::kInvalidRequest,
                   "the shader fogs, and the draw does not supply the fog input"};
    const InputGradient& g = *bindings.fog;
    req.varyings.push_back({"fog", reflection.post.fog_location, Interpolation::kSmooth, g.top_left,
                            g.top_right, g.bottom_left});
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

  // The API values after D3D's clamp to [-1, 1] (semantics.h LoadConstant: NaN loads as -1,
  // +-inf as +-1), so no NaN or infinity reaches the device, where min and max of a NaN are
  // undefined. The shader clamps again (a no-op) and quantizes. Each value goes where the
  // reflection puts it: the uniform block or the push-constant range.
  std::vector<uint8_t> block, push;
  if (reflection.has_uniform_block) {
    const uint32_t size = reflection.uniform_size;
    const uint32_t base = reflection.BaseUniformSize();
    if (size < reflection.post.UniformBytes() ||
        (base != 0 && base != backend::kUniformSizeConstantsOnly &&
         base != backend::kUniformSizeWithBump && base != backend::kUniformSizeBumpOnly))
      return Error{ErrorKind::kInvalidRequest,
                   "the reflection's uniform block has an unknown size"};
    block.assign(size, 0);
  }
  if (reflection.has_push_constants) {
    if (reflection.push_size == 0 || reflection.push_size % 16 != 0 ||
        reflection.push_offset % 16 != 0)
      return Error{ErrorKind::kInvalidRequest, "the reflection's push-constant range is not vec4s"};
    push.assign(reflection.push_size, 0);
  }
  // `offset` in the block `in_push` names (a push offset counts from the range's start).
  auto put = [&](bool in_push, uint32_t offset, const Float4& v) -> bool {
    std::vector<uint8_t>& target = in_push ? push : block;
    const uint32_t base = in_push ? reflection.push_offset : 0;
    if (offset < base || offset % 4 != 0 || offset - base + sizeof(Float4) > target.size())
      return false;
    Put(target, offset - base, v);
    return true;
  };
  for (const backend::ConstantUse& c : reflection.constants) {
    if (c.index < 0 || c.index >= backend::kMaxConstants)
      return Error{ErrorKind::kInvalidRequest, "the shader reads a constant that does not exist"};
    Float4 v = bindings.constants[c.index];
    for (float& x : v) x = sem::Clamp(x, -1.0f, 1.0f);
    if (!put(reflection.constants_in_push, c.offset, v))
      return Error{ErrorKind::kInvalidRequest,
                   "constant c" + std::to_string(c.index) + " lies outside its block"};
  }
  for (const backend::StageUse& s : reflection.stages) {
    if (s.stage < 0 || s.stage >= tex::kMaxStages)
      return Error{ErrorKind::kInvalidRequest,
                   "texture stage " + std::to_string(s.stage) + " does not exist"};
    const tex::StageState& st = bindings.stages[s.stage];
    bool fits = true;
    if (s.bump_matrix) fits &= put(reflection.bump_in_push, s.bump_matrix_offset, st.bumpenv);
    if (s.bump_luminance)
      fits &= put(reflection.bump_in_push, s.bump_luminance_offset, {st.lscale, st.loffset, 0, 0});
    if (!fits)
      return Error{ErrorKind::kInvalidRequest, "the bump-environment data of stage " +
                                                   std::to_string(s.stage) +
                                                   " lies outside its block"};
  }
  const backend::PostShader& post = reflection.post.modes;
  const backend::PostValues& pv = bindings.post;
  bool fits = true;
  if (post.ReadsAlphaRef())
    fits &= put(false, reflection.post.alpha_ref_offset, {float(pv.alpha_ref), 0, 0, 0});
  if (post.fog != backend::FogMode::kOff)
    fits &= put(false, reflection.post.fog_color_offset,
                {float(pv.fog_color[0]), float(pv.fog_color[1]), float(pv.fog_color[2]), 0});
  if (post.ReadsFogParams())
    fits &= put(false, reflection.post.fog_params_offset,
                {pv.fog_start, pv.fog_end, pv.fog_density, 0});
  if (!fits)
    return Error{ErrorKind::kInvalidRequest,
                 "the alpha-test or fog values lie outside the uniform block"};
  if (reflection.has_uniform_block)
    req.uniforms =
        UniformBuffer{reflection.uniform_set, reflection.uniform_binding, std::move(block)};
  if (reflection.has_push_constants)
    req.push_constants = PushConstants{reflection.push_offset, std::move(push)};
  if (reflection.trace.present)
    req.storage =
        StorageBuffer{reflection.trace.set, reflection.trace.binding, reflection.trace.size};
  return req;
}

}  // namespace ps1x::vulkan
