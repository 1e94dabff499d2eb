#include "gpu.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace example {
namespace {

uint32_t MemoryType(const Gpu& gpu, uint32_t type_bits, VkMemoryPropertyFlags flags) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(gpu.physical_device, &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return i;
  std::fprintf(stderr, "no suitable memory type\n");
  std::exit(1);
}

VkDeviceMemory Allocate(const Gpu& gpu, VkMemoryRequirements req, VkMemoryPropertyFlags flags,
                        Cleanup* cleanup) {
  auto info = Info<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  info.allocationSize = req.size;
  info.memoryTypeIndex = MemoryType(gpu, req.memoryTypeBits, flags);
  VkDeviceMemory memory;
  Check(vkAllocateMemory(gpu.device, &info, nullptr, &memory), "vkAllocateMemory");
  cleanup->Add([&gpu, memory] { vkFreeMemory(gpu.device, memory, nullptr); });
  return memory;
}

}  // namespace

void Check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) {
    std::fprintf(stderr, "%s failed: VkResult %d\n", what, int(result));
    std::exit(1);
  }
}

Buffer CreateBuffer(const Gpu& gpu, VkDeviceSize size, VkBufferUsageFlags usage, const void* data,
                    Cleanup* cleanup) {
  auto info = Info<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  Buffer b;
  Check(vkCreateBuffer(gpu.device, &info, nullptr, &b.buffer), "vkCreateBuffer");
  cleanup->Add([&gpu, buffer = b.buffer] { vkDestroyBuffer(gpu.device, buffer, nullptr); });
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(gpu.device, b.buffer, &req);
  b.memory =
      Allocate(gpu, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
               cleanup);
  Check(vkBindBufferMemory(gpu.device, b.buffer, b.memory, 0), "vkBindBufferMemory");
  if (data) {
    void* mapped;
    Check(vkMapMemory(gpu.device, b.memory, 0, size, 0, &mapped), "vkMapMemory");
    std::memcpy(mapped, data, size_t(size));
    vkUnmapMemory(gpu.device, b.memory);
  }
  return b;
}

// A 2D RGBA8 image with a view, in device memory.

Image CreateImage(const Gpu& gpu, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                  Cleanup* cleanup) {
  auto info = Info<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  Image im;
  Check(vkCreateImage(gpu.device, &info, nullptr, &im.image), "vkCreateImage");
  cleanup->Add([&gpu, image = im.image] { vkDestroyImage(gpu.device, image, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(gpu.device, im.image, &req);
  VkDeviceMemory memory = Allocate(gpu, req, 0, cleanup);
  Check(vkBindImageMemory(gpu.device, im.image, memory, 0), "vkBindImageMemory");
  auto view = Info<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
  view.image = im.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = info.format;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  Check(vkCreateImageView(gpu.device, &view, nullptr, &im.view), "vkCreateImageView");
  cleanup->Add([&gpu, v = im.view] { vkDestroyImageView(gpu.device, v, nullptr); });
  return im;
}

void Barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
             VkAccessFlags src_access, VkAccessFlags dst_access, VkPipelineStageFlags src,
             VkPipelineStageFlags dst) {
  auto b = Info<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src, dst, 0, 0, nullptr, 0, nullptr, 1, &b);
}

bool CreateGpu(Gpu* gpu, std::string* why) {
  auto app = Info<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
  app.pApplicationName = "ps1x vulkan_renderer example";
  app.apiVersion = VK_API_VERSION_1_0;
  auto instance_info = Info<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
  instance_info.pApplicationInfo = &app;
  if (VkResult r = vkCreateInstance(&instance_info, nullptr, &gpu->instance); r != VK_SUCCESS) {
    *why = "vkCreateInstance failed (VkResult " + std::to_string(int(r)) + ")";
    return false;
  }
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(gpu->instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(gpu->instance, &count, devices.data());
  for (VkPhysicalDevice pd : devices) {
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &families, props.data());
    for (uint32_t f = 0; f < families && gpu->physical_device == VK_NULL_HANDLE; ++f) {
      if (props[f].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
        gpu->physical_device = pd;
        gpu->queue_family = f;
      }
    }
  }
  if (gpu->physical_device == VK_NULL_HANDLE) {
    *why = "no Vulkan device with a graphics queue";
    return false;
  }
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(gpu->physical_device, &props);
  gpu->name = props.deviceName;
  gpu->max_push_constants_size = props.limits.maxPushConstantsSize;

  const float priority = 1.0f;
  auto queue = Info<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  queue.queueFamilyIndex = gpu->queue_family;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  auto device_info = Info<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue;
  Check(vkCreateDevice(gpu->physical_device, &device_info, nullptr, &gpu->device),
        "vkCreateDevice");
  vkGetDeviceQueue(gpu->device, gpu->queue_family, 0, &gpu->queue);
  auto pool = Info<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  pool.queueFamilyIndex = gpu->queue_family;
  Check(vkCreateCommandPool(gpu->device, &pool, nullptr, &gpu->command_pool),
        "vkCreateCommandPool");
  return true;
}

void DestroyGpu(Gpu* gpu) {
  if (gpu->device) {
    vkDestroyCommandPool(gpu->device, gpu->command_pool, nullptr);
    vkDestroyDevice(gpu->device, nullptr);
  }
  if (gpu->instance) vkDestroyInstance(gpu->instance, nullptr);
  *gpu = Gpu{};
}

}  // namespace example
