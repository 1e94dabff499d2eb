// CheckRequest: a draw request against itself and the device's limits, before anything is
// created.
#include <algorithm>
#include <set>
#include <utility>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203u;
constexpr uint32_t kMaxRepeat = 100000;
constexpr uint64_t kMaxReadbackBytes = uint64_t{1} << 30;

}  // namespace

Status CheckRequest(const Context& ctx, const DrawRequest& req) {
  const VkPhysicalDeviceLimits& lim = ctx.info().limits;
  const uint32_t max_size = std::min(lim.maxFramebufferWidth, lim.maxImageDimension2D);
  const uint32_t max_h = std::min(lim.maxFramebufferHeight, lim.maxImageDimension2D);
  if (req.width == 0 || req.height == 0 || req.width > max_size || req.height > max_h)
    return Invalid("framebuffer size " + std::to_string(req.width) + "x" +
                   std::to_string(req.height) + " is outside 1x1.." + std::to_string(max_size) +
                   "x" + std::to_string(max_h));
  // Read-back memory: RGBA8, depth, stencil and one RGBA32F image per captured input.
  const uint64_t per_pixel = 4 + (req.writes_depth ? 4 : 0) + (req.discards ? 1 : 0) +
                             (req.capture_inputs ? 16 * uint64_t(req.varyings.size()) : 0);
  if (uint64_t(req.width) * req.height * per_pixel > kMaxReadbackBytes)
    return Invalid("framebuffer size " + std::to_string(req.width) + "x" +
                   std::to_string(req.height) + " needs more than " +
                   std::to_string(kMaxReadbackBytes >> 20) + " MiB of read-back memory");
  if (req.fragment_spirv.size() < 5 || req.fragment_spirv[0] != kSpirvMagic)
    return Invalid("the fragment shader is not a SPIR-V module");
  if (req.repeat > kMaxRepeat)
    return Invalid("repeat count " + std::to_string(req.repeat) + " is above " +
                   std::to_string(kMaxRepeat));
  if (req.varyings.size() + 1 > lim.maxVertexInputAttributes)
    return Unsupported("the device has only " + std::to_string(lim.maxVertexInputAttributes) +
                       " vertex attributes");
  const uint32_t max_location =
      std::min(lim.maxFragmentInputComponents, lim.maxVertexOutputComponents) / 4;
  std::set<uint32_t> locations;
  for (const Varying& v : req.varyings) {
    if (v.location >= max_location)
      return Unsupported("input " + v.name + " at location " + std::to_string(v.location) +
                         " is beyond the device's " + std::to_string(max_location) +
                         " interface locations");
    if (!locations.insert(v.location).second)
      return Invalid("two inputs use location " + std::to_string(v.location));
  }
  std::set<std::pair<uint32_t, uint32_t>> bindings;
  auto add_binding = [&](uint32_t set, uint32_t binding) -> Status {
    if (set >= lim.maxBoundDescriptorSets)
      return Unsupported("descriptor set " + std::to_string(set) + " is beyond the device's " +
                         std::to_string(lim.maxBoundDescriptorSets) + " sets");
    if (!bindings.insert({set, binding}).second)
      return Invalid(BindingName(set, binding) + " is bound twice");
    return {};
  };
  for (const TextureBinding& t : req.textures) {
    if (Status s = add_binding(t.set, t.binding); !s) return s;
    const std::string where = "the texture at " + BindingName(t.set, t.binding);
    if (!t.texture) return Invalid(where + " has no texture");
    const tex::Texture& tex = *t.texture;
    if (tex.width <= 0 || tex.height <= 0 || tex.depth <= 0 || tex.faces <= 0)
      return Invalid(where + " has an empty size");
    const bool cube = tex.type == TextureType::kCube;
    if (cube != (tex.faces == 6) || (!cube && tex.faces != 1))
      return Invalid(where + " must have 6 faces exactly when it is a cube map");
    if (cube && tex.width != tex.height) return Invalid(where + " has non-square cube faces");
    if (tex.type != TextureType::k3d && tex.depth != 1)
      return Invalid(where + " has slices but is not a 3d texture");
    if (tex.type == TextureType::k1d && tex.height != 1)
      return Invalid(where + " is 1d but has more than one row");
    if (tex.texels.size() != tex.TexelCount())
      return Invalid(where + " has " + std::to_string(tex.texels.size()) +
                     " texels, its size needs " + std::to_string(tex.TexelCount()));
    uint32_t max_dim = lim.maxImageDimension2D;
    if (tex.type == TextureType::k1d) max_dim = lim.maxImageDimension1D;
    if (tex.type == TextureType::k3d) max_dim = lim.maxImageDimension3D;
    if (cube) max_dim = lim.maxImageDimensionCube;
    if (uint32_t(std::max({tex.width, tex.height, tex.depth})) > max_dim)
      return Unsupported(where + " is larger than the device's " + std::to_string(max_dim) +
                         " texels per side");
  }
  if (req.mesh) {
    const Mesh& m = *req.mesh;
    if (req.writes_depth) return Invalid("a mesh draw cannot use a shader that writes depth");
    if (m.positions.empty() || m.indices.empty() || m.indices.size() % 3 != 0)
      return Invalid("the mesh needs vertices and a multiple of three indices");
    if (m.positions.size() > (size_t(1) << 24) || m.indices.size() > (size_t(1) << 26))
      return Invalid("the mesh has too many vertices or indices");
    for (uint32_t i : m.indices)
      if (i >= m.positions.size())
        return Invalid("mesh index " + std::to_string(i) + " is beyond its " +
                       std::to_string(m.positions.size()) + " vertices");
    if (m.varyings.size() > req.varyings.size())
      return Invalid("the mesh has values for more varyings than the request declares");
    for (size_t i = 0; i < m.varyings.size(); ++i)
      if (!m.varyings[i].empty() && m.varyings[i].size() != m.positions.size())
        return Invalid("the mesh values of input " + req.varyings[i].name + " do not match its " +
                       std::to_string(m.positions.size()) + " vertices");
  }
  if (req.storage) {
    if (Status s = add_binding(req.storage->set, req.storage->binding); !s) return s;
    if (req.storage->size == 0) return Invalid("the storage buffer is empty");
    if (req.storage->size > lim.maxStorageBufferRange || req.storage->size > kMaxReadbackBytes)
      return Unsupported("the storage buffer is larger than the device's " +
                         std::to_string(lim.maxStorageBufferRange) + " bytes");
    if (!ctx.info().fragment_stores)
      return Unsupported(
          "the device does not support fragment-shader stores (fragmentStoresAndAtomics), "
          "which the storage buffer needs");
  }
  if (req.uniforms) {
    if (Status s = add_binding(req.uniforms->set, req.uniforms->binding); !s) return s;
    if (req.uniforms->data.empty()) return Invalid("the uniform buffer is empty");
    if (req.uniforms->data.size() > lim.maxUniformBufferRange)
      return Unsupported("the uniform buffer is larger than the device's " +
                         std::to_string(lim.maxUniformBufferRange) + " bytes");
  }
  if (req.push_constants) {
    const PushConstants& p = *req.push_constants;
    if (p.data.empty() || p.data.size() % 4 != 0 || p.offset % 4 != 0)
      return Invalid("the push constants' offset and size must be non-zero multiples of 4");
    if (uint64_t(p.offset) + p.data.size() > lim.maxPushConstantsSize)
      return Unsupported("the push constants end at byte " +
                         std::to_string(uint64_t(p.offset) + p.data.size()) +
                         ", beyond the device's " + std::to_string(lim.maxPushConstantsSize));
  }
  return {};
}

}  // namespace ps1x::vulkan::draw_internal
