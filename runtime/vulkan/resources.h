// Buffer and image allocation for the draw runner: one VkDeviceMemory per resource (a draw
// creates a handful), host buffers persistently mapped and coherent.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "runtime/vulkan/context.h"
#include "runtime/vulkan/handle.h"
#include "runtime/vulkan/result.h"

namespace ps1x::vulkan {

/// A host-visible, host-coherent buffer, mapped for its whole lifetime.
struct HostBuffer {
  DeviceMemory memory;  // declared first: destroyed after the buffer
  Buffer buffer;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

/// A device image with its own memory (device-local when the device has such memory).
struct DeviceImage {
  DeviceMemory memory;
  Image image;
};

Result<HostBuffer> CreateHostBuffer(const Context& ctx, VkDeviceSize size,
                                    VkBufferUsageFlags usage);
Result<DeviceImage> CreateDeviceImage(const Context& ctx, const VkImageCreateInfo& info);
Result<ImageView> CreateImageView(const Context& ctx, VkImage image, VkImageViewType type,
                                  VkFormat format, VkImageAspectFlags aspect, uint32_t layers);

/// A layout transition of every mip 0 layer of `aspect`.
void TransitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t layers,
                     VkImageLayout from, VkImageLayout to, VkPipelineStageFlags src_stage,
                     VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                     VkAccessFlags dst_access);

/// Copies a 2D image aspect (layout TRANSFER_SRC_OPTIMAL) to `buffer` at `offset`, tightly.
void CopyImageToBuffer(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                       uint32_t width, uint32_t height, VkBuffer buffer, VkDeviceSize offset);

}  // namespace ps1x::vulkan
