// The full-screen-quad pipelines: the generated vertex shader, the input-capture fragment
// shader, render passes and graphics pipelines.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/handle.h"
#include "runtime/vulkan/result.h"

namespace ps1x::vulkan {

/// GLSL of the quad vertex shader: attribute 0 is the clip-space position, attribute 1 + i
/// is varying i, written unchanged to its fragment location.
std::string QuadVertexShaderGlsl(const std::vector<Varying>& varyings);

/// GLSL of a capture fragment shader: varyings[first + k] goes to colour output k.
std::string CaptureFragmentShaderGlsl(const std::vector<Varying>& varyings, size_t first,
                                      size_t count);

Result<ShaderModule> CreateShaderModule(const Context& ctx, const std::vector<uint32_t>& words);

struct RenderPassDesc {
  std::vector<VkFormat> colors;  ///< cleared, stored, final layout TRANSFER_SRC_OPTIMAL
  VkFormat depth_stencil = VK_FORMAT_UNDEFINED;
  bool has_depth = false;
  bool has_stencil = false;
};
Result<RenderPass> CreateRenderPass(const Context& ctx, const RenderPassDesc& desc);

struct PipelineDesc {
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule fragment = VK_NULL_HANDLE;
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t color_attachments = 1;
  uint32_t attributes = 1;    ///< vec4 attributes per vertex, position included
  bool depth_write = false;   ///< depth test ALWAYS, writes on
  bool stencil_mark = false;  ///< stencil test ALWAYS, surviving fragments write 1
  /// A mesh draw: indexed triangle list, back faces (clockwise on screen) culled, depth test
  /// LESS with writes (the render pass then has a depth aspect).
  bool mesh = false;
};
Result<Pipeline> CreateQuadPipeline(const Context& ctx, const PipelineDesc& desc);

}  // namespace ps1x::vulkan
