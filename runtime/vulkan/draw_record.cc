// The draw's command recording: geometry, the main pass, the extra passes and the copies of
// every attachment to host memory.
#include <vector>

#include "runtime/vulkan/draw_internal.h"

namespace ps1x::vulkan::draw_internal {
namespace {

/// An extra pass: attachments cleared to 0 (depth to 1.0), the geometry drawn, each colour
/// attachment copied to its read-back buffer.
void RecordExtraPass(VkCommandBuffer cmd, const DrawRequest& req, const DrawResources& res,
                     const CapturePass& cp) {
  const uint32_t w = req.width;
  const uint32_t h = req.height;
  const bool mesh = req.mesh.has_value();
  const size_t colors = cp.attachments.size();
  std::vector<VkClearValue> zero(colors + (mesh ? 1 : 0));
  if (mesh) zero.back().depthStencil = {1.0f, 0};
  auto bi = Info<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
  bi.renderPass = cp.render_pass.get();
  bi.framebuffer = cp.framebuffer.get();
  bi.renderArea = {{0, 0}, {w, h}};
  bi.clearValueCount = uint32_t(zero.size());
  bi.pClearValues = zero.data();
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, cp.pipeline.get());
  RecordGeometry(cmd, res);
  vkCmdEndRenderPass(cmd);
  for (size_t k = 0; k < colors; ++k)
    CopyImageToBuffer(cmd, cp.attachments[k].image.image.get(), VK_IMAGE_ASPECT_COLOR_BIT, w, h,
                      cp.readback[k].buffer.get(), 0);
}

/// Transfer writes, and the fragment shader's storage writes, made visible to the host.
void RecordHostBarriers(VkCommandBuffer cmd, const DrawResources& res) {
  auto to_host = Info<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &to_host, 0, nullptr, 0, nullptr);
  if (res.storage) {
    auto shader_to_host = Info<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    shader_to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    shader_to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0,
                         1, &shader_to_host, 0, nullptr, 0, nullptr);
  }
}

}  // namespace

void RecordGeometry(VkCommandBuffer cmd, const DrawResources& res) {
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, res.vertex.buffer.ptr(), &offset);
  if (res.index) {
    vkCmdBindIndexBuffer(cmd, res.index->buffer.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, res.index_count, 1, 0, 0, 0);
  } else {
    vkCmdDraw(cmd, 4, 1, 0, 0);
  }
}

void RecordMainPass(VkCommandBuffer cmd, const DrawRequest& req, const MainPass& main_pass,
                    const DrawResources& res) {
  VkClearValue clears[2]{};
  for (int c = 0; c < 4; ++c) clears[0].color.float32[c] = req.clear_color[c];
  clears[1].depthStencil = {1.0f, 0};
  auto bi = Info<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
  bi.renderPass = main_pass.render_pass.get();
  bi.framebuffer = main_pass.framebuffer.get();
  bi.renderArea = {{0, 0}, {req.width, req.height}};
  bi.clearValueCount = main_pass.depth_stencil ? 2 : 1;
  bi.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, main_pass.pipeline.get());
  if (!res.sets.empty())
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, main_pass.layout.get(), 0,
                            uint32_t(res.sets.size()), res.sets.data(), 0, nullptr);
  if (req.push_constants)
    vkCmdPushConstants(cmd, main_pass.layout.get(), VK_SHADER_STAGE_FRAGMENT_BIT,
                       req.push_constants->offset, uint32_t(req.push_constants->data.size()),
                       req.push_constants->data.data());
  RecordGeometry(cmd, res);
  vkCmdEndRenderPass(cmd);
}

Status RecordFrame(VkCommandBuffer cmd, const DrawRequest& req, const MainPass& main_pass,
                   const DrawResources& res, const ExtraPasses& extra) {
  const uint32_t w = req.width;
  const uint32_t h = req.height;
  auto begin = Info<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  VkResult r = vkBeginCommandBuffer(cmd, &begin);
  if (r != VK_SUCCESS) return VulkanError("vkBeginCommandBuffer", r);
  for (size_t i = 0; i < res.textures.size(); ++i)
    RecordTextureUpload(cmd, res.textures[i], *req.textures[i].texture);
  RecordMainPass(cmd, req, main_pass, res);
  CopyImageToBuffer(cmd, main_pass.color.image.image.get(), VK_IMAGE_ASPECT_COLOR_BIT, w, h,
                    res.color_readback.buffer.get(), 0);
  if (res.depth_readback)
    CopyImageToBuffer(cmd, main_pass.depth_stencil->image.image.get(), VK_IMAGE_ASPECT_DEPTH_BIT, w,
                      h, res.depth_readback->buffer.get(), 0);
  if (res.stencil_readback)
    CopyImageToBuffer(cmd, main_pass.depth_stencil->image.image.get(), VK_IMAGE_ASPECT_STENCIL_BIT,
                      w, h, res.stencil_readback->buffer.get(), 0);
  for (const CapturePass& cp : extra.captures) RecordExtraPass(cmd, req, res, cp);
  if (extra.coverage) RecordExtraPass(cmd, req, res, *extra.coverage);
  RecordHostBarriers(cmd, res);
  r = vkEndCommandBuffer(cmd);
  if (r != VK_SUCCESS) return VulkanError("vkEndCommandBuffer", r);
  return {};
}

}  // namespace ps1x::vulkan::draw_internal
