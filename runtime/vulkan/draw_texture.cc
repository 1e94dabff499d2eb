// CreateTexture and RecordTextureUpload: a sampled texture's staging buffer, image, view and
// sampler, and the commands that upload it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <utility>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {
namespace {

VkImageViewType ViewType(TextureType t) {
  switch (t) {
    case TextureType::k1d:
      return VK_IMAGE_VIEW_TYPE_1D;
    case TextureType::k2d:
      return VK_IMAGE_VIEW_TYPE_2D;
    case TextureType::k3d:
      return VK_IMAGE_VIEW_TYPE_3D;
    case TextureType::kCube:
      return VK_IMAGE_VIEW_TYPE_CUBE;
  }
  return VK_IMAGE_VIEW_TYPE_2D;
}

VkSamplerAddressMode AddressMode(tex::AddressMode m) {
  switch (m) {
    case tex::AddressMode::kWrap:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case tex::AddressMode::kClamp:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case tex::AddressMode::kMirror:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case tex::AddressMode::kBorder:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

/// The standard border colour nearest to `c` (Euclidean distance in RGBA).
VkBorderColor NearestBorderColor(const Float4& c) {
  const std::pair<VkBorderColor, Float4> standard[] = {
      {VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK, {0, 0, 0, 0}},
      {VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK, {0, 0, 0, 1}},
      {VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE, {1, 1, 1, 1}},
  };
  VkBorderColor best = standard[0].first;
  double best_d = INFINITY;
  for (const auto& [color, value] : standard) {
    double d = 0;
    for (int i = 0; i < 4; ++i) d += (double(c[i]) - value[i]) * (double(c[i]) - value[i]);
    if (d < best_d) {
      best_d = d;
      best = color;
    }
  }
  return best;
}

}  // namespace

Result<TextureResources> CreateTexture(const Context& ctx, const TextureBinding& t,
                                       std::vector<std::string>& notes) {
  const tex::Texture& tex = *t.texture;
  const std::string where = "the texture at " + BindingName(t.set, t.binding);
  VkFormatFeatureFlags features =
      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if (t.sampler.filter == tex::Filter::kLinear)
    features |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if (!ctx.FormatSupports(kFloatFormat, features))
    return Unsupported(where + " needs R32G32B32A32_SFLOAT sampling" +
                       (t.sampler.filter == tex::Filter::kLinear ? " with linear filtering" : "") +
                       ", which the device lacks");
  TextureResources out;
  const VkDeviceSize bytes = tex.texels.size() * sizeof(Float4);
  auto staging = CreateHostBuffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  if (!staging) return staging.error();
  out.staging = std::move(*staging);
  std::memcpy(out.staging.mapped, tex.texels.data(), bytes);

  auto ici = Info<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
  ici.imageType = tex.type == TextureType::k1d   ? VK_IMAGE_TYPE_1D
                  : tex.type == TextureType::k3d ? VK_IMAGE_TYPE_3D
                                                 : VK_IMAGE_TYPE_2D;
  ici.format = kFloatFormat;
  ici.extent = {uint32_t(tex.width), uint32_t(tex.height), uint32_t(tex.depth)};
  ici.mipLevels = 1;
  ici.arrayLayers = uint32_t(tex.faces);
  if (tex.type == TextureType::kCube) ici.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ici.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  auto image = CreateDeviceImage(ctx, ici);
  if (!image) return image.error();
  out.image = std::move(*image);
  auto view = CreateImageView(ctx, out.image.image.get(), ViewType(tex.type), kFloatFormat,
                              VK_IMAGE_ASPECT_COLOR_BIT, uint32_t(tex.faces));
  if (!view) return view.error();
  out.view = std::move(*view);

  const tex::SamplerState& s = t.sampler;
  auto sci = Info<VkSamplerCreateInfo>(VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO);
  const VkFilter filter = s.filter == tex::Filter::kLinear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
  sci.magFilter = filter;
  sci.minFilter = filter;
  sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sci.addressModeU = AddressMode(s.address[0]);
  sci.addressModeV = AddressMode(s.address[1]);
  sci.addressModeW = AddressMode(s.address[2]);
  sci.minLod = 0.0f;
  sci.maxLod = 0.0f;
  const bool uses_border = std::any_of(s.address.begin(), s.address.end(),
                                       [](auto m) { return m == tex::AddressMode::kBorder; });
  auto custom = Info<VkSamplerCustomBorderColorCreateInfoEXT>(
      VK_STRUCTURE_TYPE_SAMPLER_CUSTOM_BORDER_COLOR_CREATE_INFO_EXT);
  sci.borderColor = NearestBorderColor(s.border);
  if (uses_border) {
    Float4 standard[] = {{0, 0, 0, 0}, {0, 0, 0, 1}, {1, 1, 1, 1}};
    const bool exact = std::any_of(std::begin(standard), std::end(standard),
                                   [&](const Float4& c) { return c == s.border; });
    if (!exact && ctx.info().custom_border_color) {
      sci.borderColor = VK_BORDER_COLOR_FLOAT_CUSTOM_EXT;
      for (int i = 0; i < 4; ++i) custom.customBorderColor.float32[i] = s.border[i];
      custom.format = VK_FORMAT_UNDEFINED;  // customBorderColorWithoutFormat
      sci.pNext = &custom;
    } else if (!exact) {
      notes.push_back(where + ": border colour replaced by the nearest standard Vulkan colour");
    }
  }
  VkSampler sampler = VK_NULL_HANDLE;
  VkResult r = vkCreateSampler(ctx.device(), &sci, nullptr, &sampler);
  if (r != VK_SUCCESS) return VulkanError("vkCreateSampler", r);
  out.sampler = Sampler(ctx.device(), sampler);
  return out;
}

void RecordTextureUpload(VkCommandBuffer cmd, const TextureResources& t, const tex::Texture& tex) {
  VkImage image = t.image.image.get();
  const uint32_t layers = uint32_t(tex.faces);
  TransitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, layers, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  // The texel layout (row 0 first, x fastest, slices then faces) is Vulkan's tightly packed
  // buffer layout, so one region copies every layer.
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
  region.imageExtent = {uint32_t(tex.width), uint32_t(tex.height), uint32_t(tex.depth)};
  vkCmdCopyBufferToImage(cmd, t.staging.buffer.get(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         1, &region);
  TransitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, layers,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
}

}  // namespace ps1x::vulkan::draw_internal
