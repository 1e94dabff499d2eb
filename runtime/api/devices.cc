// ListDevices() and DeviceSelectionError(): the Vulkan devices a caller can choose from, and
// the check of a DeviceOptions::selection that comes before any device is created.
#include <string>
#include <string_view>
#include <vector>

#include "ps1x/ps1x.h"
#include "runtime/api/internal.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x {

namespace api {

DeviceListing ToPublic(const vulkan::DeviceListing& d) {
  DeviceListing l;
  l.index = d.index;
  l.name = d.name;
  l.vendor_id = d.vendor_id;
  l.vendor = d.vendor;
  l.type = d.type;
  l.driver = d.driver_name;
  l.driver_info = d.driver_info;
  l.driver_version = d.driver_version;
  l.driver_version_text = d.driver_version_text;
  l.api_version = d.api_version;
  l.api_version_text = d.api_version_text;
  l.usable = d.usable;
  l.unusable_reason = d.unusable_reason;
  return l;
}

}  // namespace api

DeviceList ListDevices() noexcept {
  return api::Guard([] { return std::string("listing the Vulkan devices"); },
                    [] {
                      DeviceList list;
                      auto listed = vulkan::ListDevices();
                      if (!listed) {
                        list.status = api::RunStatusOf(listed.error().kind);
                        list.error = listed.error().message;
                        return list;
                      }
                      for (const vulkan::DeviceListing& d : *listed)
                        list.devices.push_back(api::ToPublic(d));
                      return list;
                    },
                    [](api::Failure f) {
                      DeviceList list;
                      list.status =
                          f.out_of_memory ? RunStatus::kInvalidInput : RunStatus::kDeviceError;
                      list.error = std::move(f.sentence);
                      return list;
                    },
                    [] {
                      DeviceList list;
                      list.status = RunStatus::kInvalidInput;
                      return list;
                    });
}

std::string DeviceSelectionError(std::string_view selection) noexcept {
  return api::Guard([] { return std::string("checking the device selection"); },
                    [&] {
                      vulkan::ContextOptions options;
                      Status parsed =
                          vulkan::ParseDeviceSelection(std::string(selection), &options);
                      return parsed ? std::string() : parsed.error().message;
                    },
                    [](api::Failure f) { return std::move(f.sentence); },
                    [] { return std::string("out of memory"); });
}

}  // namespace ps1x
