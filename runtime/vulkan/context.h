// The headless Vulkan context: instance, physical device, logical device and one graphics
// queue. No window-system extensions are requested. Optionally the Khronos validation layer is
// enabled and every validation message is counted (tests fail on any error).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "runtime/vulkan/handle.h"
#include "runtime/vulkan/result.h"

namespace ps1x::vulkan {

struct ContextOptions {
  /// Enables VK_LAYER_KHRONOS_validation and a debug-utils messenger when the layer is
  /// installed; when it is not, the context is created without it (see validation_enabled()).
  bool validation = false;
  /// Index into the list of physical devices that have a graphics queue (the order of
  /// ListDevices, which `ps1x devices` prints); nullopt = the first.
  std::optional<uint32_t> device_index;
  /// Picks the usable device whose name contains this text (case-insensitive) instead; an
  /// ambiguous or unknown name is ErrorKind::kNoDevice with a message listing the devices.
  std::string device_name;
};

/// One physical device as the loader reports it, whether ps1x can use it or not.
struct DeviceListing {
  uint32_t index = 0;  ///< ContextOptions::device_index of a usable device, else its position
  std::string name;
  uint32_t vendor_id = 0;
  std::string vendor;               ///< "NVIDIA", "AMD", "Intel", "Mesa", ... or the id in hex
  std::string type;                 ///< "discrete", "integrated", "virtual", "cpu", "other"
  std::string driver_name;          ///< VkPhysicalDeviceDriverProperties, or "" before Vulkan 1.2
  std::string driver_info;          ///< the driver's version text, or ""
  uint32_t driver_version = 0;      ///< VkPhysicalDeviceProperties::driverVersion (raw)
  std::string driver_version_text;  ///< decoded by the vendor's scheme ("24.2.8", "550.54.14.0")
  uint32_t api_version = 0;
  std::string api_version_text;  ///< "1.3.289"
  bool usable = false;
  std::string unusable_reason;  ///< why not, when !usable
};

/// The devices of a fresh instance, usable ones first numbered 0, 1, ... (their
/// ContextOptions::device_index), then the others. kNoDevice when there is no driver at all.
Result<std::vector<DeviceListing>> ListDevices();

/// "NAME; driver DRIVER DRIVER_INFO; Vulkan 1.3.289", the device named in every report.
std::string DescribeDevice(const DeviceListing& d);

/// What the chosen device is and what the runtime may use on it.
struct DeviceInfo {
  std::string name;         ///< VkPhysicalDeviceProperties::deviceName
  std::string driver_name;  ///< VkPhysicalDeviceDriverProperties (Vulkan 1.2), or ""
  std::string driver_info;  ///< driver version text, or ""
  uint32_t api_version = 0;
  uint32_t driver_version = 0;  ///< VkPhysicalDeviceProperties::driverVersion (raw)
  uint32_t vendor_id = 0;
  uint32_t index = 0;  ///< ContextOptions::device_index of this device
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  VkPhysicalDeviceLimits limits{};
  bool timestamps = false;            ///< graphics-queue timestamps usable
  bool custom_border_color = false;   ///< VK_EXT_custom_border_color enabled
  bool mirror_clamp_to_edge = false;  ///< samplerMirrorClampToEdge enabled
  bool fragment_stores = false;       ///< fragmentStoresAndAtomics enabled
};

/// Validation messages collected by the debug-utils messenger.
struct ValidationLog {
  std::mutex mutex;
  uint32_t errors = 0;
  uint32_t warnings = 0;
  std::vector<std::string> messages;  ///< errors and warnings, in arrival order
};

class Context {
 public:
  /// Creates an instance and a device. A missing loader or driver, or no device with a
  /// graphics queue, gives ErrorKind::kNoDevice.
  static Result<std::unique_ptr<Context>> Create(const ContextOptions& options = {});

  /// Wraps a device the caller owns (it must outlive the Context). No optional feature is
  /// assumed (border colours fall back to the standard ones). Nothing is destroyed by the
  /// Context, and no validation messages are counted.
  static std::unique_ptr<Context> Wrap(VkInstance instance, VkPhysicalDevice physical,
                                       VkDevice device, uint32_t queue_family, VkQueue queue);

  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context();

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const DeviceInfo& info() const { return info_; }

  bool validation_enabled() const { return validation_enabled_; }
  uint32_t validation_errors() const;
  uint32_t validation_warnings() const;
  std::vector<std::string> validation_messages() const;

  /// A memory type index with all of `required` among `type_bits`, or nullopt.
  std::optional<uint32_t> FindMemoryType(uint32_t type_bits, VkMemoryPropertyFlags required) const;
  /// Whether `format` with optimal tiling has all of `features`.
  bool FormatSupports(VkFormat format, VkFormatFeatureFlags features) const;

 private:
  Context() = default;
  void QueryInfo(bool custom_border_color, bool mirror_clamp);

  // Declaration order is destruction order in reverse: the messenger and the device go
  // before the instance.
  Instance owned_instance_;
  DebugMessenger messenger_;
  Device owned_device_;
  std::unique_ptr<ValidationLog> log_ = std::make_unique<ValidationLog>();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  bool validation_enabled_ = false;
  DeviceInfo info_;
  VkPhysicalDeviceMemoryProperties memory_{};
};

/// The DeviceListing of a created context's device (its name, vendor, driver and versions).
DeviceListing ListingOf(const DeviceInfo& info);

/// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc.
const char* ResultName(VkResult r);

/// An ErrorKind::kVulkan error for a failed call: "<what> failed: <VkResult>".
Error VulkanError(const char* what, VkResult r);

}  // namespace ps1x::vulkan
