// The draw's formats and resources: attachments and framebuffers, the geometry, the uniform
// and storage buffers, the textures, the descriptor sets and the read-back buffers.
#include <cstring>
#include <utility>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {
namespace {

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

/// Vertex data, position then one vec4 per varying. The quad: TL, TR, BL, BR of a strip over
/// the viewport, BR = TR + BL - TL. A mesh: each varying's value at the vertex, or its
/// constant top_left where the mesh gives none.
std::vector<Float4> VertexData(const DrawRequest& req) {
  const size_t stride = req.varyings.size() + 1;
  std::vector<Float4> vertices(4 * stride);
  const Float4 positions[4] = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}, {1, 1, 0, 1}};
  if (!req.mesh) {
    for (size_t corner = 0; corner < 4; ++corner) {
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
    return vertices;
  }
  const Mesh& m = *req.mesh;
  vertices.assign(m.positions.size() * stride, Float4{});
  for (size_t vtx = 0; vtx < m.positions.size(); ++vtx) {
    vertices[vtx * stride] = m.positions[vtx];
    for (size_t i = 0; i < req.varyings.size(); ++i) {
      const bool given = i < m.varyings.size() && !m.varyings[i].empty();
      vertices[vtx * stride + 1 + i] = given ? m.varyings[i][vtx] : req.varyings[i].top_left;
    }
  }
  return vertices;
}

/// A host buffer holding a copy of `size` bytes at `data`.
Result<HostBuffer> CreateFilledBuffer(const Context& ctx, const void* data, size_t size,
                                      VkBufferUsageFlags usage) {
  auto b = CreateHostBuffer(ctx, size, usage);
  if (!b) return b.error();
  std::memcpy(b->mapped, data, size);
  return std::move(*b);
}

Status CreateGeometry(const Context& ctx, const DrawRequest& req, DrawResources& res) {
  const std::vector<Float4> vertices = VertexData(req);
  if (req.mesh) {
    const std::vector<uint32_t>& indices = req.mesh->indices;
    auto b = CreateFilledBuffer(ctx, indices.data(), indices.size() * sizeof(uint32_t),
                                VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (!b) return b.error();
    res.index = std::move(*b);
    res.index_count = uint32_t(indices.size());
  }
  auto b = CreateFilledBuffer(ctx, vertices.data(), vertices.size() * sizeof(Float4),
                              VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  if (!b) return b.error();
  res.vertex = std::move(*b);
  return {};
}

Status CreateShaderBuffers(const Context& ctx, const DrawRequest& req, DrawResources& res) {
  if (req.uniforms) {
    auto b = CreateFilledBuffer(ctx, req.uniforms->data.data(), req.uniforms->data.size(),
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    if (!b) return b.error();
    res.uniform = std::move(*b);
  }
  if (req.storage) {
    auto b = CreateHostBuffer(ctx, req.storage->size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (!b) return b.error();
    std::memset(b->mapped, 0, size_t(req.storage->size));
    res.storage = std::move(*b);
  }
  return {};
}

/// One descriptor write of a single binding.
VkWriteDescriptorSet DescriptorWrite(VkDescriptorSet set, uint32_t binding, VkDescriptorType type) {
  auto wr = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
  wr.dstSet = set;
  wr.dstBinding = binding;
  wr.descriptorCount = 1;
  wr.descriptorType = type;
  return wr;
}

/// The descriptor pool and sets of the main pass, written with the textures and buffers.
Status CreateDescriptors(const Context& ctx, const DrawRequest& req, const MainPass& main_pass,
                         DrawResources& res) {
  const VkDevice dev = ctx.device();
  const uint32_t set_count = uint32_t(main_pass.raw_set_layouts.size());
  res.sets.assign(set_count, VK_NULL_HANDLE);
  if (set_count == 0) return {};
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
  VkResult r = vkCreateDescriptorPool(dev, &ci, nullptr, &raw_pool);
  if (r != VK_SUCCESS) return VulkanError("vkCreateDescriptorPool", r);
  res.descriptor_pool = DescriptorPool(dev, raw_pool);
  auto ai = Info<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  ai.descriptorPool = raw_pool;
  ai.descriptorSetCount = set_count;
  ai.pSetLayouts = main_pass.raw_set_layouts.data();
  r = vkAllocateDescriptorSets(dev, &ai, res.sets.data());
  if (r != VK_SUCCESS) return VulkanError("vkAllocateDescriptorSets", r);

  std::vector<VkDescriptorImageInfo> image_infos(req.textures.size());
  std::vector<VkWriteDescriptorSet> writes;
  for (size_t i = 0; i < req.textures.size(); ++i) {
    const TextureBinding& t = req.textures[i];
    image_infos[i] = {res.textures[i].sampler.get(), res.textures[i].view.get(),
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    writes.push_back(
        DescriptorWrite(res.sets[t.set], t.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER));
    writes.back().pImageInfo = &image_infos[i];
  }
  VkDescriptorBufferInfo uniform_info{};
  if (req.uniforms) {
    uniform_info = {res.uniform->buffer.get(), 0, VK_WHOLE_SIZE};
    writes.push_back(DescriptorWrite(res.sets[req.uniforms->set], req.uniforms->binding,
                                     VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER));
    writes.back().pBufferInfo = &uniform_info;
  }
  VkDescriptorBufferInfo storage_info{};
  if (req.storage) {
    storage_info = {res.storage->buffer.get(), 0, VK_WHOLE_SIZE};
    writes.push_back(DescriptorWrite(res.sets[req.storage->set], req.storage->binding,
                                     VK_DESCRIPTOR_TYPE_STORAGE_BUFFER));
    writes.back().pBufferInfo = &storage_info;
  }
  vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
  return {};
}

Status CreateReadbackBuffers(const Context& ctx, const DrawRequest& req, DrawResources& res) {
  const size_t pixels = size_t(req.width) * req.height;
  auto color = CreateHostBuffer(ctx, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  if (!color) return color.error();
  res.color_readback = std::move(*color);
  if (req.writes_depth) {
    auto b = CreateHostBuffer(ctx, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!b) return b.error();
    res.depth_readback = std::move(*b);
  }
  if (req.discards) {
    auto b = CreateHostBuffer(ctx, pixels, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!b) return b.error();
    res.stencil_readback = std::move(*b);
  }
  return {};
}

}  // namespace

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

Result<DrawFormats> PickFormats(const Context& ctx, const DrawRequest& req) {
  DrawFormats formats;
  const bool mesh = req.mesh.has_value();
  auto ds = PickDepthStencilFormat(ctx, req.writes_depth || mesh, req.discards);
  if (!ds) return ds.error();
  formats.depth_stencil = *ds;
  if (mesh) {
    auto f = PickDepthStencilFormat(ctx, true, false);
    if (!f) return f.error();
    formats.mesh_depth = *f;
  }
  if (!ctx.FormatSupports(kColorFormat, VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                            VK_FORMAT_FEATURE_TRANSFER_SRC_BIT))
    return Unsupported("the device cannot render to R8G8B8A8_UNORM");
  return formats;
}

Result<DrawResources> CreateResources(const Context& ctx, const DrawRequest& req,
                                      const MainPass& main_pass, std::vector<std::string>& notes) {
  DrawResources res;
  if (Status s = CreateGeometry(ctx, req, res); !s) return s.error();
  if (Status s = CreateShaderBuffers(ctx, req, res); !s) return s.error();
  for (const TextureBinding& t : req.textures) {
    auto tr = CreateTexture(ctx, t, notes);
    if (!tr) return tr.error();
    res.textures.push_back(std::move(*tr));
  }
  if (Status s = CreateDescriptors(ctx, req, main_pass, res); !s) return s.error();
  if (Status s = CreateReadbackBuffers(ctx, req, res); !s) return s.error();
  return res;
}

}  // namespace ps1x::vulkan::draw_internal
