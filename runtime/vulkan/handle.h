// RAII owners for Vulkan objects. Each owner destroys its handle exactly once; owners move but
// do not copy. Objects freed implicitly with their parent (descriptor sets with their pool,
// command buffers with their command pool) have no owner of their own.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

namespace ps1x::vulkan {

/// A zero-initialised Vulkan info structure with its sType set.
template <typename T>
T Info(VkStructureType type) {
  T t{};
  t.sType = type;
  return t;
}

/// Owns one handle created from a VkDevice and destroyed by `Destroy(device, handle, nullptr)`.
template <typename T, auto Destroy>
class DeviceObject {
 public:
  DeviceObject() = default;
  DeviceObject(VkDevice device, T handle) : device_(device), handle_(handle) {}
  DeviceObject(const DeviceObject&) = delete;
  DeviceObject& operator=(const DeviceObject&) = delete;
  DeviceObject(DeviceObject&& o) noexcept
      : device_(o.device_), handle_(std::exchange(o.handle_, T{VK_NULL_HANDLE})) {}
  DeviceObject& operator=(DeviceObject&& o) noexcept {
    if (this != &o) {
      Reset();
      device_ = o.device_;
      handle_ = std::exchange(o.handle_, T{VK_NULL_HANDLE});
    }
    return *this;
  }
  ~DeviceObject() { Reset(); }

  void Reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  T get() const { return handle_; }
  /// Address for APIs that take arrays of handles (one element).
  const T* ptr() const { return &handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using Buffer = DeviceObject<VkBuffer, &vkDestroyBuffer>;
using Image = DeviceObject<VkImage, &vkDestroyImage>;
using DeviceMemory = DeviceObject<VkDeviceMemory, &vkFreeMemory>;
using ImageView = DeviceObject<VkImageView, &vkDestroyImageView>;
using Sampler = DeviceObject<VkSampler, &vkDestroySampler>;
using ShaderModule = DeviceObject<VkShaderModule, &vkDestroyShaderModule>;
using RenderPass = DeviceObject<VkRenderPass, &vkDestroyRenderPass>;
using Framebuffer = DeviceObject<VkFramebuffer, &vkDestroyFramebuffer>;
using PipelineLayout = DeviceObject<VkPipelineLayout, &vkDestroyPipelineLayout>;
using Pipeline = DeviceObject<VkPipeline, &vkDestroyPipeline>;
using DescriptorSetLayout = DeviceObject<VkDescriptorSetLayout, &vkDestroyDescriptorSetLayout>;
using DescriptorPool = DeviceObject<VkDescriptorPool, &vkDestroyDescriptorPool>;
using CommandPool = DeviceObject<VkCommandPool, &vkDestroyCommandPool>;
using Fence = DeviceObject<VkFence, &vkDestroyFence>;
using QueryPool = DeviceObject<VkQueryPool, &vkDestroyQueryPool>;

/// Owns a VkInstance.
class Instance {
 public:
  Instance() = default;
  explicit Instance(VkInstance h) : handle_(h) {}
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  Instance(Instance&& o) noexcept : handle_(std::exchange(o.handle_, VK_NULL_HANDLE)) {}
  Instance& operator=(Instance&& o) noexcept {
    if (this != &o) {
      Reset();
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~Instance() { Reset(); }
  void Reset() {
    if (handle_ != VK_NULL_HANDLE) vkDestroyInstance(handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  VkInstance get() const { return handle_; }

 private:
  VkInstance handle_ = VK_NULL_HANDLE;
};

/// Owns a VkDevice (waits for it to go idle before destroying it).
class Device {
 public:
  Device() = default;
  explicit Device(VkDevice h) : handle_(h) {}
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  Device(Device&& o) noexcept : handle_(std::exchange(o.handle_, VK_NULL_HANDLE)) {}
  Device& operator=(Device&& o) noexcept {
    if (this != &o) {
      Reset();
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~Device() { Reset(); }
  void Reset() {
    if (handle_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(handle_);
      vkDestroyDevice(handle_, nullptr);
    }
    handle_ = VK_NULL_HANDLE;
  }
  VkDevice get() const { return handle_; }

 private:
  VkDevice handle_ = VK_NULL_HANDLE;
};

/// Owns a VkDebugUtilsMessengerEXT (the destroy entry point is looked up at creation).
class DebugMessenger {
 public:
  DebugMessenger() = default;
  DebugMessenger(VkInstance instance, VkDebugUtilsMessengerEXT h,
                 PFN_vkDestroyDebugUtilsMessengerEXT destroy)
      : instance_(instance), handle_(h), destroy_(destroy) {}
  DebugMessenger(const DebugMessenger&) = delete;
  DebugMessenger& operator=(const DebugMessenger&) = delete;
  DebugMessenger(DebugMessenger&& o) noexcept
      : instance_(o.instance_),
        handle_(std::exchange(o.handle_, VK_NULL_HANDLE)),
        destroy_(o.destroy_) {}
  DebugMessenger& operator=(DebugMessenger&& o) noexcept {
    if (this != &o) {
      Reset();
      instance_ = o.instance_;
      handle_ = std::exchange(o.handle_, VK_NULL_HANDLE);
      destroy_ = o.destroy_;
    }
    return *this;
  }
  ~DebugMessenger() { Reset(); }
  void Reset() {
    if (handle_ != VK_NULL_HANDLE && destroy_ != nullptr) destroy_(instance_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT handle_ = VK_NULL_HANDLE;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_ = nullptr;
};

}  // namespace ps1x::vulkan
