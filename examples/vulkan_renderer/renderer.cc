#include "renderer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>

#include "gpu.h"

namespace example {
namespace {

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::exit(1);
}

VkSamplerAddressMode AddressMode(ps1x::AddressMode mode) {
  switch (mode) {
    case ps1x::AddressMode::kWrap:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case ps1x::AddressMode::kClamp:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case ps1x::AddressMode::kMirror:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case ps1x::AddressMode::kBorder:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFormat AttributeFormat(uint8_t components) {
  switch (components) {
    case 1:
      return VK_FORMAT_R32_SFLOAT;
    case 2:
      return VK_FORMAT_R32G32_SFLOAT;
    case 3:
      return VK_FORMAT_R32G32B32_SFLOAT;
    default:
      return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
}

// The value the draw gives the fragment input `name` ("v0", "t3"): the DrawInputs gradient,
// or Direct3D's default when it is unset, v0 (1, 1, 1, 1), v1 (0, 0, 0, 0), t# (0, 0, 0, 1).
ps1x::Varying InputNamed(const ps1x::DrawInputs& in, const std::string& name) {
  const int index = name.size() == 2 ? name[1] - '0' : -1;
  if (name[0] == 'v' && index >= 0 && index < ps1x::kNumColors) {
    const std::optional<ps1x::Varying>& v = in.colors[size_t(index)];
    return v ? *v : ps1x::Varying::Constant(index == 0 ? ps1x::Float4{1, 1, 1, 1} : ps1x::Float4{});
  }
  if (name[0] == 't' && index >= 0 && index < ps1x::kNumTexcoords) {
    const std::optional<ps1x::Varying>& t = in.texcoords[size_t(index)];
    return t ? *t : ps1x::Varying::Constant({0, 0, 0, 1});
  }
  Fail("the vertex interface names an input " + name + " that this example does not know");
}

// The quad's vertices as the vertex interface wants them: one interleaved float record per
// vertex with each attribute of VertexInterface::attributes at its own offset, so that the
// attribute descriptions below are all the pipeline needs.
struct QuadVertices {
  std::vector<VkVertexInputAttributeDescription> attributes;
  uint32_t stride = 0;
  size_t count = 4;  // a triangle strip: top left, top right, bottom left, bottom right
  std::vector<float> data;
};

QuadVertices MakeQuadVertices(const ps1x::VertexInterface& vi, const ps1x::DrawInputs& in) {
  QuadVertices q;
  std::vector<uint32_t> first_float;  // of each attribute in a vertex's record
  for (const ps1x::VertexAttribute& a : vi.attributes) {
    first_float.push_back(q.stride / 4);
    q.attributes.push_back({a.location, 0, AttributeFormat(a.components), q.stride});
    q.stride += 4u * a.components;
  }
  q.data.assign(q.count * q.stride / 4, 0.0f);
  // Each attribute's value at the four corners. The position is in Vulkan's clip space (y
  // down); the other attributes carry a fragment input, as the varyings say, whose gradient
  // is affine, so that the bottom-right corner is top_right + bottom_left - top_left.
  for (size_t i = 0; i < vi.attributes.size(); ++i) {
    ps1x::Varying g = ps1x::Varying::Gradient({-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1});
    if (vi.attributes[i].name != "position") {
      auto var = std::find_if(vi.varyings.begin(), vi.varyings.end(),
                              [&](const ps1x::VertexVarying& v) { return v.attribute == int(i); });
      if (var == vi.varyings.end()) Fail("no varying reads " + vi.attributes[i].name);
      g = InputNamed(in, var->name);
    }
    for (size_t corner = 0; corner < q.count; ++corner)
      for (size_t c = 0; c < vi.attributes[i].components; ++c)
        q.data[corner * q.stride / 4 + first_float[i] + c] =
            corner == 0   ? g.top_left[c]
            : corner == 1 ? g.top_right[c]
            : corner == 2 ? g.bottom_left[c]
                          : g.top_right[c] + g.bottom_left[c] - g.top_left[c];
  }
  return q;
}

// The bytes of the uniform block and of the push-constant range the reflection describes: c#
// at its offset, each stage's bump-environment matrix and luminance parameters at theirs, in
// the block the reflection names for each (a push-constant offset counts from the range's
// start, push_constant_offset).
struct ShaderData {
  std::vector<uint8_t> uniforms;
  std::vector<uint8_t> push;
};

ShaderData MakeShaderData(const ps1x::Reflection& r, const ps1x::DrawInputs& in) {
  ShaderData d;
  d.uniforms.assign(r.has_uniform_block ? r.uniform_size : 0, 0);
  d.push.assign(r.has_push_constants ? r.push_constant_size : 0, 0);
  auto put = [&](bool in_push, uint32_t offset, const void* bytes, size_t size) {
    std::vector<uint8_t>& block = in_push ? d.push : d.uniforms;
    const uint32_t base = in_push ? r.push_constant_offset : 0;
    if (offset < base || offset - base + size > block.size())
      Fail("the reflection puts a value outside its block");
    std::memcpy(&block[offset - base], bytes, size);
  };
  for (const ps1x::ConstantInfo& c : r.constants)
    put(r.constants_in_push_constants, c.offset, in.constants[size_t(c.index)].data(), 16);
  for (const ps1x::StageInfo& s : r.stages) {
    const ps1x::StageBinding& b = in.stages[size_t(s.stage)];
    if (s.bump_matrix) put(r.bump_in_push_constants, s.bump_matrix_offset, b.bumpenv.data(), 16);
    if (s.bump_luminance) {
      const float lum[2] = {b.lscale, b.loffset};
      put(r.bump_in_push_constants, s.bump_luminance_offset, lum, sizeof(lum));
    }
  }
  return d;
}

}  // namespace

std::vector<uint8_t> DrawQuad(const Gpu& gpu, const ps1x::CompileResult& shader,
                              const ps1x::VertexInterface& vertex, const ps1x::DrawInputs& in) {
  const ps1x::Reflection& refl = shader.reflection;
  const uint32_t width = uint32_t(in.width), height = uint32_t(in.height);
  Cleanup cleanup;
  VkDevice dev = gpu.device;
  if (refl.output == ps1x::OutputConversion::kNone)
    Fail("this example draws to an RGBA8 UNORM target: compile with kUnorm8 or kSaturate");

  // 1. The pipeline layout: per descriptor set number the reflection uses, one combined image
  //    sampler per sampled stage and the uniform block at their bindings (an empty layout for
  //    a set number in between), and the fragment stage's push-constant range.
  std::map<uint32_t, std::vector<VkDescriptorSetLayoutBinding>> bindings;
  for (const ps1x::StageInfo& s : refl.stages) {
    if (!s.sampled) continue;
    if (s.type != ps1x::TextureType::k2d) Fail("this example binds 2D textures only");
    bindings[s.set].push_back({s.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                               VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  }
  if (refl.has_uniform_block)
    bindings[refl.uniform_set].push_back({refl.uniform_binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                          1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
  const uint32_t set_count = bindings.empty() ? 0 : bindings.rbegin()->first + 1;
  std::vector<VkDescriptorSetLayout> set_layouts(set_count);
  for (uint32_t number = 0; number < set_count; ++number) {
    auto it = bindings.find(number);
    auto info =
        Info<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    info.bindingCount = it == bindings.end() ? 0 : uint32_t(it->second.size());
    info.pBindings = it == bindings.end() ? nullptr : it->second.data();
    Check(vkCreateDescriptorSetLayout(dev, &info, nullptr, &set_layouts[number]),
          "vkCreateDescriptorSetLayout");
    cleanup.Add([=, l = set_layouts[number]] { vkDestroyDescriptorSetLayout(dev, l, nullptr); });
  }
  if (refl.has_push_constants &&
      refl.push_constant_offset + refl.push_constant_size > gpu.max_push_constants_size)
    Fail("the shader's push constants do not fit the device's maxPushConstantsSize");
  const VkPushConstantRange push_range{VK_SHADER_STAGE_FRAGMENT_BIT, refl.push_constant_offset,
                                       refl.push_constant_size};
  auto layout_info =
      Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  layout_info.setLayoutCount = set_count;
  layout_info.pSetLayouts = set_layouts.data();
  layout_info.pushConstantRangeCount = refl.has_push_constants ? 1 : 0;
  layout_info.pPushConstantRanges = &push_range;
  VkPipelineLayout pipeline_layout;
  Check(vkCreatePipelineLayout(dev, &layout_info, nullptr, &pipeline_layout),
        "vkCreatePipelineLayout");
  cleanup.Add([=] { vkDestroyPipelineLayout(dev, pipeline_layout, nullptr); });

  // 2. The render target (RGBA8 UNORM, as ps.1.x writes) and a render pass that clears it to
  //    the colour a discarded pixel keeps.
  Image target =
      CreateImage(gpu, width, height,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, &cleanup);
  VkAttachmentDescription attachment{};
  attachment.format = VK_FORMAT_R8G8B8A8_UNORM;
  attachment.samples = VK_SAMPLE_COUNT_1_BIT;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachment.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachment.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  // The shader writes its colour at Reflection::output_location: that colour attachment of the
  // subpass (the attachments before it unused).
  std::vector<VkAttachmentReference> color_refs(
      refl.output_location + 1, {VK_ATTACHMENT_UNUSED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
  color_refs.back().attachment = 0;
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = uint32_t(color_refs.size());
  subpass.pColorAttachments = color_refs.data();
  VkSubpassDependency to_copy{};  // the copy to the host buffer waits for the pass's writes
  to_copy.srcSubpass = 0;
  to_copy.dstSubpass = VK_SUBPASS_EXTERNAL;
  to_copy.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  to_copy.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  to_copy.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  to_copy.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  auto pass_info = Info<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
  pass_info.attachmentCount = 1;
  pass_info.pAttachments = &attachment;
  pass_info.subpassCount = 1;
  pass_info.pSubpasses = &subpass;
  pass_info.dependencyCount = 1;
  pass_info.pDependencies = &to_copy;
  VkRenderPass pass;
  Check(vkCreateRenderPass(dev, &pass_info, nullptr, &pass), "vkCreateRenderPass");
  cleanup.Add([=] { vkDestroyRenderPass(dev, pass, nullptr); });
  auto fb_info = Info<VkFramebufferCreateInfo>(VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO);
  fb_info.renderPass = pass;
  fb_info.attachmentCount = 1;
  fb_info.pAttachments = &target.view;
  fb_info.width = width;
  fb_info.height = height;
  fb_info.layers = 1;
  VkFramebuffer framebuffer;
  Check(vkCreateFramebuffer(dev, &fb_info, nullptr, &framebuffer), "vkCreateFramebuffer");
  cleanup.Add([=] { vkDestroyFramebuffer(dev, framebuffer, nullptr); });

  // 3. The pipeline: ps1x's pass-through vertex shader, reading the attributes of the vertex
  //    interface, and ps1x's fragment shader.
  auto module = [&](const std::vector<uint32_t>& words) {
    auto info = Info<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
    info.codeSize = words.size() * sizeof(uint32_t);
    info.pCode = words.data();
    VkShaderModule m;
    Check(vkCreateShaderModule(dev, &info, nullptr, &m), "vkCreateShaderModule");
    cleanup.Add([=] { vkDestroyShaderModule(dev, m, nullptr); });
    return m;
  };
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = module(vertex.spirv);
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = module(shader.spirv);
  stages[1].pName = "main";

  QuadVertices vertices = MakeQuadVertices(vertex, in);
  VkVertexInputBindingDescription vertex_binding{0, vertices.stride, VK_VERTEX_INPUT_RATE_VERTEX};
  auto vertex_input = Info<VkPipelineVertexInputStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &vertex_binding;
  vertex_input.vertexAttributeDescriptionCount = uint32_t(vertices.attributes.size());
  vertex_input.pVertexAttributeDescriptions = vertices.attributes.data();
  auto assembly = Info<VkPipelineInputAssemblyStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  VkViewport viewport{0, 0, float(width), float(height), 0, 1};
  VkRect2D scissor{{0, 0}, {width, height}};
  auto viewport_state = Info<VkPipelineViewportStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  auto raster = Info<VkPipelineRasterizationStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1;
  auto multisample = Info<VkPipelineMultisampleStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  std::vector<VkPipelineColorBlendAttachmentState> blend(color_refs.size());
  for (VkPipelineColorBlendAttachmentState& b : blend)
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                       VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  auto blend_state = Info<VkPipelineColorBlendStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
  blend_state.attachmentCount = uint32_t(blend.size());
  blend_state.pAttachments = blend.data();
  auto pipeline_info =
      Info<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
  pipeline_info.stageCount = 2;
  pipeline_info.pStages = stages;
  pipeline_info.pVertexInputState = &vertex_input;
  pipeline_info.pInputAssemblyState = &assembly;
  pipeline_info.pViewportState = &viewport_state;
  pipeline_info.pRasterizationState = &raster;
  pipeline_info.pMultisampleState = &multisample;
  pipeline_info.pColorBlendState = &blend_state;
  pipeline_info.layout = pipeline_layout;
  pipeline_info.renderPass = pass;
  VkPipeline pipeline;
  Check(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline),
        "vkCreateGraphicsPipelines");
  cleanup.Add([=] { vkDestroyPipeline(dev, pipeline, nullptr); });

  // 4. The resources: the quad's vertices, the uniform block and push constants, the textures
  //    with their samplers.
  Buffer vertex_buffer =
      CreateBuffer(gpu, vertices.data.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                   vertices.data.data(), &cleanup);
  const ShaderData data = MakeShaderData(refl, in);
  const std::vector<uint8_t>& push = data.push;
  Buffer uniform_buffer;
  if (refl.has_uniform_block)
    uniform_buffer = CreateBuffer(gpu, data.uniforms.size(), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  data.uniforms.data(), &cleanup);

  struct Texture {
    uint32_t set, binding;
    Image image;
    Buffer staging;
    uint32_t width, height;
    VkSampler sampler;
  };
  std::vector<Texture> textures;
  for (const ps1x::StageInfo& s : refl.stages) {
    if (!s.sampled) continue;
    const ps1x::StageBinding& b = in.stages[size_t(s.stage)];
    if (!b.texture || b.texture->format != ps1x::TexelFormat::kRgba8) {
      Fail("stage " + std::to_string(s.stage) + " needs an RGBA8 texture in this example");
    }
    std::vector<uint8_t> texels(b.texture->codes.size());
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = uint8_t(b.texture->codes[i]);
    Texture t;
    t.set = s.set;
    t.binding = s.binding;
    t.width = uint32_t(b.texture->width);
    t.height = uint32_t(b.texture->height);
    t.image = CreateImage(gpu, t.width, t.height,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, &cleanup);
    t.staging =
        CreateBuffer(gpu, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, texels.data(), &cleanup);
    auto sampler = Info<VkSamplerCreateInfo>(VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO);
    VkFilter filter = b.filter == ps1x::Filter::kLinear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    sampler.magFilter = sampler.minFilter = filter;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = AddressMode(b.address[0]);
    sampler.addressModeV = AddressMode(b.address[1]);
    sampler.addressModeW = AddressMode(b.address[2]);
    sampler.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    Check(vkCreateSampler(dev, &sampler, nullptr, &t.sampler), "vkCreateSampler");
    cleanup.Add([=, handle = t.sampler] { vkDestroySampler(dev, handle, nullptr); });
    textures.push_back(t);
  }
  Buffer readback = CreateBuffer(gpu, VkDeviceSize(width) * height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, nullptr, &cleanup);

  // 5. One descriptor set per set number that has bindings.
  std::vector<VkDescriptorPoolSize> sizes;
  if (!textures.empty())
    sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(textures.size())});
  if (refl.has_uniform_block) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1});
  std::map<uint32_t, VkDescriptorSet> sets;
  if (!bindings.empty()) {
    auto pool_info =
        Info<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    pool_info.maxSets = uint32_t(bindings.size());
    pool_info.poolSizeCount = uint32_t(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    Check(vkCreateDescriptorPool(dev, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
    cleanup.Add([=] { vkDestroyDescriptorPool(dev, pool, nullptr); });
    for (const auto& entry : bindings) {
      auto alloc =
          Info<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
      alloc.descriptorPool = pool;
      alloc.descriptorSetCount = 1;
      alloc.pSetLayouts = &set_layouts[entry.first];
      Check(vkAllocateDescriptorSets(dev, &alloc, &sets[entry.first]), "vkAllocateDescriptorSets");
    }
    std::vector<VkDescriptorImageInfo> image_infos(textures.size());
    std::vector<VkWriteDescriptorSet> writes;
    for (size_t i = 0; i < textures.size(); ++i) {
      image_infos[i] = {textures[i].sampler, textures[i].image.view,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      auto w = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      w.dstSet = sets[textures[i].set];
      w.dstBinding = textures[i].binding;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w.pImageInfo = &image_infos[i];
      writes.push_back(w);
    }
    VkDescriptorBufferInfo buffer_info{uniform_buffer.buffer, 0, refl.uniform_size};
    if (refl.has_uniform_block) {
      auto w = Info<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      w.dstSet = sets[refl.uniform_set];
      w.dstBinding = refl.uniform_binding;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      w.pBufferInfo = &buffer_info;
      writes.push_back(w);
    }
    vkUpdateDescriptorSets(dev, uint32_t(writes.size()), writes.data(), 0, nullptr);
  }

  // 6. One command buffer: upload the textures, draw the quad, copy the target to the host.
  auto cmd_info = Info<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
  cmd_info.commandPool = gpu.command_pool;
  cmd_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cmd_info.commandBufferCount = 1;
  VkCommandBuffer cmd;
  Check(vkAllocateCommandBuffers(dev, &cmd_info, &cmd), "vkAllocateCommandBuffers");
  cleanup.Add([=, pool = gpu.command_pool] { vkFreeCommandBuffers(dev, pool, 1, &cmd); });
  auto begin = Info<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  Check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  for (const Texture& t : textures) {
    Barrier(cmd, t.image.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {t.width, t.height, 1};
    vkCmdCopyBufferToImage(cmd, t.staging.buffer, t.image.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    Barrier(cmd, t.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
            VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
            VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  }
  VkClearValue clear;
  std::memcpy(clear.color.float32, in.clear.data(), 16);
  auto pass_begin = Info<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
  pass_begin.renderPass = pass;
  pass_begin.framebuffer = framebuffer;
  pass_begin.renderArea = scissor;
  pass_begin.clearValueCount = 1;
  pass_begin.pClearValues = &clear;
  vkCmdBeginRenderPass(cmd, &pass_begin, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  for (const auto& [number, set] : sets)  // each at its own set number
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, number, 1, &set,
                            0, nullptr);
  if (refl.has_push_constants)
    vkCmdPushConstants(cmd, pipeline_layout, VK_SHADER_STAGE_FRAGMENT_BIT,
                       refl.push_constant_offset, refl.push_constant_size, push.data());
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &offset);
  vkCmdDraw(cmd, uint32_t(vertices.count), 1, 0, 0);
  vkCmdEndRenderPass(cmd);
  VkBufferImageCopy copy{};
  copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  copy.imageExtent = {width, height, 1};
  vkCmdCopyImageToBuffer(cmd, target.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer,
                         1, &copy);
  auto to_host = Info<VkBufferMemoryBarrier>(VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER);
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  to_host.srcQueueFamilyIndex = to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.buffer = readback.buffer;
  to_host.size = VK_WHOLE_SIZE;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                       nullptr, 1, &to_host, 0, nullptr);
  Check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  auto fence_info = Info<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  VkFence fence;
  Check(vkCreateFence(dev, &fence_info, nullptr, &fence), "vkCreateFence");
  cleanup.Add([=] { vkDestroyFence(dev, fence, nullptr); });
  auto submit = Info<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  Check(vkQueueSubmit(gpu.queue, 1, &submit, fence), "vkQueueSubmit");
  Check(vkWaitForFences(dev, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");

  // 7. The pixels, row 0 at the top (the copy is tightly packed: 4 bytes a pixel).
  std::vector<uint8_t> pixels(size_t(width) * height * 4);
  void* mapped;
  Check(vkMapMemory(dev, readback.memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
  std::memcpy(pixels.data(), mapped, pixels.size());
  vkUnmapMemory(dev, readback.memory);
  return pixels;
}

}  // namespace example
