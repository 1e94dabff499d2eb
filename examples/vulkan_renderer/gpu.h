// The Vulkan side of the example that knows nothing of ps1x: an instance and a device of its
// own, and the few helpers a draw needs (buffers, images, barriers, cleanup).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace example {

/// The Vulkan objects that live as long as the program.
struct Gpu {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
  VkCommandPool command_pool = VK_NULL_HANDLE;
  std::string name;                      ///< the device's name, "llvmpipe (LLVM 15.0.6, 256 bits)"
  uint32_t max_push_constants_size = 0;  ///< VkPhysicalDeviceLimits::maxPushConstantsSize
};

/// Creates an instance and a device with one graphics queue on the first device that has
/// one. Returns false with a reason when there is no Vulkan driver or device.
bool CreateGpu(Gpu* gpu, std::string* why);
void DestroyGpu(Gpu* gpu);

/// An example keeps error handling short: a failed Vulkan call ends the program.
void Check(VkResult result, const char* what);

/// A Vulkan info struct of type T, zeroed, with its sType.
template <typename T>
T Info(VkStructureType type) {
  T info{};
  info.sType = type;
  return info;
}

/// The objects of one draw, destroyed in reverse order of creation.
class Cleanup {
 public:
  ~Cleanup() {
    for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) (*it)();
  }
  void Add(std::function<void()> step) { steps_.push_back(std::move(step)); }

 private:
  std::vector<std::function<void()>> steps_;
};

/// A host-visible buffer holding `size` bytes, `data` copied in when given.
struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
};
Buffer CreateBuffer(const Gpu& gpu, VkDeviceSize size, VkBufferUsageFlags usage, const void* data,
                    Cleanup* cleanup);

/// A 2D RGBA8 image with a view, in device memory.
struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};
Image CreateImage(const Gpu& gpu, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                  Cleanup* cleanup);

/// An image layout transition.
void Barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
             VkAccessFlags src_access, VkAccessFlags dst_access, VkPipelineStageFlags src,
             VkPipelineStageFlags dst);

}  // namespace example
