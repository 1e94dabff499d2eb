// The draw's passes: the main pass (the request's fragment shader, its descriptor set layouts,
// render pass, attachments and pipeline) and the extra passes that share its vertex shader
// and geometry (input capture, mesh coverage).
#include <algorithm>
#include <map>
#include <string_view>
#include <utility>

#include "backend/spirv/compiler.h"
#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {
namespace {

/// A module of the runtime's own GLSL (fixed templates, not validated with SPIRV-Tools: the
/// Vulkan tests run them under the validation layer).
Result<ShaderModule> CompileShaderModule(const Context& ctx, std::string_view glsl,
                                         spirv::Stage stage) {
  auto words = spirv::Compile(glsl, {.validate = false, .stage = stage});
  if (!words) return words.error();
  return CreateShaderModule(ctx, *words);
}

/// One layout per set index up to the highest used (empty ones between), then the pipeline
/// layout over them.
Status CreateLayouts(const Context& ctx, const DrawRequest& req, MainPass& main_pass) {
  const VkDevice dev = ctx.device();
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
  for (uint32_t s = 0; s < set_count; ++s) {
    const auto& b = set_bindings[s];
    auto ci =
        Info<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    ci.bindingCount = uint32_t(b.size());
    ci.pBindings = b.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    VkResult r = vkCreateDescriptorSetLayout(dev, &ci, nullptr, &layout);
    if (r != VK_SUCCESS) return VulkanError("vkCreateDescriptorSetLayout", r);
    main_pass.set_layouts.emplace_back(dev, layout);
    main_pass.raw_set_layouts.push_back(layout);
  }
  auto plci = Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  plci.setLayoutCount = set_count;
  plci.pSetLayouts = main_pass.raw_set_layouts.data();
  VkPushConstantRange push{};
  if (req.push_constants) {
    push = {VK_SHADER_STAGE_FRAGMENT_BIT, req.push_constants->offset,
            uint32_t(req.push_constants->data.size())};
    plci.pushConstantRangeCount = 1;
    plci.pPushConstantRanges = &push;
  }
  VkPipelineLayout raw_pl = VK_NULL_HANDLE;
  VkResult r = vkCreatePipelineLayout(dev, &plci, nullptr, &raw_pl);
  if (r != VK_SUCCESS) return VulkanError("vkCreatePipelineLayout", r);
  main_pass.layout = PipelineLayout(dev, raw_pl);
  return {};
}

/// The main render pass, its colour and depth/stencil attachments and framebuffer.
Status CreateMainTarget(const Context& ctx, const DrawRequest& req, const DrawFormats& formats,
                        MainPass& main_pass) {
  const bool mesh = req.mesh.has_value();
  const VkFormat ds_format = formats.depth_stencil;
  RenderPassDesc rpd;
  rpd.colors = {kColorFormat};
  rpd.depth_stencil = ds_format;
  rpd.has_depth = req.writes_depth || mesh;
  rpd.has_stencil = req.discards;
  auto render_pass = CreateRenderPass(ctx, rpd);
  if (!render_pass) return render_pass.error();
  main_pass.render_pass = std::move(*render_pass);
  auto color = CreateAttachment(ctx, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, req.width, req.height);
  if (!color) return color.error();
  main_pass.color = std::move(*color);
  std::vector<VkImageView> views{main_pass.color.view.get()};
  if (ds_format != VK_FORMAT_UNDEFINED) {
    // A view of a combined format names both aspects.
    VkImageAspectFlags view_aspect = 0;
    if (req.writes_depth || mesh) view_aspect |= VK_IMAGE_ASPECT_DEPTH_BIT;
    if (req.discards) view_aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
    if (ds_format == VK_FORMAT_D32_SFLOAT_S8_UINT || ds_format == VK_FORMAT_D24_UNORM_S8_UINT ||
        ds_format == VK_FORMAT_D16_UNORM_S8_UINT)
      view_aspect = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    auto a = CreateAttachment(ctx, ds_format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              view_aspect, req.width, req.height);
    if (!a) return a.error();
    main_pass.depth_stencil = std::move(*a);
    views.push_back(main_pass.depth_stencil->view.get());
  }
  auto framebuffer =
      CreateFramebuffer(ctx, main_pass.render_pass.get(), views, req.width, req.height);
  if (!framebuffer) return framebuffer.error();
  main_pass.framebuffer = std::move(*framebuffer);
  return {};
}

/// The render pass and framebuffer of an extra pass: `colors` attachments of `color_format`
/// with a read-back buffer each, and for a mesh its own depth buffer.
Status CreateExtraTarget(const Context& ctx, const DrawRequest& req, const DrawFormats& formats,
                         VkFormat color_format, size_t colors, CapturePass& cp) {
  const bool mesh = req.mesh.has_value();
  const uint32_t w = req.width;
  const uint32_t h = req.height;
  RenderPassDesc crp;
  crp.colors.assign(colors, color_format);
  crp.depth_stencil = formats.mesh_depth;
  crp.has_depth = mesh;
  auto rp = CreateRenderPass(ctx, crp);
  if (!rp) return rp.error();
  cp.render_pass = std::move(*rp);
  std::vector<VkImageView> views;
  const VkDeviceSize texel_bytes = color_format == kFloatFormat ? sizeof(Float4) : 4;
  for (size_t k = 0; k < colors; ++k) {
    auto a = CreateAttachment(ctx, color_format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_COLOR_BIT, w, h);
    if (!a) return a.error();
    views.push_back(a->view.get());
    cp.attachments.push_back(std::move(*a));
    auto b = CreateHostBuffer(ctx, size_t(w) * h * texel_bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!b) return b.error();
    cp.readback.push_back(std::move(*b));
  }
  if (mesh) {
    auto a = CreateAttachment(ctx, formats.mesh_depth, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT, w, h);
    if (!a) return a.error();
    views.push_back(a->view.get());
    cp.depth = std::move(*a);
  }
  auto fb = CreateFramebuffer(ctx, cp.render_pass.get(), views, w, h);
  if (!fb) return fb.error();
  cp.framebuffer = std::move(*fb);
  return {};
}

/// The fragment shader `glsl` and the pipeline of an extra pass (no depth writes, no stencil).
Status CreateExtraPipeline(const Context& ctx, const MainPass& main_pass, const ExtraPasses& extra,
                           std::string_view glsl, CapturePass& cp) {
  auto module = CompileShaderModule(ctx, glsl, spirv::Stage::kFragment);
  if (!module) return module.error();
  cp.fragment = std::move(*module);
  PipelineDesc desc = main_pass.desc;
  desc.render_pass = cp.render_pass.get();
  desc.layout = extra.layout.get();
  desc.fragment = cp.fragment.get();
  desc.color_attachments = uint32_t(cp.attachments.size());
  desc.depth_write = false;
  desc.stencil_mark = false;
  auto p = CreateQuadPipeline(ctx, desc);
  if (!p) return p.error();
  cp.pipeline = std::move(*p);
  return {};
}

/// Capture passes: each writes up to the per-pass attachment limit of varyings to RGBA32F.
Status CreateCapturePasses(const Context& ctx, const DrawRequest& req, const DrawFormats& formats,
                           const MainPass& main_pass, ExtraPasses& extra) {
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
    if (Status s = CreateExtraTarget(ctx, req, formats, kFloatFormat, cp.count, cp); !s) return s;
    const std::string glsl = CaptureFragmentShaderGlsl(req.varyings, cp.first, cp.count);
    if (Status s = CreateExtraPipeline(ctx, main_pass, extra, glsl, cp); !s) return s;
    extra.captures.push_back(std::move(cp));
  }
  return {};
}

}  // namespace

Result<MainPass> CreateMainPass(const Context& ctx, const DrawRequest& req,
                                const DrawFormats& formats) {
  MainPass main_pass;
  auto vs = CompileShaderModule(ctx, QuadVertexShaderGlsl(req.varyings), spirv::Stage::kVertex);
  if (!vs) return vs.error();
  main_pass.vertex = std::move(*vs);
  auto fs = CreateShaderModule(ctx, req.fragment_spirv);
  if (!fs) return fs.error();
  main_pass.fragment = std::move(*fs);
  if (Status s = CreateLayouts(ctx, req, main_pass); !s) return s.error();
  if (Status s = CreateMainTarget(ctx, req, formats, main_pass); !s) return s.error();

  PipelineDesc& pd = main_pass.desc;
  pd.render_pass = main_pass.render_pass.get();
  pd.layout = main_pass.layout.get();
  pd.vertex = main_pass.vertex.get();
  pd.fragment = main_pass.fragment.get();
  pd.width = req.width;
  pd.height = req.height;
  pd.color_attachments = 1;
  pd.attributes = uint32_t(req.varyings.size()) + 1;
  pd.depth_write = req.writes_depth;
  pd.stencil_mark = req.discards;
  pd.mesh = req.mesh.has_value();
  auto pipeline = CreateQuadPipeline(ctx, pd);
  if (!pipeline) return pipeline.error();
  main_pass.pipeline = std::move(*pipeline);
  return main_pass;
}

Result<ExtraPasses> CreateExtraPasses(const Context& ctx, const DrawRequest& req,
                                      const DrawFormats& formats, const MainPass& main_pass) {
  ExtraPasses extra;
  const bool mesh = req.mesh.has_value();
  const bool capturing = req.capture_inputs && !req.varyings.empty();
  if (!capturing && !mesh) return extra;
  const VkDevice dev = ctx.device();
  auto ci = Info<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  VkPipelineLayout raw = VK_NULL_HANDLE;
  VkResult r = vkCreatePipelineLayout(dev, &ci, nullptr, &raw);
  if (r != VK_SUCCESS) return VulkanError("vkCreatePipelineLayout", r);
  extra.layout = PipelineLayout(dev, raw);
  if (capturing)
    if (Status s = CreateCapturePasses(ctx, req, formats, main_pass, extra); !s) return s.error();
  if (mesh) {
    // Coverage: the same depth test; the fragment shader writes 1 to an RGBA8 attachment
    // cleared to 0.
    CapturePass cp;
    if (Status s = CreateExtraTarget(ctx, req, formats, kColorFormat, 1, cp); !s) return s.error();
    constexpr std::string_view kCoverageGlsl =
        "#version 450\nlayout(location = 0) out vec4 covered;\n"
        "void main() { covered = vec4(1.0); }\n";
    if (Status s = CreateExtraPipeline(ctx, main_pass, extra, kCoverageGlsl, cp); !s)
      return s.error();
    extra.coverage = std::move(cp);
  }
  return extra;
}

}  // namespace ps1x::vulkan::draw_internal
