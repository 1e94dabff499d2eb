#include "runtime/vulkan/resources.h"

namespace ps1x::vulkan {

Result<HostBuffer> CreateHostBuffer(const Context& ctx, VkDeviceSize size,
                                    VkBufferUsageFlags usage) {
  HostBuffer out;
  out.size = size;
  auto bci = Info<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  bci.size = size;
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkResult r = vkCreateBuffer(ctx.device(), &bci, nullptr, &buffer);
  if (r != VK_SUCCESS) return VulkanError("vkCreateBuffer", r);
  out.buffer = Buffer(ctx.device(), buffer);

  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  auto type = ctx.FindMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                         VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (!type)
    return Error{ErrorKind::kUnsupported, "the device has no host-visible coherent memory"};
  auto mai = Info<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  r = vkAllocateMemory(ctx.device(), &mai, nullptr, &memory);
  if (r != VK_SUCCESS) return VulkanError("vkAllocateMemory", r);
  out.memory = DeviceMemory(ctx.device(), memory);
  r = vkBindBufferMemory(ctx.device(), buffer, memory, 0);
  if (r != VK_SUCCESS) return VulkanError("vkBindBufferMemory", r);
  r = vkMapMemory(ctx.device(), memory, 0, VK_WHOLE_SIZE, 0, &out.mapped);
  if (r != VK_SUCCESS) return VulkanError("vkMapMemory", r);
  return out;
}

Result<DeviceImage> CreateDeviceImage(const Context& ctx, const VkImageCreateInfo& info) {
  DeviceImage out;
  VkImage image = VK_NULL_HANDLE;
  VkResult r = vkCreateImage(ctx.device(), &info, nullptr, &image);
  if (r != VK_SUCCESS) return VulkanError("vkCreateImage", r);
  out.image = Image(ctx.device(), image);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device(), image, &req);
  auto type = ctx.FindMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) type = ctx.FindMemoryType(req.memoryTypeBits, 0);
  if (!type) return Error{ErrorKind::kUnsupported, "no memory type can hold the image"};
  auto mai = Info<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  r = vkAllocateMemory(ctx.device(), &mai, nullptr, &memory);
  if (r != VK_SUCCESS) return VulkanError("vkAllocateMemory", r);
  out.memory = DeviceMemory(ctx.device(), memory);
  r = vkBindImageMemory(ctx.device(), image, memory, 0);
  if (r != VK_SUCCESS) return VulkanError("vkBindImageMemory", r);
  return out;
}

Result<ImageView> CreateImageView(const Context& ctx, VkImage image, VkImageViewType type,
                                  VkFormat format, VkImageAspectFlags aspect, uint32_t layers) {
  auto vci = Info<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
  vci.image = image;
  vci.viewType = type;
  vci.format = format;
  vci.subresourceRange = {aspect, 0, 1, 0, layers};
  VkImageView view = VK_NULL_HANDLE;
  VkResult r = vkCreateImageView(ctx.device(), &vci, nullptr, &view);
  if (r != VK_SUCCESS) return VulkanError("vkCreateImageView", r);
  return ImageView(ctx.device(), view);
}

void TransitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, uint32_t layers,
                     VkImageLayout from, VkImageLayout to, VkPipelineStageFlags src_stage,
                     VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                     VkAccessFlags dst_access) {
  auto b = Info<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, layers};
  vkCmdPipelineBarrier(cmd, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

void CopyImageToBuffer(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                       uint32_t width, uint32_t height, VkBuffer buffer, VkDeviceSize offset) {
  VkBufferImageCopy region{};
  region.bufferOffset = offset;
  region.imageSubresource = {aspect, 0, 0, 1};
  region.imageExtent = {width, height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
}

}  // namespace ps1x::vulkan
