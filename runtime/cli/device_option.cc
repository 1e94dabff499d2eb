#include "runtime/cli/device_option.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <mutex>

#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

struct ProcessDeviceState {
  std::mutex mutex;
  std::string selection;  ///< --device, else PS1X_DEVICE
  bool tried = false;
  DeviceResult created;
};

ProcessDeviceState& State() {
  static ProcessDeviceState state;
  return state;
}

}  // namespace

void AddDeviceOption(CLI::App* sub, std::string* selection) {
  sub->add_option("--device", *selection,
                  "Vulkan device: an index or part of a name, as 'ps1x devices' lists them "
                  "(default: $PS1X_DEVICE, else the first usable device)");
}

int ApplyDeviceOptionOrFail(const std::string& selection) {
  if (!selection.empty()) {
    if (std::string error = DeviceSelectionError(selection); !error.empty())
      return Fail(kExitUsage, "--device: " + error);
  }
  std::lock_guard<std::mutex> lock(State().mutex);
  State().selection = selection;
  return kExitOk;
}

Device* ProcessDevice(RunStatus* status, std::string* error) {
  ProcessDeviceState& state = State();
  std::lock_guard<std::mutex> lock(state.mutex);
  if (!state.tried) {
    state.tried = true;
    DeviceOptions options;
    options.selection = state.selection;
    if (options.selection.empty())
      if (const char* env = std::getenv("PS1X_DEVICE"); env != nullptr) options.selection = env;
    // A malformed PS1X_DEVICE leaves the process without a device, as an unknown name does.
    if (std::string bad = options.selection.empty() ? "" : DeviceSelectionError(options.selection);
        !bad.empty()) {
      state.created.status = RunStatus::kNoDevice;
      state.created.error = bad;
    } else {
      state.created = CreateDevice(options);
    }
  }
  if (!state.created.device) {
    *status = state.created.status;
    *error = state.created.error;
    return nullptr;
  }
  return state.created.device.get();
}

namespace {

// The device if the process has created it.
const Device* CreatedDevice() {
  std::lock_guard<std::mutex> lock(State().mutex);
  return State().created.device.get();
}

}  // namespace

nlohmann::ordered_json DeviceJson() {
  const Device* device = CreatedDevice();
  if (device == nullptr) return nullptr;
  const DeviceListing d = DescribeDevice(*device).listing;
  nlohmann::ordered_json j;
  j["index"] = d.index;
  j["name"] = d.name;
  j["vendor"] = d.vendor;
  j["driver"] = d.driver;
  j["driver_version"] = d.driver_version_text;
  j["driver_info"] = d.driver_info;
  j["api_version"] = d.api_version_text;
  return j;
}

std::string DeviceText() {
  const Device* device = CreatedDevice();
  return device == nullptr ? "" : DescribeDevice(*device).summary;
}

}  // namespace ps1x::cli
