// Scene-file convenience: RunScene() (reference or Vulkan) and CheckScene() (the
// GPU-versus-reference cross-check) on a device ps1x creates or the caller's.
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "ps1x/ps1x.h"
#include "runtime/api/internal.h"
#include "runtime/compare/cross_check.h"
#include "runtime/compare/report.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x {
namespace {

// Scenes load their image textures through OpenImageIO, as the command line does.
scene::LoadOptions SceneLoadOptions() {
  scene::LoadOptions o;
  o.read_image = &scene::ReadImage;
  return o;
}

// The caller's device, or one created for this call into `owned`.
vulkan::Context* ObtainContext(Device* device, DeviceResult* owned) {
  if (device) return device->context.get();
  *owned = CreateDevice();
  return owned->device ? owned->device->context.get() : nullptr;
}

SceneResult RunLoaded(scene::LoadResult loaded, const SceneOptions& options, Device* device) {
  SceneResult r;
  r.diagnostics = loaded.messages;
  if (!loaded.scene) {
    r.status = RunStatus::kInvalidInput;
    r.error = loaded.messages;
    return r;
  }
  const scene::LoadedScene& ls = *loaded.scene;
  const std::string name =
      options.precision.empty() ? scene::ScenePrecisions(ls.scene).front() : options.precision;
  Result<NumericModel> model = ResolveNumericModel(name, ls.program.version.code());
  if (!model) {
    r.status = RunStatus::kInvalidInput;
    r.error = "invalid precision '" + name + "': " + model.error().message;
    return r;
  }
  r.precision = Describe(*model);
  interp::Output out;
  std::vector<uint8_t> covered;
  if (options.backend == Backend::kReference) {
    r.device = "reference";
    if (Status rendered = scene::RenderReference(ls, *model, &out); !rendered) {
      r.status = RunStatus::kInvalidInput;
      r.error = rendered.error().message;
      return r;
    }
    covered = ls.covered;
  } else {
    DeviceResult owned;
    vulkan::Context* context = ObtainContext(device, &owned);
    if (!context) {
      r.status = device ? RunStatus::kNoDevice : owned.status;
      r.error = device ? "the device has been destroyed" : owned.error;
      return r;
    }
    r.device = api::DeviceName(*context);
    vulkan::SceneDrawOptions draw;
    draw.repeat = options.repeat;
    auto drawn = vulkan::DrawScene(*context, ls, *model, draw);
    if (!drawn) {
      r.status = api::RunStatusOf(drawn.error().kind);
      r.error = drawn.error().message;
      return r;
    }
    out = compare::InterpreterFrame(std::move(drawn->frame));
    covered = std::move(drawn->covered);
    if (drawn->timing)
      r.timing = Timing{drawn->timing->median_ms, drawn->timing->min_ms, drawn->timing->max_ms,
                        drawn->timing->runs};
  }
  // Scenes with a mesh: a probe on a pixel the mesh does not cover fails unless it says so.
  for (scene::ProbeResult& p :
       scene::CheckExpectations(ls.scene, out, r.precision, ls.mesh ? &covered : nullptr)) {
    Probe probe;
    if (p.expect) probe.pixel = p.expect->pixel;
    probe.rgba8 = p.rgba8;
    probe.rgba = p.rgba;
    probe.discarded = p.discarded;
    probe.depth = p.depth;
    probe.applies = p.applies;
    probe.passed = p.passed;
    probe.failures = std::move(p.failures);
    if (probe.applies) ++(probe.passed ? r.passed : r.failed);
    r.probes.push_back(std::move(probe));
  }
  r.frame = api::ToFrame(std::move(out));
  if (r.failed > 0) {
    r.status = RunStatus::kFailed;
    r.error = std::to_string(r.failed) + " expectation(s) failed";
  }
  return r;
}

// Runs a scene call through api::Guard (out of memory: kInvalidInput; any other exception:
// kDeviceError, as in RunReference and RunVulkan).
template <typename Body>
SceneResult GuardScene(const std::string& name, Body&& body) noexcept {
  return api::Guard([&] { return "running the scene '" + name + "'"; }, body,
                    [](api::Failure f) {
                      SceneResult r;
                      r.status =
                          f.out_of_memory ? RunStatus::kInvalidInput : RunStatus::kDeviceError;
                      r.error = std::move(f.sentence);
                      return r;
                    },
                    [] {
                      SceneResult r;
                      r.status = RunStatus::kInvalidInput;
                      return r;
                    });
}

std::vector<CheckResult> CheckUnguarded(const std::string& path, const CheckOptions& options,
                                        Device* device);

}  // namespace

SceneResult RunScene(const std::string& path, const SceneOptions& options,
                     Device* device) noexcept {
  return GuardScene(
      path, [&] { return RunLoaded(scene::LoadScene(path, SceneLoadOptions()), options, device); });
}

SceneResult RunSceneText(const std::string& name, std::string text, const SceneOptions& options,
                         Device* device) noexcept {
  return GuardScene(name, [&] {
    return RunLoaded(scene::LoadSceneText(name, std::move(text), SceneLoadOptions()), options,
                     device);
  });
}

std::vector<CheckResult> CheckScene(const std::string& path, const CheckOptions& options,
                                    Device* device) noexcept {
  // One failed result carries the sentence; when even that cannot be built, none.
  return api::Guard([&] { return "checking the scene '" + path + "'"; },
                    [&] { return CheckUnguarded(path, options, device); },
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

namespace {

std::vector<CheckResult> CheckUnguarded(const std::string& path, const CheckOptions& options,
                                        Device* device) {
  std::vector<CheckResult> results;
  scene::LoadResult loaded = scene::LoadScene(path, SceneLoadOptions());
  auto fail = [&](RunStatus status, std::string precision, std::string error) {
    CheckResult c;
    c.status = status;
    c.scene = path;
    c.precision = std::move(precision);
    c.error = std::move(error);
    c.diagnostics = loaded.messages;
    results.push_back(std::move(c));
  };
  if (!loaded.scene) {
    fail(RunStatus::kInvalidInput, "", loaded.messages);
    return results;
  }
  const scene::LoadedScene& ls = *loaded.scene;
  DeviceResult owned;
  vulkan::Context* context = ObtainContext(device, &owned);
  if (!context) {
    fail(device ? RunStatus::kNoDevice : owned.status, "",
         device ? "the device has been destroyed" : owned.error);
    return results;
  }
  const compare::GpuRunner runner = compare::VulkanRunner(context);
  std::vector<std::string> names =
      options.precisions.empty() ? scene::ScenePrecisions(ls.scene) : options.precisions;
  for (const std::string& name : names) {
    Result<NumericModel> model = ResolveNumericModel(name, ls.program.version.code());
    if (!model) {
      fail(RunStatus::kInvalidInput, name,
           "invalid precision '" + name + "': " + model.error().message);
      continue;
    }
    compare::CheckResult r;
    Status s = compare::CrossCheck(ls, *model, runner, compare::CheckOptions{}, &r);
    if (!s) {
      fail(s.error().kind == ErrorKind::kNoDevice ? RunStatus::kNoDevice : RunStatus::kInvalidInput,
           Describe(*model), s.error().message);
      continue;
    }
    CheckResult c;
    c.status = r.passed() ? RunStatus::kOk : RunStatus::kFailed;
    c.diagnostics = loaded.messages;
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
    results.push_back(std::move(c));
  }
  return results;
}

}  // namespace
}  // namespace ps1x
