// ps1x on the application's own Vulkan device: hand over the handles of a device the
// application created, and ps1x draws on it (and never destroys it).
//
// Requirements on the device: Vulkan 1.0 or later, `queue` belongs to `queue_family` and
// supports graphics, and the handles come from the same Vulkan loader ps1x links. No optional
// feature is assumed (custom border colours fall back to the nearest standard colour, with a
// note in RunResult::notes). ps1x submits to `queue` and waits for its own fences, so the
// application must not use the queue from another thread during a ps1x call.
#pragma once

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <memory>

#include "ps1x/ps1x.h"

namespace ps1x {

struct VulkanHandles {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkQueue queue = VK_NULL_HANDLE;
};

/// Wraps the application's device; the handles must outlive the returned Device. Returns
/// null when a handle is VK_NULL_HANDLE.
PS1X_API DevicePtr WrapDevice(const VulkanHandles& handles) noexcept;

/// The handles a Device draws with (those ps1x created, or the wrapped ones).
PS1X_API VulkanHandles HandlesOf(const Device& device) noexcept;

}  // namespace ps1x
