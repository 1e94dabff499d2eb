// `--device INDEX|NAME` of the commands that draw on Vulkan (run, check, fuzz, trade), the
// process's one device (created on its first draw), and the device fields of their JSON
// output. The PS1X_DEVICE environment variable is the default selection.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "ps1x/ps1x.h"

namespace CLI {
class App;
}

namespace ps1x::cli {

/// Adds `--device` to `sub`, stored in `*selection`.
void AddDeviceOption(CLI::App* sub, std::string* selection);

/// Makes `selection` (or PS1X_DEVICE when it is empty) the device of this process's draws:
/// returns kExitOk, or prints "ps1x: error: --device: ..." for a selection that cannot name a
/// device and returns kExitUsage.
int ApplyDeviceOptionOrFail(const std::string& selection);

/// The process's device, created on the first call from any thread. When it cannot be
/// created, null with `status` (kNoDevice, ...) and `error` set; a failure is remembered.
Device* ProcessDevice(RunStatus* status, std::string* error);

/// {"index", "name", "vendor", "driver", "driver_version", "driver_info", "api_version"} of the
/// device the process drew on, or null when none was created.
nlohmann::ordered_json DeviceJson();

/// "NAME; driver DRIVER VERSION; Vulkan X.Y.Z" of the device the process drew on, or "".
std::string DeviceText();

}  // namespace ps1x::cli
