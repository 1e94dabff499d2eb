// `ps1x check SCENE... [--precision P] [--report DIR] [--json]`
//
// The GPU-versus-reference cross-check (runtime/compare/cross_check.h): each scene is drawn on
// the Vulkan device with input capture, the reference interpreter runs on the captured inputs,
// and every pixel is compared, in every profile the scene lists unless --precision names one.
// A summary line per check goes to stdout (or, with --json, one JSON object); failures name the
// first mismatching pixel, both values and the reference trace on stderr.
// Exit codes: 0 every check passed, 1 a scene or its shader is invalid, 2 bad usage (including
// a scene file that cannot be read or a report that cannot be written), 3 a cross-check found
// mismatching pixels, 4 no usable Vulkan device.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/cli/commands.h"
#include "runtime/cli/device_option.h"
#include "runtime/compare/cross_check.h"
#include "runtime/compare/report.h"
#include "runtime/numeric/numeric_model.h"
#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"
#ifdef PS1X_HAVE_CHECK_VULKAN
#include "runtime/compare/vulkan_runner.h"
#endif

namespace ps1x::cli {
namespace {

using Json = nlohmann::ordered_json;

struct CheckOptions {
  std::vector<std::string> scenes;
  std::string precision;
  std::string report;
  std::string device;
  bool json = false;
};

compare::GpuRunner MakeRunner() {
#ifdef PS1X_HAVE_CHECK_VULKAN
  return compare::VulkanRunner();
#else
  return [](const compare::GpuRequest&, compare::GpuRun*, std::string* error) {
    *error = "this ps1x was built without the Vulkan runtime, so there is no GPU to check against";
    return compare::GpuStatus::kNoDevice;
  };
#endif
}

int CheckCommand(const CheckOptions& o) {
  // A --precision value must be valid for some version; it is resolved per scene below.
  if (!o.precision.empty()) {
    std::string error;
    if (!ResolveNumericModel(o.precision, 11, &error) &&
        !ResolveNumericModel(o.precision, 14, &error)) {
      std::fprintf(stderr, "ps1x: error: --precision: %s\n", error.c_str());
      return kExitUsage;
    }
  }
  const compare::GpuRunner runner = MakeRunner();
  std::vector<compare::CheckResult> results;
  Json scenes = Json::array();
  int rc = kExitOk;
  auto raise = [&rc](int code) {
    // Precedence: bad usage, then invalid input, then a failed check.
    auto rank = [](int c) {
      return c == kExitUsage ? 3 : c == kExitInvalidInput ? 2 : c == kExitCheckFailed ? 1 : 0;
    };
    if (rank(code) > rank(rc)) rc = code;
  };
  auto scene_error = [&](const std::string& scene, const std::string& precision,
                         const std::string& message) {
    Json j = {{"scene", scene}};
    if (!precision.empty()) j["precision"] = precision;
    j["error"] = message;
    scenes.push_back(std::move(j));
  };

  for (const std::string& path : o.scenes) {
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
      std::fclose(f);
    } else {
      std::fprintf(stderr, "ps1x: error: cannot read '%s'\n", path.c_str());
      scene_error(path, "", "cannot read the file");
      raise(kExitUsage);
      continue;
    }
    scene::LoadOptions load_options;
    load_options.read_image = &scene::ReadImage;
    scene::LoadResult loaded = scene::LoadScene(path, load_options);
    std::fputs(loaded.messages.c_str(), stderr);
    if (!loaded.scene) {
      scene_error(path, "", "the scene or its shader is invalid");
      raise(kExitInvalidInput);
      continue;
    }
    const scene::LoadedScene& ls = *loaded.scene;
    const int version = ls.program.version.code();
    std::vector<std::string> names;
    if (!o.precision.empty())
      names.push_back(o.precision);
    else
      names = scene::ScenePrecisions(ls.scene);
    for (const std::string& name : names) {
      std::string error;
      std::optional<NumericModel> model = ResolveNumericModel(name, version, &error);
      if (!model) {
        std::fprintf(stderr, "%s: error: precision '%s': %s\n", path.c_str(), name.c_str(),
                     error.c_str());
        scene_error(path, name, error);
        raise(o.precision.empty() ? kExitInvalidInput : kExitUsage);
        continue;
      }
      compare::CheckResult result;
      compare::GpuStatus status =
          compare::CrossCheck(ls, *model, runner, compare::CheckOptions{}, &result, &error);
      if (status == compare::GpuStatus::kNoDevice) {
        std::fprintf(stderr, "ps1x: error: %s\n", error.c_str());
        return kExitNoDevice;
      }
      if (status != compare::GpuStatus::kOk) {
        std::fprintf(stderr, "%s: %s: error: %s\n", path.c_str(), Describe(*model).c_str(),
                     error.c_str());
        scene_error(path, Describe(*model), error);
        raise(kExitInvalidInput);
        continue;
      }
      if (!result.passed()) {
        std::fputs(compare::FailureText(result).c_str(), stderr);
        raise(kExitCheckFailed);
      }
      if (!o.json) std::printf("%s\n", compare::SummaryLine(result).c_str());
      scenes.push_back(compare::CheckToJson(result));
      results.push_back(std::move(result));
    }
  }

  if (!o.json && !results.empty()) std::printf("device: %s\n", results.front().device.c_str());
  if (!o.report.empty()) {
    std::string error;
    if (!compare::WriteReport(o.report, results, &error)) {
      std::fprintf(stderr, "ps1x: error: %s\n", error.c_str());
      raise(kExitUsage);
    }
  }
  if (o.json) {
    size_t failed = 0;
    for (const compare::CheckResult& r : results) failed += r.passed() ? 0 : 1;
    Json top;
    top["device"] = results.empty() ? "" : results.front().device;
    top["device_info"] = DeviceJson();
    top["passed"] = rc == kExitOk;
    top["checks"] = results.size();
    top["failed"] = failed;
    top["scenes"] = std::move(scenes);
    std::printf("%s\n", top.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
  }
  return rc;
}

}  // namespace

Action AddCheckCommand(CLI::App& root) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = root.add_subcommand(
      "check", "draw scenes on the GPU and compare every pixel with the reference interpreter");
  sub->add_option("SCENE", o->scenes, "scene files (JSON)")->required();
  sub->add_option("--precision", o->precision,
                  "numeric profile: float, clamp, fixed8, fixed12, default or key=value,... "
                  "(default: every profile each scene lists)");
  sub->add_option("--report", o->report,
                  "write reference, GPU and diff images and an index.html into this folder");
  sub->add_flag("--json", o->json, "print one JSON object with every check");
  AddDeviceOption(sub, &o->device);
  return [o] {
    std::string error;
    if (!ApplyDeviceOption(o->device, &error)) {
      std::fprintf(stderr, "ps1x: error: %s\n", error.c_str());
      return int(kExitUsage);
    }
    return CheckCommand(*o);
  };
}

}  // namespace ps1x::cli
