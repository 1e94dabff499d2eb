#include "runtime/cli/device_option.h"

#include <CLI/CLI.hpp>

#include "runtime/cli/output.h"

#include "runtime/vulkan/context.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x::cli {

void AddDeviceOption(CLI::App* sub, std::string* selection) {
  sub->add_option("--device", *selection,
                  "Vulkan device: an index or part of a name, as 'ps1x devices' lists them "
                  "(default: $PS1X_DEVICE, else the first usable device)");
}

Status ApplyDeviceOption(const std::string& selection) {
  if (!selection.empty()) {
    vulkan::ContextOptions options;
    if (Status parsed = vulkan::ParseDeviceSelection(selection, &options); !parsed)
      return Error{parsed.error().kind, "--device: " + parsed.error().message};
  }
  vulkan::SelectProcessDevice(selection);
  return {};
}

int ApplyDeviceOptionOrFail(const std::string& selection) {
  if (Status applied = ApplyDeviceOption(selection); !applied)
    return Fail(kExitUsage, applied.error().message);
  return kExitOk;
}

nlohmann::ordered_json DeviceJson() {
  const vulkan::Context* context = vulkan::ProcessContextIfCreated();
  if (context == nullptr) return nullptr;
  const vulkan::DeviceListing d = vulkan::ListingOf(context->info());
  nlohmann::ordered_json j;
  j["index"] = d.index;
  j["name"] = d.name;
  j["vendor"] = d.vendor;
  j["driver"] = d.driver_name;
  j["driver_version"] = d.driver_version_text;
  j["driver_info"] = d.driver_info;
  j["api_version"] = d.api_version_text;
  return j;
}

std::string DeviceText() {
  const vulkan::Context* context = vulkan::ProcessContextIfCreated();
  if (context == nullptr) return "";
  return vulkan::DescribeDevice(vulkan::ListingOf(context->info()));
}

}  // namespace ps1x::cli
