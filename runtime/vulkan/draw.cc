#include "runtime/vulkan/draw.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <utility>

#include "runtime/vulkan/glsl_compile.h"
#include "runtime/vulkan/pipeline.h"
#include "runtime/vulkan/resources.h"

namespace ps1x::vulkan {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kFloatFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t kSpirvMagic = 0x07230203u;
constexpr uint32_t kMaxRepeat = 100000;
constexpr uint64_t kMaxReadbackBytes = uint64_t{1} << 30;

Error Invalid(std::string message) {
  return Error{ErrorKind::kInvalidRequest, std::move(message)};
}
Error Unsupported(std::string message) {
  return Error{ErrorKind::kUnsupported, std::move(message)};
}

std::string BindingName(uint32_t set, uint32_t binding) {
  return "set " + std::to_string(set) + " binding " + std::to_string(binding);
}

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
  return {};
}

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

struct TextureResources {
  HostBuffer staging;
  DeviceImage image;
  ImageView view;
  Sampler sampler;
};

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

struct Attachment {
  DeviceImage image;
  ImageView view;
};

Result<Attachment> CreateAttachment(const Context& ctx, VkFormat format, VkImageUsageFlags usage,
                                    VkImageAspectFlags aspect, uint32_t w, uint32_t h) {
  auto ici = Info<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {w, h, 1};
  ici.mipLevels = 1;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = usage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  ici.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  Attachment out;
  auto image = CreateDeviceImage(ctx, ici);
  if (!image) return image.error();
  out.image = std::move(*image);
  auto view = CreateImageView(ctx, out.image.image.get(), VK_IMAGE_VIEW_TYPE_2D, format, aspect, 1);
  if (!view) return view.error();
  out.view = std::move(*view);
  return out;
}

Result<Framebuffer> CreateFramebuffer(const Context& ctx, VkRenderPass rp,
                                      const std::vector<VkImageView>& views, uint32_t w,
                                      uint32_t h) {
  auto ci = Info<VkFramebufferCreateInfo>(VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO);
  ci.renderPass = rp;
  ci.attachmentCount = uint32_t(views.size());
  ci.pAttachments = views.data();
  ci.width = w;
  ci.height = h;
  ci.layers = 1;
  VkFramebuffer fb = VK_NULL_HANDLE;
  VkResult r = vkCreateFramebuffer(ctx.device(), &ci, nullptr, &fb);
  if (r != VK_SUCCESS) return VulkanError("vkCreateFramebuffer", r);
  return Framebuffer(ctx.device(), fb);
}

/// Depth/stencil format for what the shader needs, or UNDEFINED when it needs none.
Result<VkFormat> PickDepthStencilFormat(const Context& ctx, bool depth, bool stencil) {
  const VkFormatFeatureFlags features =
      VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  std::vector<VkFormat> candidates;
  if (depth && stencil) {
    candidates = {VK_FORMAT_D32_SFLOAT_S8_UINT};  // float depth read back exactly
  } else if (depth) {
    candidates = {VK_FORMAT_D32_SFLOAT};
  } else if (stencil) {
    candidates = {VK_FORMAT_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT,
                  VK_FORMAT_D16_UNORM_S8_UINT};
  } else {
    return VK_FORMAT_UNDEFINED;
  }
  for (VkFormat f : candidates)
    if (ctx.FormatSupports(f, features)) return f;
  return Unsupported(depth && stencil ? "the device cannot render and read back D32_SFLOAT_S8_UINT"
                     : depth          ? "the device cannot render and read back D32_SFLOAT"
                                      : "the device has no readable stencil format for the "
                                        "discard mask");
}

struct CapturePass {
  size_t first = 0;
  size_t count = 0;
  RenderPass render_pass;
  std::vector<Attachment> attachments;
  Framebuffer framebuffer;
  ShaderModule fragment;
  Pipeline pipeline;
  std::vector<HostBuffer> readback;
  std::optional<Attachment> depth;  ///< mesh draws: the depth test's own buffer
};

class CommandBuffer {
 public:
  CommandBuffer(VkDevice device, VkCommandPool pool) : device_(device), pool_(pool) {}
  CommandBuffer(const CommandBuffer&) = delete;
  CommandBuffer& operator=(const CommandBuffer&) = delete;
  ~CommandBuffer() {
    if (cmd_ != VK_NULL_HANDLE) vkFreeCommandBuffers(device_, pool_, 1, &cmd_);
  }
  VkResult Allocate() {
    auto ai = Info<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    ai.commandPool = pool_;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    return vkAllocateCommandBuffers(device_, &ai, &cmd_);
  }
  VkCommandBuffer get() const { return cmd_; }

 private:
  VkDevice device_;
  VkCommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
};

Status SubmitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence) {
  auto si = Info<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VkResult r = vkQueueSubmit(ctx.queue(), 1, &si, fence);
  if (r != VK_SUCCESS) return VulkanError("vkQueueSubmit", r);
  r = vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, UINT64_MAX);
  if (r != VK_SUCCESS) return VulkanError("vkWaitForFences", r);
  r = vkResetFences(ctx.device(), 1, &fence);
  if (r != VK_SUCCESS) return VulkanError("vkResetFences", r);
  return {};
}

Timing Summarize(std::vector<double> ms, std::string source) {
  Timing t;
  t.runs = uint32_t(ms.size());
  t.source = std::move(source);
  t.samples_ms = ms;
  if (ms.empty()) return t;
  std::sort(ms.begin(), ms.end());
  t.min_ms = ms.front();
  t.max_ms = ms.back();
  const size_t n = ms.size();
  t.median_ms = n % 2 == 1 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  return t;
}

}  // namespace

Varying Varying::Constant(std::string name, uint32_t location, const Float4& value) {
  Varying v;
  v.name = std::move(name);
  v.location = location;
  v.top_left = v.top_right = v.bottom_left = value;
  return v;
}

Result<DrawResult> Draw(Context& ctx, const DrawRequest& req) {
  if (Status s = CheckRequest(ctx, req); !s) return s.error();
  const VkDevice dev = ctx.device();
  const uint32_t w = req.width;
  const uint32_t h = req.height;
  const size_t pixels = size_t(w) * h;
  DrawResult result;
  result.width = w;
  result.height = h;

  const bool mesh = req.mesh.has_value();
  auto ds_format = PickDepthStencilFormat(ctx, req.writes_depth || mesh, req.discards);
  if (!ds_format) return ds_format.error();
  // Depth alone, for the capture and coverage passes of a mesh.
  VkFormat mesh_depth_format = VK_FORMAT_UNDEFINED;
  if (mesh) {
    auto f = PickDepthStencilFormat(ctx, true, false);
    if (!f) return f.error();
    mesh_depth_format = *f;
  }
  if (!ctx.FormatSupports(kColorFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                            VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    return Unsupported("the device cannot render to R8G8B8A8_UNORM");

  // Shaders.
  auto vs_words = CompileGlsl(QuadVertexShaderGlsl(req.varyings), ShaderStage::kVertex);
  if (!vs_words) return vs_words.error();
  auto vs = CreateShaderModule(ctx, *vs_words);
  if (!vs) return vs.error();
  auto fs = CreateShaderModule(ctx, req.fragment_spirv);
  if (!fs) return fs.error();

  // Descriptor set layouts: one per set index up to the highest used (empty ones between).
  std::map<uint32_t, std::vector<VkDescriptorSetLayoutBinding>> set_bindings;
  for (const TextureBinding& t : req.textures)
    set_bindings[t.set].push_back({t.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                   VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  if (req.uniforms)
    set_bindings[req.uniforms->set].push_back({req.uniforms->binding,
                                               VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  if (req.storage)
    set_bindings[req.storage->set].push_back({req.storage->binding,
                                              VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                                              VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  const uint32_t set_count = set_bindings.empty() ? 0 : set_bindings.rbegin()->first + 1;
  std::vector<DescriptorSetLayout> set_layouts;
  std::vector<VkDescriptorSetLayout> raw_layouts;
  for (uint32_t s = 0; s < set_count; ++s) {
    const auto& b = set_bindings[s];
    auto ci =
        Info<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    ci.bindingCount = uint32_t(b.size());
    ci.pBindings = b.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    VkResult r = vkCreateDescriptorSetLayout(dev, &ci, nullptr, &layout);
    if (r != VK_SUCCESS) return VulkanError("vkCreateDescriptorSetLayout", r);
    set_layouts.emplace_back(dev, layout);
    raw_layouts.push_back(layout);
  }
  auto plci = Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  plci.setLayoutCount = set_count;
  plci.pSetLayouts = raw_layouts.data();
  VkPipelineLayout raw_pl = VK_NULL_HANDLE;
  VkResult r = vkCreatePipelineLayout(dev, &plci, nullptr, &raw_pl);
  if (r != VK_SUCCESS) return VulkanError("vkCreatePipelineLayout", r);
  PipelineLayout pipeline_layout(dev, raw_pl);

  // Main pass: colour (+ depth/stencil).
  const bool has_ds = *ds_format != VK_FORMAT_UNDEFINED;
  RenderPassDesc rpd;
  rpd.colors = {kColorFormat};
  rpd.depth_stencil = *ds_format;
  rpd.has_depth = req.writes_depth || mesh;
  rpd.has_stencil = req.discards;
  auto render_pass = CreateRenderPass(ctx, rpd);
  if (!render_pass) return render_pass.error();
  auto color = CreateAttachment(ctx, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, w, h);
  if (!color) return color.error();
  std::vector<VkImageView> views{color->view.get()};
  std::optional<Attachment> depth_stencil;
  VkImageAspectFlags ds_aspect = 0;
  if (req.writes_depth || mesh) ds_aspect |= VK_IMAGE_ASPECT_DEPTH_BIT;
  if (req.discards) ds_aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
  if (has_ds) {
    // A view of a combined format names both aspects.
    VkImageAspectFlags view_aspect = ds_aspect;
    if (*ds_format == VK_FORMAT_D32_SFLOAT_S8_UINT || *ds_format == VK_FORMAT_D24_UNORM_S8_UINT ||
        *ds_format == VK_FORMAT_D16_UNORM_S8_UINT)
      view_aspect = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    auto a = CreateAttachment(ctx, *ds_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              view_aspect, w, h);
    if (!a) return a.error();
    depth_stencil = std::move(*a);
    views.push_back(depth_stencil->view.get());
  }
  auto framebuffer = CreateFramebuffer(ctx, render_pass->get(), views, w, h);
  if (!framebuffer) return framebuffer.error();

  PipelineDesc pd;
  pd.render_pass = render_pass->get();
  pd.layout = pipeline_layout.get();
  pd.vertex = vs->get();
  pd.fragment = fs->get();
  pd.width = w;
  pd.height = h;
  pd.color_attachments = 1;
  pd.attributes = uint32_t(req.varyings.size()) + 1;
  pd.depth_write = req.writes_depth;
  pd.stencil_mark = req.discards;
  pd.mesh = mesh;
  auto pipeline = CreateQuadPipeline(ctx, pd);
  if (!pipeline) return pipeline.error();

  // Vertex data: TL, TR, BL, BR; position then one vec4 per varying.
  const size_t stride = req.varyings.size() + 1;
  std::vector<Float4> vertices(4 * stride);
  const Float4 positions[4] = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {1, 1, 0, 1}};
  for (size_t corner = 0; corner < 4 && !mesh; ++corner) {
    vertices[corner * stride] = positions[corner];
    for (size_t i = 0; i < req.varyings.size(); ++i) {
      const Varying& v = req.varyings[i];
      Float4 value;
      for (int c = 0; c < 4; ++c) {
        const float br = (v.top_right[c] + v.bottom_left[c]) - v.top_left[c];
        const float corners[4] = {v.top_left[c], v.top_right[c], v.bottom_left[c], br};
        value[c] = corners[corner];
      }
      vertices[corner * stride + 1 + i] = value;
    }
  }
  std::optional<HostBuffer> index_buffer;
  if (mesh) {
    // Mesh: position, then each varying's value at the vertex (or its constant).
    const Mesh& m = *req.mesh;
    vertices.assign(m.positions.size() * stride, Float4{});
    for (size_t vtx = 0; vtx < m.positions.size(); ++vtx) {
      vertices[vtx * stride] = m.positions[vtx];
      for (size_t i = 0; i < req.varyings.size(); ++i) {
        const bool given = i < m.varyings.size() && !m.varyings[i].empty();
        vertices[vtx * stride + 1 + i] = given ? m.varyings[i][vtx] : req.varyings[i].top_left;
      }
    }
    auto b = CreateHostBuffer(ctx, m.indices.size() * sizeof(uint32_t),
                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (!b) return b.error();
    std::memcpy(b->mapped, m.indices.data(), m.indices.size() * sizeof(uint32_t));
    index_buffer = std::move(*b);
  }
  auto vertex_buffer =
      CreateHostBuffer(ctx, vertices.size() * sizeof(Float4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  if (!vertex_buffer) return vertex_buffer.error();
  std::memcpy(vertex_buffer->mapped, vertices.data(), vertices.size() * sizeof(Float4));
  const uint32_t index_count = mesh ? uint32_t(req.mesh->indices.size()) : 0;
  auto draw_geometry = [&](VkCommandBuffer cmd) {
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, vertex_buffer->buffer.ptr(), &offset);
    if (mesh) {
      vkCmdBindIndexBuffer(cmd, index_buffer->buffer.get(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, index_count, 1, 0, 0, 0);
    } else {
      vkCmdDraw(cmd, 4, 1, 0, 0);
    }
  };

  std::optional<HostBuffer> uniform_buffer;
  if (req.uniforms) {
    auto b = CreateHostBuffer(ctx, req.uniforms->data.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    if (!b) return b.error();
    std::memcpy(b->mapped, req.uniforms->data.data(), req.uniforms->data.size());
    uniform_buffer = std::move(*b);
  }

  std::optional<HostBuffer> storage_buffer;
  if (req.storage) {
    auto b = CreateHostBuffer(ctx, req.storage->size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (!b) return b.error();
    std::memset(b->mapped, 0, size_t(req.storage->size));
    storage_buffer = std::move(*b);
  }

  std::vector<TextureResources> textures;
  for (const TextureBinding& t : req.textures) {
    auto tr = CreateTexture(ctx, t, result.notes);
    if (!tr) return tr.error();
    textures.push_back(std::move(*tr));
  }

  // Descriptors.
  DescriptorPool pool;
  std::vector<VkDescriptorSet> sets(set_count, VK_NULL_HANDLE);
  if (set_count > 0) {
    std::vector<VkDescriptorPoolSize> sizes;
    if (!req.textures.empty())
      sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(req.textures.size())});
    if (req.uniforms) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1});
    if (req.storage) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1});
    auto ci = Info<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    ci.maxSets = set_count;
    ci.poolSizeCount = uint32_t(sizes.size());
    ci.pPoolSizes = sizes.data();
    VkDescriptorPool raw_pool = VK_NULL_HANDLE;
    r = vkCreateDescriptorPool(dev, &ci, nullptr, &raw_pool);
    if (r != VK_SUCCESS) return VulkanError("vkCreateDescriptorPool", r);
    pool = DescriptorPool(dev, raw_pool);
    auto ai = Info<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    ai.descriptorPool = raw_pool;
    ai.descriptorSetCount = set_count;
    ai.pSetLayouts = raw_layouts.data();
    r = vkAllocateDescriptorSets(dev, &ai, sets.data());
    if (r != VK_SUCCESS) return VulkanError("vkAllocateDescriptorSets", r);

    std::vector<VkDescriptorImageInfo> image_infos(req.textures.size());
    std::vector<VkWriteDescriptorSet> writes;
    for (size_t i = 0; i < req.textures.size(); ++i) {
      image_infos[i] = {textures[i].sampler.get(), textures[i].view.get(),
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      auto wr = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      wr.dstSet = sets[req.textures[i].set];
      wr.dstBinding = req.textures[i].binding;
      wr.descriptorCount = 1;
      wr.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      wr.pImageInfo = &image_infos[i];
      writes.push_back(wr);
    }
    VkDescriptorBufferInfo buffer_info{};
    if (req.uniforms) {
      buffer_info = {uniform_buffer->buffer.get(), 0, VK_WHOLE_SIZE};
      auto wr = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      wr.dstSet = sets[req.uniforms->set];
      wr.dstBinding = req.uniforms->binding;
      wr.descriptorCount = 1;
      wr.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      wr.pBufferInfo = &buffer_info;
      writes.push_back(wr);
    }
    VkDescriptorBufferInfo storage_info{};
    if (req.storage) {
      storage_info = {storage_buffer->buffer.get(), 0, VK_WHOLE_SIZE};
      auto wr = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      wr.dstSet = sets[req.storage->set];
      wr.dstBinding = req.storage->binding;
      wr.descriptorCount = 1;
      wr.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      wr.pBufferInfo = &storage_info;
      writes.push_back(wr);
    }
    vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
  }

  // Readback buffers.
  auto color_rb = CreateHostBuffer(ctx, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  if (!color_rb) return color_rb.error();
  std::optional<HostBuffer> depth_rb, stencil_rb;
  if (req.writes_depth) {
    auto b = CreateHostBuffer(ctx, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!b) return b.error();
    depth_rb = std::move(*b);
  }
  if (req.discards) {
    auto b = CreateHostBuffer(ctx, pixels, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!b) return b.error();
    stencil_rb = std::move(*b);
  }

  // Capture passes: the same vertex shader and vertex buffer, no descriptors.
  PipelineLayout capture_layout;
  std::vector<CapturePass> captures;
  const bool capturing = req.capture_inputs && !req.varyings.empty();
  if (capturing || mesh) {
    auto ci = Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    VkPipelineLayout raw = VK_NULL_HANDLE;
    r = vkCreatePipelineLayout(dev, &ci, nullptr, &raw);
    if (r != VK_SUCCESS) return VulkanError("vkCreatePipelineLayout", r);
    capture_layout = PipelineLayout(dev, raw);
  }
  if (capturing) {
    if (!ctx.FormatSupports(kFloatFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                              VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
      return Unsupported("the device cannot render to R32G32B32A32_SFLOAT for input capture");
    uint32_t limit = ctx.info().limits.maxColorAttachments;
    if (req.capture_attachments_per_pass > 0)
      limit = std::min(limit, req.capture_attachments_per_pass);
    const size_t per_pass = std::max<uint32_t>(1, limit);
    for (size_t first = 0; first < req.varyings.size(); first += per_pass) {
      CapturePass cp;
      cp.first = first;
      cp.count = std::min(per_pass, req.varyings.size() - first);
      RenderPassDesc crp;
      crp.colors.assign(cp.count, kFloatFormat);
      crp.depth_stencil = mesh_depth_format;
      crp.has_depth = mesh;
      auto rp = CreateRenderPass(ctx, crp);
      if (!rp) return rp.error();
      cp.render_pass = std::move(*rp);
      std::vector<VkImageView> cviews;
      for (size_t k = 0; k < cp.count; ++k) {
        auto a = CreateAttachment(ctx, kFloatFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT, w, h);
        if (!a) return a.error();
        cviews.push_back(a->view.get());
        cp.attachments.push_back(std::move(*a));
        auto b = CreateHostBuffer(ctx, pixels * sizeof(Float4), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        if (!b) return b.error();
        cp.readback.push_back(std::move(*b));
      }
      if (mesh) {
        auto a =
            CreateAttachment(ctx, mesh_depth_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                             VK_IMAGE_ASPECT_DEPTH_BIT, w, h);
        if (!a) return a.error();
        cviews.push_back(a->view.get());
        cp.depth = std::move(*a);
      }
      auto fb = CreateFramebuffer(ctx, cp.render_pass.get(), cviews, w, h);
      if (!fb) return fb.error();
      cp.framebuffer = std::move(*fb);
      auto words = CompileGlsl(CaptureFragmentShaderGlsl(req.varyings, cp.first, cp.count),
                               ShaderStage::kFragment);
      if (!words) return words.error();
      auto module = CreateShaderModule(ctx, *words);
      if (!module) return module.error();
      cp.fragment = std::move(*module);
      PipelineDesc cpd = pd;
      cpd.render_pass = cp.render_pass.get();
      cpd.layout = capture_layout.get();
      cpd.fragment = cp.fragment.get();
      cpd.color_attachments = uint32_t(cp.count);
      cpd.depth_write = false;
      cpd.stencil_mark = false;
      auto p = CreateQuadPipeline(ctx, cpd);
      if (!p) return p.error();
      cp.pipeline = std::move(*p);
      captures.push_back(std::move(cp));
    }
  }

  // Coverage pass (meshes): the same vertex shader, mesh and depth test; the fragment shader
  // writes 1 to an RGBA8 attachment cleared to 0.
  std::optional<CapturePass> coverage;
  if (mesh) {
    CapturePass cp;
    RenderPassDesc crp;
    crp.colors = {kColorFormat};
    crp.depth_stencil = mesh_depth_format;
    crp.has_depth = true;
    auto rp = CreateRenderPass(ctx, crp);
    if (!rp) return rp.error();
    cp.render_pass = std::move(*rp);
    auto a = CreateAttachment(ctx, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT, w, h);
    if (!a) return a.error();
    auto d = CreateAttachment(ctx, mesh_depth_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT, w, h);
    if (!d) return d.error();
    auto fb = CreateFramebuffer(ctx, cp.render_pass.get(), {a->view.get(), d->view.get()}, w, h);
    if (!fb) return fb.error();
    cp.framebuffer = std::move(*fb);
    cp.attachments.push_back(std::move(*a));
    cp.depth = std::move(*d);
    auto b = CreateHostBuffer(ctx, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!b) return b.error();
    cp.readback.push_back(std::move(*b));
    auto words = CompileGlsl(
        "#version 450\nlayout(location = 0) out vec4 covered;\n"
        "void main() { covered = vec4(1.0); }\n",
        ShaderStage::kFragment);
    if (!words) return words.error();
    auto module = CreateShaderModule(ctx, *words);
    if (!module) return module.error();
    cp.fragment = std::move(*module);
    PipelineDesc cpd = pd;
    cpd.render_pass = cp.render_pass.get();
    cpd.layout = capture_layout.get();
    cpd.fragment = cp.fragment.get();
    cpd.color_attachments = 1;
    cpd.depth_write = false;
    cpd.stencil_mark = false;
    auto p = CreateQuadPipeline(ctx, cpd);
    if (!p) return p.error();
    cp.pipeline = std::move(*p);
    coverage = std::move(cp);
  }

  // Commands.
  auto cpci = Info<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  cpci.queueFamilyIndex = ctx.queue_family();
  VkCommandPool raw_cmd_pool = VK_NULL_HANDLE;
  r = vkCreateCommandPool(dev, &cpci, nullptr, &raw_cmd_pool);
  if (r != VK_SUCCESS) return VulkanError("vkCreateCommandPool", r);
  CommandPool cmd_pool(dev, raw_cmd_pool);
  auto fci = Info<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  VkFence raw_fence = VK_NULL_HANDLE;
  r = vkCreateFence(dev, &fci, nullptr, &raw_fence);
  if (r != VK_SUCCESS) return VulkanError("vkCreateFence", r);
  Fence fence(dev, raw_fence);

  VkClearValue clears[2]{};
  for (int c = 0; c < 4; ++c) clears[0].color.float32[c] = req.clear_color[c];
  clears[1].depthStencil = {1.0f, 0};
  auto record_main_pass = [&](VkCommandBuffer cmd) {
    auto bi = Info<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
    bi.renderPass = render_pass->get();
    bi.framebuffer = framebuffer->get();
    bi.renderArea = {{0, 0}, {w, h}};
    bi.clearValueCount = has_ds ? 2 : 1;
    bi.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline->get());
    if (set_count > 0)
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout.get(), 0,
                              set_count, sets.data(), 0, nullptr);
    draw_geometry(cmd);
    vkCmdEndRenderPass(cmd);
  };

  CommandBuffer main_cmd(dev, cmd_pool.get());
  if ((r = main_cmd.Allocate()) != VK_SUCCESS) return VulkanError("vkAllocateCommandBuffers", r);
  VkCommandBuffer cmd = main_cmd.get();
  auto begin = Info<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  if ((r = vkBeginCommandBuffer(cmd, &begin)) != VK_SUCCESS)
    return VulkanError("vkBeginCommandBuffer", r);
  for (size_t i = 0; i < textures.size(); ++i)
    RecordTextureUpload(cmd, textures[i], *req.textures[i].texture);
  record_main_pass(cmd);
  CopyImageToBuffer(cmd, color->image.image.get(), VK_IMAGE_ASPECT_COLOR_BIT, w, h,
                    color_rb->buffer.get(), 0);
  if (depth_rb)
    CopyImageToBuffer(cmd, depth_stencil->image.image.get(), VK_IMAGE_ASPECT_DEPTH_BIT, w, h,
                      depth_rb->buffer.get(), 0);
  if (stencil_rb)
    CopyImageToBuffer(cmd, depth_stencil->image.image.get(), VK_IMAGE_ASPECT_STENCIL_BIT, w, h,
                      stencil_rb->buffer.get(), 0);
  std::vector<const CapturePass*> extra_passes;
  for (const CapturePass& cp : captures) extra_passes.push_back(&cp);
  if (coverage) extra_passes.push_back(&*coverage);
  for (const CapturePass* cp : extra_passes) {
    const size_t colors = cp->attachments.size();
    std::vector<VkClearValue> zero(colors + (mesh ? 1 : 0));
    if (mesh) zero.back().depthStencil = {1.0f, 0};
    auto bi = Info<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
    bi.renderPass = cp->render_pass.get();
    bi.framebuffer = cp->framebuffer.get();
    bi.renderArea = {{0, 0}, {w, h}};
    bi.clearValueCount = uint32_t(zero.size());
    bi.pClearValues = zero.data();
    vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, cp->pipeline.get());
    draw_geometry(cmd);
    vkCmdEndRenderPass(cmd);
    for (size_t k = 0; k < colors; ++k)
      CopyImageToBuffer(cmd, cp->attachments[k].image.image.get(), VK_IMAGE_ASPECT_COLOR_BIT, w, h,
                        cp->readback[k].buffer.get(), 0);
  }
  auto to_host = Info<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &to_host, 0, nullptr, 0, nullptr);
  if (storage_buffer) {
    auto shader_to_host = Info<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    shader_to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    shader_to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0,
                         1, &shader_to_host, 0, nullptr, 0, nullptr);
  }
  if ((r = vkEndCommandBuffer(cmd)) != VK_SUCCESS) return VulkanError("vkEndCommandBuffer", r);
  if (Status s = SubmitAndWait(ctx, cmd, fence.get()); !s) return s.error();

  result.rgba8.resize(pixels * 4);
  std::memcpy(result.rgba8.data(), color_rb->mapped, pixels * 4);
  if (storage_buffer) {
    const auto* bytes = static_cast<const uint8_t*>(storage_buffer->mapped);
    result.storage.assign(bytes, bytes + req.storage->size);
  }
  if (depth_rb) {
    result.depth.resize(pixels);
    std::memcpy(result.depth.data(), depth_rb->mapped, pixels * 4);
  }
  if (coverage) {
    result.covered.resize(pixels);
    const auto* c = static_cast<const uint8_t*>(coverage->readback[0].mapped);
    for (size_t i = 0; i < pixels; ++i) result.covered[i] = c[i * 4] != 0 ? 1 : 0;
  }
  if (stencil_rb) {
    result.discarded.resize(pixels);
    const auto* stencil = static_cast<const uint8_t*>(stencil_rb->mapped);
    // Stencil 0: no surviving fragment; for a mesh only covered pixels can be discarded.
    for (size_t i = 0; i < pixels; ++i)
      result.discarded[i] = stencil[i] == 0 && (!coverage || result.covered[i]) ? 1 : 0;
  }
  for (const CapturePass& cp : captures) {
    for (size_t k = 0; k < cp.count; ++k) {
      const Varying& v = req.varyings[cp.first + k];
      CapturedInput in;
      in.name = v.name;
      in.location = v.location;
      in.values.resize(pixels);
      std::memcpy(in.values.data(), cp.readback[k].mapped, pixels * sizeof(Float4));
      result.inputs.push_back(std::move(in));
    }
  }

  // Timing: the draw above was the warm-up (lavapipe compiles the shader at its first draw).
  if (req.repeat > 0) {
    const bool gpu = ctx.info().timestamps && !req.wall_clock_timing;
    QueryPool queries;
    if (gpu) {
      auto qci = Info<VkQueryPoolCreateInfo>(VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO);
      qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
      qci.queryCount = 2;
      VkQueryPool raw = VK_NULL_HANDLE;
      r = vkCreateQueryPool(dev, &qci, nullptr, &raw);
      if (r != VK_SUCCESS) return VulkanError("vkCreateQueryPool", r);
      queries = QueryPool(dev, raw);
    }
    CommandBuffer timed(dev, cmd_pool.get());
    if ((r = timed.Allocate()) != VK_SUCCESS) return VulkanError("vkAllocateCommandBuffers", r);
    VkCommandBuffer tcmd = timed.get();
    if ((r = vkBeginCommandBuffer(tcmd, &begin)) != VK_SUCCESS)
      return VulkanError("vkBeginCommandBuffer", r);
    if (gpu) {
      vkCmdResetQueryPool(tcmd, queries.get(), 0, 2);
      vkCmdWriteTimestamp(tcmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries.get(), 0);
    }
    record_main_pass(tcmd);
    if (gpu) vkCmdWriteTimestamp(tcmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries.get(), 1);
    if ((r = vkEndCommandBuffer(tcmd)) != VK_SUCCESS) return VulkanError("vkEndCommandBuffer", r);

    uint32_t valid_bits = 64;
    {
      uint32_t n = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &n, nullptr);
      std::vector<VkQueueFamilyProperties> families(n);
      vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical_device(), &n, families.data());
      if (ctx.queue_family() < n) valid_bits = families[ctx.queue_family()].timestampValidBits;
    }
    const uint64_t mask = valid_bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << valid_bits) - 1;
    std::vector<double> ms;
    for (uint32_t i = 0; i < req.repeat; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      if (Status s = SubmitAndWait(ctx, tcmd, fence.get()); !s) return s.error();
      const auto t1 = std::chrono::steady_clock::now();
      if (gpu) {
        uint64_t stamps[2] = {0, 0};
        r = vkGetQueryPoolResults(dev, queries.get(), 0, 2, sizeof(stamps), stamps,
                                  sizeof(uint64_t),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
        if (r != VK_SUCCESS) return VulkanError("vkGetQueryPoolResults", r);
        const uint64_t ticks = ((stamps[1] & mask) - (stamps[0] & mask)) & mask;
        ms.push_back(double(ticks) * ctx.info().limits.timestampPeriod * 1e-6);
      } else {
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
    }
    result.timing = Summarize(std::move(ms), gpu ? "gpu_timestamps" : "wall_clock");
  }
  return result;
}

}  // namespace ps1x::vulkan
