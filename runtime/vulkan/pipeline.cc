#include "runtime/vulkan/pipeline.h"

#include <sstream>

namespace ps1x::vulkan {
namespace {

const char* Qualifier(Interpolation i) {
  switch (i) {
    case Interpolation::kSmooth:
      return "";
    case Interpolation::kNoPerspective:
      return "noperspective ";
    case Interpolation::kFlat:
      return "flat ";
  }
  return "";
}

}  // namespace

std::string QuadVertexShaderGlsl(const std::vector<Varying>& varyings) {
  std::ostringstream s;
  s << "#version 450\n"
    << "layout(location = 0) in vec4 ps1x_position;\n";
  for (size_t i = 0; i < varyings.size(); ++i) {
    s << "layout(location = " << i + 1 << ") in vec4 ps1x_attr" << i << ";\n";
    s << "layout(location = " << varyings[i].location << ") "
      << Qualifier(varyings[i].interpolation) << "out vec4 ps1x_var" << i << ";\n";
  }
  s << "void main() {\n  gl_Position = ps1x_position;\n";
  for (size_t i = 0; i < varyings.size(); ++i)
    s << "  ps1x_var" << i << " = ps1x_attr" << i << ";\n";
  s << "}\n";
  return s.str();
}

std::string CaptureFragmentShaderGlsl(const std::vector<Varying>& varyings, size_t first,
                                      size_t count) {
  std::ostringstream s;
  s << "#version 450\n";
  for (size_t k = 0; k < count; ++k) {
    const Varying& v = varyings[first + k];
    s << "layout(location = " << v.location << ") " << Qualifier(v.interpolation)
      << "in vec4 ps1x_in" << k << ";\n";
    s << "layout(location = " << k << ") out vec4 ps1x_out" << k << ";\n";
  }
  s << "void main() {\n";
  for (size_t k = 0; k < count; ++k) s << "  ps1x_out" << k << " = ps1x_in" << k << ";\n";
  s << "}\n";
  return s.str();
}

Result<ShaderModule> CreateShaderModule(const Context& ctx, const std::vector<uint32_t>& words) {
  auto ci = Info<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
  ci.codeSize = words.size() * sizeof(uint32_t);
  ci.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VkResult r = vkCreateShaderModule(ctx.device(), &ci, nullptr, &module);
  if (r != VK_SUCCESS) return VulkanError("vkCreateShaderModule", r);
  return ShaderModule(ctx.device(), module);
}

Result<RenderPass> CreateRenderPass(const Context& ctx, const RenderPassDesc& desc) {
  std::vector<VkAttachmentDescription> attachments;
  std::vector<VkAttachmentReference> color_refs;
  for (VkFormat f : desc.colors) {
    VkAttachmentDescription a{};
    a.format = f;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    a.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    color_refs.push_back(
        {static_cast<uint32_t>(attachments.size()), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    attachments.push_back(a);
  }
  VkAttachmentReference ds_ref{};
  const bool has_ds = desc.depth_stencil != VK_FORMAT_UNDEFINED;
  if (has_ds) {
    VkAttachmentDescription a{};
    a.format = desc.depth_stencil;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = desc.has_depth ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.storeOp = desc.has_depth ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.stencilLoadOp =
        desc.has_stencil ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp =
        desc.has_stencil ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    a.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    ds_ref = {static_cast<uint32_t>(attachments.size()),
              VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    attachments.push_back(a);
  }
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = static_cast<uint32_t>(color_refs.size());
  subpass.pColorAttachments = color_refs.data();
  subpass.pDepthStencilAttachment = has_ds ? &ds_ref : nullptr;

  const VkPipelineStageFlags attachment_stages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                 VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                 VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags attachment_writes =
      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  VkSubpassDependency deps[2]{};
  // Earlier readbacks of the same attachments (the timed draws reuse them) finish first.
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = attachment_stages | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[0].srcAccessMask = 0;
  deps[0].dstStageMask = attachment_stages;
  deps[0].dstAccessMask = attachment_writes | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  // The attachments are copied to host buffers after the pass.
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = attachment_stages;
  deps[1].srcAccessMask = attachment_writes;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

  auto ci = Info<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
  ci.attachmentCount = static_cast<uint32_t>(attachments.size());
  ci.pAttachments = attachments.data();
  ci.subpassCount = 1;
  ci.pSubpasses = &subpass;
  ci.dependencyCount = 2;
  ci.pDependencies = deps;
  VkRenderPass rp = VK_NULL_HANDLE;
  VkResult r = vkCreateRenderPass(ctx.device(), &ci, nullptr, &rp);
  if (r != VK_SUCCESS) return VulkanError("vkCreateRenderPass", r);
  return RenderPass(ctx.device(), rp);
}

Result<Pipeline> CreateQuadPipeline(const Context& ctx, const PipelineDesc& desc) {
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = desc.vertex;
  stages[0].pName = "main";
  stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = desc.fragment;
  stages[1].pName = "main";

  VkVertexInputBindingDescription binding{0, desc.attributes * 16u, VK_VERTEX_INPUT_RATE_VERTEX};
  std::vector<VkVertexInputAttributeDescription> attrs;
  for (uint32_t i = 0; i < desc.attributes; ++i)
    attrs.push_back({i, 0, VK_FORMAT_R32G32B32A32_SFLOAT, i * 16u});
  auto vi = Info<VkPipelineVertexInputStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO);
  vi.vertexBindingDescriptionCount = 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = static_cast<uint32_t>(attrs.size());
  vi.pVertexAttributeDescriptions = attrs.data();

  auto ia = Info<VkPipelineInputAssemblyStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO);
  ia.topology =
      desc.mesh ? VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;

  VkViewport viewport{0, 0, float(desc.width), float(desc.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {desc.width, desc.height}};
  auto vp = Info<VkPipelineViewportStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO);
  vp.viewportCount = 1;
  vp.pViewports = &viewport;
  vp.scissorCount = 1;
  vp.pScissors = &scissor;

  auto rs = Info<VkPipelineRasterizationStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO);
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = desc.mesh ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;

  auto ms = Info<VkPipelineMultisampleStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO);
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  auto ds = Info<VkPipelineDepthStencilStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO);
  ds.depthTestEnable = desc.depth_write || desc.mesh ? VK_TRUE : VK_FALSE;
  ds.depthWriteEnable = desc.depth_write || desc.mesh ? VK_TRUE : VK_FALSE;
  ds.depthCompareOp = desc.mesh ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_ALWAYS;
  ds.stencilTestEnable = desc.stencil_mark ? VK_TRUE : VK_FALSE;
  VkStencilOpState mark{};
  mark.failOp = VK_STENCIL_OP_KEEP;
  mark.passOp = VK_STENCIL_OP_REPLACE;
  mark.depthFailOp = VK_STENCIL_OP_REPLACE;
  mark.compareOp = VK_COMPARE_OP_ALWAYS;
  mark.compareMask = 0xFF;
  mark.writeMask = 0xFF;
  mark.reference = 1;
  ds.front = mark;
  ds.back = mark;
  ds.minDepthBounds = 0.0f;
  ds.maxDepthBounds = 1.0f;

  std::vector<VkPipelineColorBlendAttachmentState> blend(desc.color_attachments);
  for (auto& b : blend)
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                       VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  auto cb = Info<VkPipelineColorBlendStateCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO);
  cb.attachmentCount = desc.color_attachments;
  cb.pAttachments = blend.data();

  auto ci = Info<VkGraphicsPipelineCreateInfo>(VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO);
  ci.stageCount = 2;
  ci.pStages = stages;
  ci.pVertexInputState = &vi;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vp;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pDepthStencilState = (desc.depth_write || desc.stencil_mark || desc.mesh) ? &ds : nullptr;
  ci.pColorBlendState = &cb;
  ci.layout = desc.layout;
  ci.renderPass = desc.render_pass;
  ci.subpass = 0;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkResult r = vkCreateGraphicsPipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline);
  if (r != VK_SUCCESS) return VulkanError("vkCreateGraphicsPipelines", r);
  return Pipeline(ctx.device(), pipeline);
}

}  // namespace ps1x::vulkan
