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
#include "runtime/compare/scene_draw.h"
#include "runtime/scene/scene_loader.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x {
namespace {

struct Drawn {
  interp::Output frame;
  std::vector<compare::CapturedInput> inputs;
  std::vector<std::string> notes;
  std::optional<Timing> timing;
};

// Draws a loaded scene under `model` with `stages` on `context`.
RunStatus DrawScene(vulkan::Context& context, const scene::LoadedScene& ls,
                    const NumericModel& model, const tex::StageArray& stages, bool capture,
                    uint32_t repeat, Drawn* out, std::string* error) {
  std::optional<compare::SceneDrawRequest> request =
      compare::MakeSceneDrawRequest(ls, model, stages, std::nullopt, error);
  if (!request) return RunStatus::kInvalidInput;
  request->request.capture_inputs = capture;
  request->request.repeat = repeat;
  auto drawn = vulkan::Draw(context, request->request);
  if (!drawn) {
    *error = "vulkan: " + drawn.error().message;
    return drawn.error().kind == vulkan::ErrorKind::kNoDevice ? RunStatus::kNoDevice
                                                              : RunStatus::kDeviceError;
  }
  vulkan::DrawResult& r = *drawn;
  compare::CopyDrawnFrame(r, request->writes_depth, &out->frame);
  for (vulkan::CapturedInput& c : r.inputs) out->inputs.push_back({c.name, std::move(c.values)});
  out->notes = std::move(r.notes);
  if (r.timing)
    out->timing = Timing{r.timing->median_ms, r.timing->min_ms, r.timing->max_ms, r.timing->runs};
  return RunStatus::kOk;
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
  std::string error;
  std::optional<NumericModel> model = ResolveNumericModel(name, ls.program.version.code(), &error);
  if (!model) {
    r.status = RunStatus::kInvalidInput;
    r.error = "invalid precision '" + name + "': " + error;
    return r;
  }
  r.precision = Describe(*model);
  interp::Output out;
  if (options.backend == Backend::kReference) {
    r.device = "reference";
    error = scene::RenderReference(ls, *model, &out);
    if (!error.empty()) {
      r.status = RunStatus::kInvalidInput;
      r.error = error;
      return r;
    }
  } else {
    DeviceResult owned;
    vulkan::Context* context = ObtainContext(device, &owned);
    if (!context) {
      r.status = device ? RunStatus::kNoDevice : owned.status;
      r.error = device ? "the device has been destroyed" : owned.error;
      return r;
    }
    r.device = api::DeviceName(*context);
    Drawn drawn;
    r.status = DrawScene(*context, ls, *model, ls.stages, false, options.repeat, &drawn, &error);
    if (r.status != RunStatus::kOk) {
      r.error = error;
      return r;
    }
    out = std::move(drawn.frame);
    r.timing = drawn.timing;
  }
  for (scene::ProbeResult& p : scene::CheckExpectations(ls.scene, out, r.precision)) {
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

}  // namespace

SceneResult RunScene(const std::string& path, const SceneOptions& options, Device* device) {
  return RunLoaded(scene::LoadScene(path), options, device);
}

SceneResult RunSceneText(const std::string& name, std::string text, const SceneOptions& options,
                         Device* device) {
  return RunLoaded(scene::LoadSceneText(name, std::move(text)), options, device);
}

std::vector<CheckResult> CheckScene(const std::string& path, const CheckOptions& options,
                                    Device* device) {
  std::vector<CheckResult> results;
  scene::LoadResult loaded = scene::LoadScene(path);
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
  compare::GpuRunner runner = [context](const compare::GpuRequest& req, compare::GpuRun* run,
                                        std::string* error) {
    Drawn drawn;
    RunStatus s = DrawScene(*context, *req.scene, *req.model, req.stages, req.capture_inputs, 0,
                            &drawn, error);
    if (s != RunStatus::kOk)
      return s == RunStatus::kNoDevice ? compare::GpuStatus::kNoDevice
                                       : compare::GpuStatus::kInvalidInput;
    run->frame = std::move(drawn.frame);
    run->inputs = std::move(drawn.inputs);
    run->device = api::DeviceName(*context);
    run->notes = std::move(drawn.notes);
    return compare::GpuStatus::kOk;
  };
  std::vector<std::string> names =
      options.precisions.empty() ? scene::ScenePrecisions(ls.scene) : options.precisions;
  for (const std::string& name : names) {
    std::string error;
    std::optional<NumericModel> model =
        ResolveNumericModel(name, ls.program.version.code(), &error);
    if (!model) {
      fail(RunStatus::kInvalidInput, name, "invalid precision '" + name + "': " + error);
      continue;
    }
    compare::CheckResult r;
    compare::GpuStatus s =
        compare::CrossCheck(ls, *model, runner, compare::CheckOptions{}, &r, &error);
    if (s != compare::GpuStatus::kOk) {
      fail(s == compare::GpuStatus::kNoDevice ? RunStatus::kNoDevice : RunStatus::kInvalidInput,
           Describe(*model), error);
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

}  // namespace ps1x
