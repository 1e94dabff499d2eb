// CheckScene(): the GPU-versus-reference cross-check of a scene on a device ps1x creates or
// the caller's, and the report of a set of checks (WriteCheckReport).
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x.h"
#include "runtime/api/internal.h"
#include "runtime/api/scene_handle.h"
#include "runtime/compare/cross_check.h"
#include "runtime/compare/report.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x {
namespace {

std::vector<CheckResult> CheckLoaded(const Scene& s, const CheckOptions& options, Device* device) {
  std::vector<CheckResult> results;
  auto fail = [&](RunStatus status, std::string precision, std::string error) {
    CheckResult c;
    c.status = status;
    c.scene = s.path;
    c.precision = std::move(precision);
    c.error = std::move(error);
    c.diagnostics = s.diagnostics;
    results.push_back(std::move(c));
  };
  const scene::LoadedScene& ls = s.loaded;
  DeviceResult owned;
  if (!device) {
    owned = CreateDevice();
    if (!owned.device) {
      fail(owned.status, "", owned.error);
      return results;
    }
    device = owned.device.get();
  }
  if (!device->context) {
    fail(RunStatus::kNoDevice, "", "the device has been destroyed");
    return results;
  }
  // The draws hold the device; the reference interpreter and the comparison do not, so checks
  // on one device from several threads overlap everything but the draws.
  const compare::GpuRunner draw = compare::VulkanRunner(device->context.get());
  const compare::GpuRunner runner = [&](const compare::GpuRequest& request) {
    std::lock_guard<std::mutex> lock(device->mutex);
    return draw(request);
  };
  std::vector<std::string> names =
      options.precisions.empty() ? scene::ScenePrecisions(ls.scene) : options.precisions;
  for (const std::string& name : names) {
    Result<NumericModel> model = ResolveNumericModel(name, ls.program.version.code());
    if (!model) {
      fail(RunStatus::kInvalidInput, name,
           "invalid precision '" + name + "': " + model.error().message);
      continue;
    }
    auto details = std::make_shared<CheckDetails>();
    compare::CheckResult& r = details->result;
    Status checked = compare::CrossCheck(ls, *model, runner, compare::CheckOptions{}, &r);
    if (!checked) {
      fail(checked.error().kind == ErrorKind::kNoDevice ? RunStatus::kNoDevice
                                                        : RunStatus::kInvalidInput,
           Describe(*model), checked.error().message);
      continue;
    }
    CheckResult c;
    c.status = r.passed() ? RunStatus::kOk : RunStatus::kFailed;
    c.diagnostics = s.diagnostics;
    c.scene = r.scene;
    c.precision = r.precision;
    c.device = r.device;
    c.width = r.width;
    c.height = r.height;
    c.pixels = r.diff.pixels;
    c.mismatched = r.diff.mismatched;
    c.arithmetic = r.arithmetic;
    c.filtering = r.filtering;
    c.max_abs_diff_8bit = r.diff.max_abs_diff_8bit;
    c.tolerance_8bit = r.tolerance_8bit;
    c.summary = compare::SummaryLine(r);
    c.json = compare::CheckToJson(r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    if (!r.passed()) c.error = compare::FailureText(r);
    c.details = std::move(details);
    results.push_back(std::move(c));
  }
  return results;
}

// Runs a check call through api::Guard: one failed result carries the sentence; when even
// that cannot be built, none.
template <typename Body>
std::vector<CheckResult> GuardCheck(const std::string& path, Body&& body) noexcept {
  return api::Guard([&] { return "checking the scene '" + path + "'"; }, body,
                    [&](api::Failure f) {
                      std::vector<CheckResult> results(1);
                      results[0].status =
                          f.out_of_memory ? RunStatus::kInvalidInput : RunStatus::kDeviceError;
                      results[0].scene = path;
                      results[0].error = std::move(f.sentence);
                      return results;
                    },
                    [] { return std::vector<CheckResult>(); });
}

}  // namespace

std::vector<CheckResult> CheckScene(const Scene& scene, const CheckOptions& options,
                                    Device* device) noexcept {
  return GuardCheck(scene.path, [&] { return CheckLoaded(scene, options, device); });
}

std::vector<CheckResult> CheckScene(const std::string& path, const CheckOptions& options,
                                    Device* device) noexcept {
  return GuardCheck(path, [&] {
    SceneLoad load = LoadScene(path);
    if (load.scene) return CheckLoaded(*load.scene, options, device);
    std::vector<CheckResult> results(1);
    results[0].status = load.status;
    results[0].scene = path;
    results[0].error = std::move(load.error);
    results[0].diagnostics = std::move(load.diagnostics);
    return results;
  });
}

std::string CheckReportFolder(const std::string& folder, const ReportOptions& options) noexcept {
  return api::Guard([&] { return std::string("checking the report folder"); },
                    [&] {
                      compare::ReportWriteOptions o;
                      o.replace = options.replace;
                      Status usable = compare::CheckReportFolder(folder, o);
                      return usable ? std::string() : usable.error().message;
                    },
                    [](api::Failure f) { return std::move(f.sentence); },
                    [] { return std::string("out of memory"); });
}

std::string WriteCheckReport(const std::string& folder, const std::vector<CheckResult>& results,
                             const ReportOptions& options) noexcept {
  return api::Guard([&] { return std::string("writing the report"); },
                    [&] {
                      std::vector<compare::CheckResult> checks;
                      for (const CheckResult& c : results)
                        if (c.details) checks.push_back(c.details->result);
                      compare::ReportWriteOptions o;
                      o.replace = options.replace;
                      Status written = compare::WriteReport(folder, checks, o);
                      return written ? std::string() : written.error().message;
                    },
                    [](api::Failure f) { return std::move(f.sentence); },
                    [] { return std::string("out of memory"); });
}

}  // namespace ps1x
