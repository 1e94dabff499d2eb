#include "runtime/vulkan/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace ps1x::vulkan {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL OnValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  std::lock_guard<std::mutex> lock(log->mutex);
  const char* text = data != nullptr && data->pMessage != nullptr ? data->pMessage : "";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++log->errors;
    log->messages.push_back(std::string("error: ") + text);
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    ++log->warnings;
    log->messages.push_back(std::string("warning: ") + text);
  }
  return VK_FALSE;  // never abort the call
}

bool HasLayer(const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(n);
  if (vkEnumerateInstanceLayerProperties(&n, layers.data()) != VK_SUCCESS) return false;
  return std::any_of(layers.begin(), layers.begin() + n, [&](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, name) == 0;
  });
}

bool HasInstanceExtension(const char* layer, const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceExtensionProperties(layer, &n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> exts(n);
  if (vkEnumerateInstanceExtensionProperties(layer, &n, exts.data()) != VK_SUCCESS) return false;
  return std::any_of(exts.begin(), exts.begin() + n, [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

bool HasDeviceExtension(VkPhysicalDevice pd, const char* name) {
  uint32_t n = 0;
  if (vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> exts(n);
  if (vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data()) != VK_SUCCESS)
    return false;
  return std::any_of(exts.begin(), exts.begin() + n, [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

std::optional<uint32_t> GraphicsQueueFamily(VkPhysicalDevice pd) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  for (uint32_t i = 0; i < n; ++i)
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && families[i].queueCount > 0) return i;
  return std::nullopt;
}

std::string Lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string VendorName(uint32_t id) {
  switch (id) {
    case 0x1002:
      return "AMD";
    case 0x1010:
      return "Imagination";
    case 0x106B:
      return "Apple";
    case 0x10DE:
      return "NVIDIA";
    case 0x13B5:
      return "ARM";
    case 0x14E4:
      return "Broadcom";
    case 0x1AE0:
      return "Google";
    case 0x5143:
      return "Qualcomm";
    case 0x8086:
      return "Intel";
    case 0x10005:
      return "Mesa";
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%04X", id);
      return buf;
    }
  }
}

std::string TypeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    default:
      return "other";
  }
}

std::string ApiVersionText(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
         "." + std::to_string(VK_API_VERSION_PATCH(v));
}

// driverVersion is vendor-defined: NVIDIA packs 10.8.8.6 bits, everyone else (Mesa, AMD's
// open drivers, ...) uses the VK_MAKE_API_VERSION layout.
std::string DriverVersionText(uint32_t vendor, uint32_t v) {
  if (vendor == 0x10DE)
    return std::to_string(v >> 22) + "." + std::to_string((v >> 14) & 0xFF) + "." +
           std::to_string((v >> 6) & 0xFF) + "." + std::to_string(v & 0x3F);
  return std::to_string(v >> 22) + "." + std::to_string((v >> 12) & 0x3FF) + "." +
         std::to_string(v & 0xFFF);
}

// An instance with no layers and no extensions, for enumeration.
Result<Instance> CreateInstance(uint32_t api, const void* next,
                                const std::vector<const char*>& layers,
                                const std::vector<const char*>& extensions) {
  auto app = Info<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
  app.pApplicationName = "ps1x";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "ps1x";
  app.apiVersion = api;
  auto ici = Info<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
  ici.pNext = next;
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = static_cast<uint32_t>(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VkResult r = vkCreateInstance(&ici, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    return Error{ErrorKind::kNoDevice, std::string("no Vulkan driver is available (") +
                                           ResultName(r) + "); install Mesa lavapipe"};
  if (r != VK_SUCCESS) return VulkanError("vkCreateInstance", r);
  return Instance(instance);
}

uint32_t InstanceApi() {
  uint32_t loader_version = VK_API_VERSION_1_0;
  if (vkEnumerateInstanceVersion(&loader_version) != VK_SUCCESS)
    loader_version = VK_API_VERSION_1_0;
  return std::min<uint32_t>(loader_version, VK_API_VERSION_1_3);
}

Result<std::vector<VkPhysicalDevice>> PhysicalDevices(VkInstance instance) {
  uint32_t count = 0;
  VkResult r = vkEnumeratePhysicalDevices(instance, &count, nullptr);
  if (r != VK_SUCCESS && r != VK_INCOMPLETE) return VulkanError("vkEnumeratePhysicalDevices", r);
  std::vector<VkPhysicalDevice> all(count);
  if (count > 0) {
    r = vkEnumeratePhysicalDevices(instance, &count, all.data());
    if (r != VK_SUCCESS && r != VK_INCOMPLETE) return VulkanError("vkEnumeratePhysicalDevices", r);
  }
  all.resize(count);
  return all;
}

DeviceListing Describe(VkPhysicalDevice pd, uint32_t instance_api) {
  DeviceListing d;
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(pd, &props);
  d.name = props.deviceName;
  d.vendor_id = props.vendorID;
  d.vendor = VendorName(props.vendorID);
  d.type = TypeName(props.deviceType);
  d.driver_version = props.driverVersion;
  d.driver_version_text = DriverVersionText(props.vendorID, props.driverVersion);
  d.api_version = props.apiVersion;
  d.api_version_text = ApiVersionText(props.apiVersion);
  if (props.apiVersion >= VK_API_VERSION_1_2 && instance_api >= VK_API_VERSION_1_2) {
    auto driver =
        Info<VkPhysicalDeviceDriverProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
    auto props2 = Info<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
    props2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(pd, &props2);
    d.driver_name = driver.driverName;
    d.driver_info = driver.driverInfo;
  }
  return d;
}

}  // namespace

DeviceListing ListingOf(const DeviceInfo& info) {
  DeviceListing d;
  d.index = info.index;
  d.name = info.name;
  d.vendor_id = info.vendor_id;
  d.vendor = VendorName(info.vendor_id);
  d.type = TypeName(info.type);
  d.driver_name = info.driver_name;
  d.driver_info = info.driver_info;
  d.driver_version = info.driver_version;
  d.driver_version_text = DriverVersionText(info.vendor_id, info.driver_version);
  d.api_version = info.api_version;
  d.api_version_text = ApiVersionText(info.api_version);
  d.usable = true;
  return d;
}

std::string DescribeDevice(const DeviceListing& d) {
  std::string driver = d.driver_name.empty() ? d.vendor : d.driver_name;
  driver += " " + (d.driver_info.empty() ? d.driver_version_text : d.driver_info);
  return d.name + "; driver " + driver + "; Vulkan " + d.api_version_text;
}

Result<std::vector<DeviceListing>> ListDevices() {
  const uint32_t api = InstanceApi();
  auto instance = CreateInstance(api, nullptr, {}, {});
  if (!instance) return instance.error();
  auto all = PhysicalDevices(instance->get());
  if (!all) return all.error();
  std::vector<DeviceListing> usable, other;
  for (VkPhysicalDevice pd : *all) {
    DeviceListing d = Describe(pd, api);
    d.usable = GraphicsQueueFamily(pd).has_value();
    if (!d.usable) d.unusable_reason = "no graphics queue";
    (d.usable ? usable : other).push_back(std::move(d));
  }
  for (size_t i = 0; i < usable.size(); ++i) usable[i].index = uint32_t(i);
  for (size_t i = 0; i < other.size(); ++i) other[i].index = uint32_t(usable.size() + i);
  usable.insert(usable.end(), other.begin(), other.end());
  return usable;
}

const char* ResultName(VkResult r) {
  switch (r) {
#define PS1X_VK_RESULT(name) \
  case name:                 \
    return #name;
    PS1X_VK_RESULT(VK_SUCCESS)
    PS1X_VK_RESULT(VK_NOT_READY)
    PS1X_VK_RESULT(VK_TIMEOUT)
    PS1X_VK_RESULT(VK_INCOMPLETE)
    PS1X_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    PS1X_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    PS1X_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    PS1X_VK_RESULT(VK_ERROR_DEVICE_LOST)
    PS1X_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    PS1X_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    PS1X_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    PS1X_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    PS1X_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    PS1X_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    PS1X_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    PS1X_VK_RESULT(VK_ERROR_FRAGMENTED_POOL)
    PS1X_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    PS1X_VK_RESULT(VK_ERROR_UNKNOWN)
#undef PS1X_VK_RESULT
    default:
      return "VkResult error";
  }
}

Error VulkanError(const char* what, VkResult r) {
  return Error{ErrorKind::kVulkan, std::string(what) + " failed: " + ResultName(r)};
}

Result<std::unique_ptr<Context>> Context::Create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());
  const uint32_t api = InstanceApi();

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  auto messenger_info = Info<VkDebugUtilsMessengerCreateInfoEXT>(
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT);
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  messenger_info.messageType =
      VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  messenger_info.pfnUserCallback = &OnValidationMessage;
  messenger_info.pUserData = ctx->log_.get();
  if (options.validation && HasLayer(kValidationLayer) &&
      (HasInstanceExtension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
       HasInstanceExtension(kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    ctx->validation_enabled_ = true;
  }

  // Messages from vkCreateInstance/vkDestroyInstance themselves are caught too.
  auto created =
      CreateInstance(api, ctx->validation_enabled_ ? &messenger_info : nullptr, layers, extensions);
  if (!created) return created.error();
  ctx->owned_instance_ = std::move(*created);
  VkInstance instance = ctx->owned_instance_.get();
  ctx->instance_ = instance;
  VkResult r = VK_SUCCESS;

  if (ctx->validation_enabled_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    if (create == nullptr || destroy == nullptr ||
        create(instance, &messenger_info, nullptr, &messenger) != VK_SUCCESS)
      return Error{ErrorKind::kVulkan, "cannot create the validation debug messenger"};
    ctx->messenger_ = DebugMessenger(instance, messenger, destroy);
  }

  auto all = PhysicalDevices(instance);
  if (!all) return all.error();
  std::vector<std::pair<VkPhysicalDevice, uint32_t>> usable;
  for (VkPhysicalDevice pd : *all)
    if (auto family = GraphicsQueueFamily(pd)) usable.emplace_back(pd, *family);
  if (usable.empty())
    return Error{ErrorKind::kNoDevice,
                 "no Vulkan device with a graphics queue was found; install Mesa lavapipe or "
                 "set VK_DRIVER_FILES"};
  uint32_t index = options.device_index.value_or(0);
  if (!options.device_name.empty()) {
    const std::string want = Lower(options.device_name);
    std::vector<uint32_t> hits;
    std::string names;
    for (uint32_t i = 0; i < usable.size(); ++i) {
      const std::string name = Describe(usable[i].first, api).name;
      names += (names.empty() ? "" : ", ") + std::to_string(i) + ": " + name;
      if (Lower(name).find(want) != std::string::npos) hits.push_back(i);
    }
    if (hits.size() != 1)
      return Error{ErrorKind::kNoDevice, std::string(hits.empty() ? "no" : "more than one") +
                                             " Vulkan device matches '" + options.device_name +
                                             "'; give a longer name or an index (" + names + ")"};
    index = hits[0];
  }
  if (index >= usable.size())
    return Error{ErrorKind::kNoDevice, "Vulkan device index " + std::to_string(index) +
                                           " is out of range (" + std::to_string(usable.size()) +
                                           " usable devices; 'ps1x devices' lists them)"};
  ctx->info_.index = index;
  ctx->physical_ = usable[index].first;
  ctx->queue_family_ = usable[index].second;

  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(ctx->physical_, &props);
  const bool core12 = props.apiVersion >= VK_API_VERSION_1_2 && api >= VK_API_VERSION_1_2;

  // Optional features: custom border colours (D3D's arbitrary D3DSAMP_BORDERCOLOR) and
  // mirror-clamp-to-edge (D3DTADDRESS_MIRRORONCE).
  auto border = Info<VkPhysicalDeviceCustomBorderColorFeaturesEXT>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT);
  auto v12 =
      Info<VkPhysicalDeviceVulkan12Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
  const bool has_border_ext =
      api >= VK_API_VERSION_1_1 &&
      HasDeviceExtension(ctx->physical_, VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
  auto features2 = Info<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
  void** tail = &features2.pNext;
  if (has_border_ext) {
    *tail = &border;
    tail = &border.pNext;
  }
  if (core12) {
    *tail = &v12;
    tail = &v12.pNext;
  }
  if (api >= VK_API_VERSION_1_1) vkGetPhysicalDeviceFeatures2(ctx->physical_, &features2);
  const bool use_border =
      has_border_ext && border.customBorderColors && border.customBorderColorWithoutFormat;
  const bool use_mirror = core12 && v12.samplerMirrorClampToEdge;

  auto enable_border = Info<VkPhysicalDeviceCustomBorderColorFeaturesEXT>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_CUSTOM_BORDER_COLOR_FEATURES_EXT);
  enable_border.customBorderColors = VK_TRUE;
  enable_border.customBorderColorWithoutFormat = VK_TRUE;
  auto enable_v12 =
      Info<VkPhysicalDeviceVulkan12Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
  enable_v12.samplerMirrorClampToEdge = VK_TRUE;
  const void* next = nullptr;
  if (use_mirror) {
    enable_v12.pNext = const_cast<void*>(next);
    next = &enable_v12;
  }
  if (use_border) {
    enable_border.pNext = const_cast<void*>(next);
    next = &enable_border;
  }
  std::vector<const char*> device_extensions;
  if (use_border) device_extensions.push_back(VK_EXT_CUSTOM_BORDER_COLOR_EXTENSION_NAME);
  // Fragment-shader stores to storage buffers (the trace buffer of a traced variant).
  VkPhysicalDeviceFeatures core_features{};
  vkGetPhysicalDeviceFeatures(ctx->physical_, &core_features);
  VkPhysicalDeviceFeatures enable_core{};
  enable_core.fragmentStoresAndAtomics = core_features.fragmentStoresAndAtomics;

  const float priority = 1.0f;
  auto qci = Info<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  qci.queueFamilyIndex = ctx->queue_family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  auto dci = Info<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
  dci.pNext = next;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = static_cast<uint32_t>(device_extensions.size());
  dci.ppEnabledExtensionNames = device_extensions.data();
  dci.pEnabledFeatures = &enable_core;
  VkDevice device = VK_NULL_HANDLE;
  r = vkCreateDevice(ctx->physical_, &dci, nullptr, &device);
  if (r != VK_SUCCESS) return VulkanError("vkCreateDevice", r);
  ctx->owned_device_ = Device(device);
  ctx->device_ = device;
  vkGetDeviceQueue(device, ctx->queue_family_, 0, &ctx->queue_);
  ctx->QueryInfo(use_border, use_mirror);
  ctx->info_.fragment_stores = enable_core.fragmentStoresAndAtomics == VK_TRUE;
  return ctx;
}

std::unique_ptr<Context> Context::Wrap(VkInstance instance, VkPhysicalDevice physical,
                                       VkDevice device, uint32_t queue_family, VkQueue queue) {
  std::unique_ptr<Context> ctx(new Context());
  ctx->instance_ = instance;
  ctx->physical_ = physical;
  ctx->device_ = device;
  ctx->queue_family_ = queue_family;
  ctx->queue_ = queue;
  ctx->QueryInfo(false, false);
  return ctx;
}

Context::~Context() = default;

void Context::QueryInfo(bool custom_border_color, bool mirror_clamp) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical_, &props);
  info_.name = props.deviceName;
  info_.api_version = props.apiVersion;
  info_.driver_version = props.driverVersion;
  info_.vendor_id = props.vendorID;
  info_.type = props.deviceType;
  info_.limits = props.limits;
  info_.custom_border_color = custom_border_color;
  info_.mirror_clamp_to_edge = mirror_clamp;
  if (props.apiVersion >= VK_API_VERSION_1_2) {
    auto driver =
        Info<VkPhysicalDeviceDriverProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
    auto props2 = Info<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
    props2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(physical_, &props2);
    info_.driver_name = driver.driverName;
    info_.driver_info = driver.driverInfo;
  }
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, families.data());
  info_.timestamps = queue_family_ < n && families[queue_family_].timestampValidBits > 0 &&
                     props.limits.timestampPeriod > 0;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
}

uint32_t Context::validation_errors() const {
  std::lock_guard<std::mutex> lock(log_->mutex);
  return log_->errors;
}

uint32_t Context::validation_warnings() const {
  std::lock_guard<std::mutex> lock(log_->mutex);
  return log_->warnings;
}

std::vector<std::string> Context::validation_messages() const {
  std::lock_guard<std::mutex> lock(log_->mutex);
  return log_->messages;
}

std::optional<uint32_t> Context::FindMemoryType(uint32_t type_bits,
                                                VkMemoryPropertyFlags required) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & required) == required)
      return i;
  return std::nullopt;
}

bool Context::FormatSupports(VkFormat format, VkFormatFeatureFlags features) const {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(physical_, format, &p);
  return (p.optimalTilingFeatures & features) == features;
}

}  // namespace ps1x::vulkan
