// Scene files: LoadScene() and RunScene() on the reference or a Vulkan device (ps1x's own or
// the caller's), and WriteFrameImage(). CheckScene() is in checks.cc.
#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x.h"
#include "runtime/api/internal.h"
#include "runtime/api/scene_handle.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/io/file_io.h"
#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x {
namespace api {

scene::LoadOptions ToLoadOptions(const SceneLoadOptions& options) {
  scene::LoadOptions o;
  const int64_t max_image_pixels = options.max_image_pixels;
  o.read_image = [max_image_pixels](const std::string& path) {
    return scene::ReadImageWithin(path, max_image_pixels);
  };
  o.max_frame_pixels = options.max_frame_pixels;
  return o;
}

}  // namespace api

namespace {

SceneLoad FromLoadResult(const std::string& name, scene::LoadResult loaded) {
  SceneLoad r;
  r.diagnostics = loaded.messages;
  if (!loaded.scene) {
    r.status = RunStatus::kInvalidInput;
    r.error = loaded.messages;
    return r;
  }
  auto s = std::make_shared<Scene>();
  s->path = name;
  s->loaded = std::move(*loaded.scene);
  s->diagnostics = loaded.messages;
  const scene::Scene& sc = s->loaded.scene;
  r.info.width = sc.width;
  r.info.height = sc.height;
  r.info.version_code = s->loaded.program.version.code();
  r.info.precisions = scene::ScenePrecisions(sc);
  r.info.has_geometry = sc.geometry.has_value();
  r.scene = std::move(s);
  return r;
}

// Runs a call through api::Guard (out of memory: kInvalidInput; any other exception:
// kDeviceError, as in RunReference and RunVulkan).
template <typename Result, typename Body>
Result GuardCall(const std::string& what, Body&& body) noexcept {
  return api::Guard([&] { return what; }, body,
                    [](api::Failure f) {
                      Result r;
                      r.status =
                          f.out_of_memory ? RunStatus::kInvalidInput : RunStatus::kDeviceError;
                      r.error = std::move(f.sentence);
                      return r;
                    },
                    [] {
                      Result r;
                      r.status = RunStatus::kInvalidInput;
                      return r;
                    });
}

double Milliseconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

Timing TimingOf(std::vector<double> samples) {
  Timing t;
  t.samples_ms = samples;
  std::sort(samples.begin(), samples.end());
  t.runs = uint32_t(samples.size());
  if (samples.empty()) return t;
  const size_t n = samples.size();
  t.median_ms = n % 2 ? samples[n / 2] : (samples[n / 2 - 1] + samples[n / 2]) / 2.0;
  t.min_ms = samples.front();
  t.max_ms = samples.back();
  return t;
}

SceneResult RunLoaded(const Scene& s, const SceneOptions& options, Device* device) {
  SceneResult r;
  r.diagnostics = s.diagnostics;
  const scene::LoadedScene& ls = s.loaded;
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
    std::vector<double> samples;
    for (uint32_t i = 0; i < std::max<uint32_t>(options.repeat, 1); ++i) {
      auto t0 = std::chrono::steady_clock::now();
      if (Status rendered = scene::RenderReference(ls, *model, &out); !rendered) {
        r.status = RunStatus::kInvalidInput;
        r.error = rendered.error().message;
        return r;
      }
      samples.push_back(Milliseconds(std::chrono::steady_clock::now() - t0));
    }
    if (options.repeat > 0) r.timing = TimingOf(std::move(samples));
    covered = ls.covered;
  } else {
    DeviceResult owned;
    if (!device) {
      owned = CreateDevice();
      if (!owned.device) {
        r.status = owned.status;
        r.error = owned.error;
        return r;
      }
      device = owned.device.get();
    }
    std::lock_guard<std::mutex> lock(device->mutex);
    if (!device->context) {
      r.status = RunStatus::kNoDevice;
      r.error = "the device has been destroyed";
      return r;
    }
    r.device = api::DeviceName(*device->context);
    vulkan::SceneDrawOptions draw;
    draw.repeat = options.repeat;
    auto drawn = vulkan::DrawScene(*device->context, ls, *model, draw);
    if (!drawn) {
      r.status = api::RunStatusOf(drawn.error().kind);
      r.error = drawn.error().message;
      return r;
    }
    out = compare::InterpreterFrame(std::move(drawn->frame));
    covered = std::move(drawn->covered);
    if (drawn->timing) r.timing = TimingOf(drawn->timing->samples_ms);
  }
  // Scenes with a mesh: a probe on a pixel the mesh does not cover fails unless it says so.
  for (scene::ProbeResult& p :
       scene::CheckExpectations(ls.scene, out, r.precision, ls.mesh ? &covered : nullptr)) {
    Probe probe;
    if (p.expect) probe.pixel = p.expect->pixel;
    probe.rgba8 = p.rgba8;
    probe.rgba = p.rgba;
    probe.discarded = p.discarded;
    probe.covered = p.covered;
    probe.depth = p.depth;
    probe.applies = p.applies;
    probe.passed = p.passed;
    probe.failures = std::move(p.failures);
    if (probe.applies) ++(probe.passed ? r.passed : r.failed);
    r.probes.push_back(std::move(probe));
  }
  r.frame = api::ToFrame(std::move(out));
  if (ls.mesh) r.covered = std::move(covered);
  if (r.failed > 0) {
    r.status = RunStatus::kFailed;
    r.error = std::to_string(r.failed) + " expectation(s) failed";
  }
  return r;
}

// A load failure as the SceneResult of RunScene(path).
SceneResult LoadFailure(SceneLoad&& load) {
  SceneResult r;
  r.status = load.status;
  r.error = std::move(load.error);
  r.diagnostics = std::move(load.diagnostics);
  return r;
}

}  // namespace

SceneLoad LoadScene(const std::string& path, const SceneLoadOptions& options) noexcept {
  return GuardCall<SceneLoad>("loading the scene '" + path + "'", [&] {
    return FromLoadResult(path, scene::LoadScene(path, api::ToLoadOptions(options)));
  });
}

SceneLoad LoadSceneText(const std::string& name, std::string text,
                        const SceneLoadOptions& options) noexcept {
  return GuardCall<SceneLoad>("loading the scene '" + name + "'", [&] {
    return FromLoadResult(name,
                          scene::LoadSceneText(name, std::move(text), api::ToLoadOptions(options)));
  });
}

SceneResult RunScene(const Scene& scene, const SceneOptions& options, Device* device) noexcept {
  return GuardCall<SceneResult>("running the scene '" + scene.path + "'",
                                [&] { return RunLoaded(scene, options, device); });
}

SceneResult RunScene(const std::string& path, const SceneOptions& options,
                     Device* device) noexcept {
  return GuardCall<SceneResult>("running the scene '" + path + "'", [&] {
    SceneLoad load = LoadScene(path);
    return load.scene ? RunLoaded(*load.scene, options, device) : LoadFailure(std::move(load));
  });
}

SceneResult RunSceneText(const std::string& name, std::string text, const SceneOptions& options,
                         Device* device) noexcept {
  return GuardCall<SceneResult>("running the scene '" + name + "'", [&] {
    SceneLoad load = LoadSceneText(name, std::move(text));
    return load.scene ? RunLoaded(*load.scene, options, device) : LoadFailure(std::move(load));
  });
}

std::string WriteFrameImage(const std::string& path, const Frame& frame,
                            AlphaImage alpha) noexcept {
  return api::Guard([&] { return "writing the image '" + io::ShowPath(path) + "'"; },
                    [&]() -> std::string {
                      const int w = frame.width, h = frame.height;
                      if (frame.rgba8.size() != size_t(w) * size_t(h) * 4)
                        return "the frame's pixels do not match its size";
                      if (alpha == AlphaImage::kKeep) {
                        Status written = scene::WriteRgba8Image(path, w, h, frame.rgba8.data());
                        return written ? "" : written.error().message;
                      }
                      // Colour as an opaque image and alpha as a grey one: shaders often
                      // write data (an exponent, a mask) to alpha.
                      std::vector<uint8_t> rgb, a;
                      scene::SplitAlpha(frame.rgba8.data(), size_t(w) * size_t(h), &rgb, &a);
                      if (Status written = scene::WriteImage8(path, w, h, 3, rgb.data()); !written)
                        return written.error().message;
                      Status written =
                          scene::WriteImage8(scene::AlphaImagePath(path), w, h, 1, a.data());
                      return written ? "" : written.error().message;
                    },
                    [](api::Failure f) { return std::move(f.sentence); },
                    [] { return std::string("out of memory"); });
}

}  // namespace ps1x
