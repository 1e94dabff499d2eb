// `ps1x devices [--json]`: the Vulkan devices the loader reports, with the index and name that
// `--device` and PS1X_DEVICE accept. Exit codes: 0 at least one usable device, 4 none (or no
// Vulkan driver at all).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "ps1x/ps1x.h"
#include "runtime/cli/commands.h"

namespace ps1x::cli {
namespace {

struct DevicesOptions {
  bool json = false;
};

int DevicesCommand(const DevicesOptions& o) {
  const DeviceList listed = ListDevices();
  if (listed.status != RunStatus::kOk) {
    if (o.json) {
      nlohmann::ordered_json top;
      top["devices"] = nlohmann::ordered_json::array();
      top["usable"] = 0;
      top["error"] = listed.error;
      std::printf("%s\n", top.dump().c_str());
    }
    std::fprintf(stderr, "ps1x: error: %s\n", listed.error.c_str());
    return kExitNoDevice;
  }
  size_t usable = 0;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const DeviceListing& d : listed.devices) {
    usable += d.usable ? 1 : 0;
    if (o.json) {
      nlohmann::ordered_json j;
      j["index"] = d.index;
      j["name"] = d.name;
      j["vendor"] = d.vendor;
      j["vendor_id"] = d.vendor_id;
      j["type"] = d.type;
      j["driver"] = d.driver;
      j["driver_version"] = d.driver_version_text;
      j["driver_version_raw"] = d.driver_version;
      j["driver_info"] = d.driver_info;
      j["api_version"] = d.api_version_text;
      j["usable"] = d.usable;
      if (!d.usable) j["unusable_reason"] = d.unusable_reason;
      all.push_back(std::move(j));
    } else {
      std::printf("%u: %s\n   vendor %s (0x%04X), %s, driver %s %s%s%s, Vulkan %s, %s\n", d.index,
                  d.name.c_str(), d.vendor.c_str(), d.vendor_id, d.type.c_str(),
                  d.driver.empty() ? "(unnamed)" : d.driver.c_str(), d.driver_version_text.c_str(),
                  d.driver_info.empty() ? "" : " / ", d.driver_info.c_str(),
                  d.api_version_text.c_str(),
                  d.usable ? "usable" : ("not usable: " + d.unusable_reason).c_str());
    }
  }
  if (o.json) {
    nlohmann::ordered_json top;
    top["devices"] = std::move(all);
    top["usable"] = usable;
    std::printf("%s\n",
                top.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
  } else if (listed.devices.empty()) {
    std::printf("no Vulkan devices\n");
  }
  if (usable == 0) {
    std::fprintf(stderr, "ps1x: error: no usable Vulkan device\n");
    return kExitNoDevice;
  }
  return kExitOk;
}

}  // namespace

Action AddDevicesCommand(CLI::App& root) {
  auto o = std::make_shared<DevicesOptions>();
  CLI::App* sub = root.add_subcommand(
      "devices", "list the Vulkan devices (the index or name --device and PS1X_DEVICE take)");
  sub->add_flag("--json", o->json, "print one JSON object with every device");
  return [o] { return DevicesCommand(*o); };
}

}  // namespace ps1x::cli
