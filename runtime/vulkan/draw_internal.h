// The phases of Draw() (draw.cc), private to the draw runner:
//
//   CheckRequest      the request against the device's limits     draw_check.cc
//   PickFormats       the attachment formats                      draw_resources.cc
//   CreateMainPass    shaders, layouts, render pass, pipeline     draw_pipeline.cc
//   CreateResources   geometry, buffers, textures, descriptors    draw_resources.cc
//   CreateExtraPasses the input-capture and coverage passes       draw_pipeline.cc
//   RecordFrame       the command buffer of the read-back draw    draw_record.cc
//   SubmitAndWait     one submission, waited for                  draw_submit.cc
//   ReadBack          mapped read-back memory into DrawResult     draw_readback.cc
//   MeasureTiming     the timed re-draws of the main pass         draw_submit.cc
//
// Each phase's objects are owned by the struct it returns; Draw() keeps those structs in
// creation order, so they are destroyed in the reverse order, after the last submission.
#pragma once

#include <vulkan/vulkan.h>

#include <optional>
#include <string>
#include <vector>

#include "runtime/texture/texture.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/handle.h"
#include "runtime/vulkan/pipeline.h"
#include "runtime/vulkan/resources.h"
#include "runtime/vulkan/result.h"

namespace ps1x::vulkan::draw_internal {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kFloatFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

inline Error Invalid(std::string message) {
  return Error{ErrorKind::kInvalidRequest, std::move(message)};
}
inline Error Unsupported(std::string message) {
  return Error{ErrorKind::kUnsupported, std::move(message)};
}
inline std::string BindingName(uint32_t set, uint32_t binding) {
  return "set " + std::to_string(set) + " binding " + std::to_string(binding);
}

/// kInvalidRequest or kUnsupported when the request is inconsistent or beyond the device.
Status CheckRequest(const Context& ctx, const DrawRequest& req);

/// A 2D attachment image (also a transfer source, for read-back) and its view.
struct Attachment {
  DeviceImage image;
  ImageView view;
};
Result<Attachment> CreateAttachment(const Context& ctx, VkFormat format, VkImageUsageFlags usage,
                                    VkImageAspectFlags aspect, uint32_t w, uint32_t h);
Result<Framebuffer> CreateFramebuffer(const Context& ctx, VkRenderPass rp,
                                      const std::vector<VkImageView>& views, uint32_t w,
                                      uint32_t h);

struct DrawFormats {
  VkFormat depth_stencil = VK_FORMAT_UNDEFINED;  ///< main pass; UNDEFINED when it has none
  VkFormat mesh_depth = VK_FORMAT_UNDEFINED;     ///< capture and coverage passes of a mesh
};
/// The depth/stencil formats the request needs; kUnsupported when the device lacks one, or
/// cannot render and read back kColorFormat.
Result<DrawFormats> PickFormats(const Context& ctx, const DrawRequest& req);

/// The pass that runs the request's fragment shader.
struct MainPass {
  ShaderModule vertex;
  ShaderModule fragment;
  std::vector<DescriptorSetLayout> set_layouts;  ///< one per set index up to the highest used
  std::vector<VkDescriptorSetLayout> raw_set_layouts;
  PipelineLayout layout;
  RenderPass render_pass;
  Attachment color;
  std::optional<Attachment> depth_stencil;  ///< when the format has depth or stencil
  Framebuffer framebuffer;
  /// The main pipeline's description, which the capture and coverage pipelines start from.
  PipelineDesc desc;
  Pipeline pipeline;
};
Result<MainPass> CreateMainPass(const Context& ctx, const DrawRequest& req,
                                const DrawFormats& formats);

/// A sampled texture: its staging buffer (uploaded by RecordTextureUpload), image and sampler.
struct TextureResources {
  HostBuffer staging;
  DeviceImage image;
  ImageView view;
  Sampler sampler;
};
/// Appends to `notes` when the border colour had to be replaced.
Result<TextureResources> CreateTexture(const Context& ctx, const TextureBinding& t,
                                       std::vector<std::string>& notes);
/// Copies the staging buffer into the image, leaving it SHADER_READ_ONLY_OPTIMAL.
void RecordTextureUpload(VkCommandBuffer cmd, const TextureResources& t, const tex::Texture& tex);

/// What the main pass reads and writes, and the host buffers its attachments are copied to.
struct DrawResources {
  std::optional<HostBuffer> index;  ///< mesh draws: the triangle list
  HostBuffer vertex;                ///< position, then one vec4 per varying
  uint32_t index_count = 0;
  std::optional<HostBuffer> uniform;
  std::optional<HostBuffer> storage;  ///< zeroed
  std::vector<TextureResources> textures;
  DescriptorPool descriptor_pool;
  std::vector<VkDescriptorSet> sets;  ///< freed with the pool
  HostBuffer color_readback;
  std::optional<HostBuffer> depth_readback;    ///< when the shader writes depth
  std::optional<HostBuffer> stencil_readback;  ///< when the shader may discard
};
/// Appends to `notes` when a texture's border colour had to be replaced.
Result<DrawResources> CreateResources(const Context& ctx, const DrawRequest& req,
                                      const MainPass& main_pass, std::vector<std::string>& notes);

/// A pass with the main pass's vertex shader and geometry and a fragment shader of its own.
struct CapturePass {
  size_t first = 0;  ///< capture passes: the first varying it writes
  size_t count = 0;  ///< capture passes: how many varyings it writes
  RenderPass render_pass;
  std::vector<Attachment> attachments;
  Framebuffer framebuffer;
  ShaderModule fragment;
  Pipeline pipeline;
  std::vector<HostBuffer> readback;  ///< one per attachment
  std::optional<Attachment> depth;   ///< mesh draws: the depth test's own buffer
};
struct ExtraPasses {
  PipelineLayout layout;  ///< no descriptors; created when there is any extra pass
  std::vector<CapturePass> captures;
  std::optional<CapturePass> coverage;  ///< mesh draws
};
Result<ExtraPasses> CreateExtraPasses(const Context& ctx, const DrawRequest& req,
                                      const DrawFormats& formats, const MainPass& main_pass);

/// Binds the geometry and draws it.
void RecordGeometry(VkCommandBuffer cmd, const DrawResources& res);
/// The main render pass: clear, bind the pipeline and descriptor sets, draw.
void RecordMainPass(VkCommandBuffer cmd, const DrawRequest& req, const MainPass& main_pass,
                    const DrawResources& res);
/// Begins and ends `cmd`: texture uploads, the main pass, the extra passes, and copies of
/// every attachment to its read-back buffer, made visible to the host.
Status RecordFrame(VkCommandBuffer cmd, const DrawRequest& req, const MainPass& main_pass,
                   const DrawResources& res, const ExtraPasses& extra);

/// The command pool and fence of a draw's submissions.
struct Submission {
  CommandPool pool;
  Fence fence;
};
Result<Submission> CreateSubmission(const Context& ctx);
/// Submits `cmd`, waits for it and resets the fence.
Status SubmitAndWait(const Context& ctx, VkCommandBuffer cmd, VkFence fence);
/// Records RecordFrame into a new command buffer of `sub`, submits it and waits.
Status SubmitFrame(const Context& ctx, const DrawRequest& req, const MainPass& main_pass,
                   const DrawResources& res, const ExtraPasses& extra, const Submission& sub);

/// Copies the read-back buffers (after SubmitFrame) into `result`.
void ReadBack(const DrawRequest& req, const DrawResources& res, const ExtraPasses& extra,
              DrawResult& result);

/// Runs the main pass req.repeat more times, timed with GPU timestamps where the device has
/// them (and the request allows), otherwise with the wall clock.
Result<Timing> MeasureTiming(const Context& ctx, const DrawRequest& req, const MainPass& main_pass,
                             const DrawResources& res, const Submission& sub);

}  // namespace ps1x::vulkan::draw_internal
