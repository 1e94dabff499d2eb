// `ps1x run SCENE [--backend reference|vulkan] [--precision P] [-o IMAGE] [--json]
//                 [--repeat N]`
//
// Renders a scene file (architecture.md "Scene files") and checks its `expect` entries.
// Without --precision, every profile the scene lists ("precision" / "precisions") is run in
// turn; with neither, the per-version default. Diagnostics and failed expectations go to
// stderr, a summary line per run (or, with --json, one JSON object) to stdout.
// Exit codes: 0 all expectations held, 1 the scene or its shader is invalid, 2 bad usage
// (including a scene file that cannot be read or an image that cannot be written), 3 an
// expectation failed, 4 no usable Vulkan device.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "frontend/semantics/numeric_model.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/device_option.h"
#include "runtime/cli/output.h"
#include "runtime/cli/run_vulkan.h"
#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::cli {
namespace {

using Json = nlohmann::ordered_json;

struct RunOptions {
  std::string scene;
  std::string backend = "reference";
  std::string precision;
  std::string output;
  std::string device;
  bool json = false;
  int repeat = 1;
  std::string alpha = "separate";
  int64_t max_image_pixels = scene::kDefaultMaxImagePixels;
  int64_t max_frame_pixels = kDefaultMaxFramePixels;
};

struct RunRecord {
  std::string profile;
  interp::Output frame;
  std::vector<double> times_ms;
  std::vector<scene::ProbeResult> probes;
  std::vector<uint8_t> covered;  ///< scenes with geometry: the backend's coverage mask
  int passed = 0;
  int failed = 0;
};

// `out.png` -> `out.fixed8.png` when several profiles are rendered.
std::string ImagePathFor(const std::string& path, const std::string& name, bool several) {
  if (!several) return path;
  std::string profile = name;  // custom profiles ("range=8,step=1/4096") become file-safe
  for (char& c : profile)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return path + "." + profile;
  return path.substr(0, dot) + "." + profile + path.substr(dot);
}

}  // namespace

scene::ImageReader BudgetedImageReader(int64_t max_pixels) {
  return [max_pixels](const std::string& path) { return scene::ReadImageWithin(path, max_pixels); };
}

void AddBudgetOptions(CLI::App* sub, int64_t* max_frame_pixels, int64_t* max_image_pixels) {
  sub->add_option("--max-frame-pixels", *max_frame_pixels,
                  "largest framebuffer, in pixels (default 2048x2048; the schema allows 4096 "
                  "per edge)")
      ->check(CLI::Range(int64_t(1), int64_t(4096) * 4096));
  sub->add_option("--max-image-pixels", *max_image_pixels,
                  "largest image texture decoded, in pixels (default 2048x2048); checked "
                  "against the file's header before decoding")
      ->check(CLI::Range(int64_t(1), int64_t(1) << 28));
}

namespace {

Json RunToJson(const RunOptions& o, const scene::Scene& s, const RunRecord& r) {
  Json j;
  j["backend"] = o.backend;
  if (o.backend == "vulkan") {
    j["device"] = DeviceText();
    j["device_info"] = DeviceJson();
  }
  j["precision"] = r.profile;
  j["size"] = {s.width, s.height};
  Json probes = Json::array();
  for (const scene::ProbeResult& p : r.probes) {
    Json pj;
    pj["pixel"] = {p.expect->pixel[0], p.expect->pixel[1]};
    pj["rgba8"] = {p.rgba8[0], p.rgba8[1], p.rgba8[2], p.rgba8[3]};
    pj["rgba"] = {p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]};
    if (p.depth) pj["depth"] = *p.depth;
    pj["discarded"] = p.discarded;
    if (s.geometry) pj["covered"] = p.covered;
    pj["checked"] = p.applies;
    if (p.applies) pj["passed"] = p.passed;
    probes.push_back(std::move(pj));
  }
  j["probes"] = std::move(probes);
  j["expect"] = {{"passed", r.passed}, {"failed", r.failed}};
  std::vector<double> t = r.times_ms;
  std::sort(t.begin(), t.end());
  double median = t.empty()      ? 0.0
                  : t.size() % 2 ? t[t.size() / 2]
                                 : (t[t.size() / 2 - 1] + t[t.size() / 2]) / 2.0;
  j["timing_ms"] = {{"median", median},
                    {"min", t.empty() ? 0.0 : t.front()},
                    {"max", t.empty() ? 0.0 : t.back()},
                    {"runs", int(t.size())}};
  return j;
}

int RunSceneCommand(const RunOptions& o) {
  if (o.repeat < 1) {
    std::fprintf(stderr, "ps1x: error: --repeat must be at least 1\n");
    return kExitUsage;
  }
  std::string scene_text;
  if (!ReadCommandLineFile(o.scene, &scene_text)) return kExitUsage;
  scene::LoadOptions load_options;
  load_options.read_image = BudgetedImageReader(o.max_image_pixels);
  load_options.max_frame_pixels = o.max_frame_pixels;
  scene::LoadResult loaded = scene::LoadSceneText(o.scene, std::move(scene_text), load_options);
  std::fputs(loaded.messages.c_str(), stderr);
  if (!loaded.scene) return kExitInvalidInput;
  const scene::LoadedScene& ls = *loaded.scene;
  const int version = ls.program.version.code();

  // The profiles to run, resolved for the shader's version.
  std::vector<NumericModel> models;
  if (!o.precision.empty()) {
    auto m = ResolveNumericModel(o.precision, version);
    if (!m) {
      std::fprintf(stderr, "ps1x: error: --precision: %s\n", m.error().message.c_str());
      return kExitUsage;
    }
    models.push_back(*m);
  } else {
    for (const std::string& name : scene::ScenePrecisions(ls.scene)) {
      auto m = ResolveNumericModel(name, version);
      if (!m) {
        std::fprintf(stderr, "%s: error: precision: %s\n", o.scene.c_str(),
                     m.error().message.c_str());
        return kExitInvalidInput;
      }
      models.push_back(*m);
    }
  }

  std::vector<RunRecord> runs;
  for (const NumericModel& model : models) {
    RunRecord r;
    r.profile = Describe(model);
    if (o.backend == "vulkan") {
      Status drawn = RunSceneOnVulkan(ls, model, o.repeat, &r.frame, &r.times_ms, &r.covered);
      if (!drawn) {
        std::fprintf(stderr, "ps1x: error: %s\n", drawn.error().message.c_str());
        return drawn.error().kind == ErrorKind::kNoDevice ? kExitNoDevice : kExitInvalidInput;
      }
    } else {
      for (int i = 0; i < o.repeat; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        Status rendered = scene::RenderReference(ls, model, &r.frame);
        auto t1 = std::chrono::steady_clock::now();
        if (!rendered) {
          std::fprintf(stderr, "%s: error: %s\n", o.scene.c_str(),
                       rendered.error().message.c_str());
          return kExitInvalidInput;
        }
        r.times_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      }
      r.covered = ls.covered;
    }
    r.probes =
        scene::CheckExpectations(ls.scene, r.frame, r.profile, ls.mesh ? &r.covered : nullptr);
    for (const scene::ProbeResult& p : r.probes) {
      if (!p.applies) continue;
      (p.passed ? r.passed : r.failed)++;
      for (const std::string& f : p.failures)
        std::fprintf(stderr, "%s: %s: %s\n", o.scene.c_str(), r.profile.c_str(), f.c_str());
    }
    runs.push_back(std::move(r));
  }

  if (!o.output.empty()) {
    for (const RunRecord& r : runs) {
      std::string path = ImagePathFor(o.output, r.profile, runs.size() > 1);
      std::vector<uint8_t> pixels;
      pixels.reserve(r.frame.rgba8.size() * 4);
      for (const auto& px : r.frame.rgba8) pixels.insert(pixels.end(), px.begin(), px.end());
      const int w = r.frame.width, h = r.frame.height;
      if (o.alpha == "keep") {
        if (Status written = scene::WriteRgba8Image(path, w, h, pixels.data()); !written)
          return Fail(kExitUsage, written.error().message);
        continue;
      }
      // Colour as an opaque image and alpha as a grey one: shaders often write data (an
      // exponent, a mask) to alpha, which would otherwise show as a washed-out picture.
      std::vector<uint8_t> rgb, alpha;
      scene::SplitAlpha(pixels.data(), r.frame.rgba8.size(), &rgb, &alpha);
      if (Status written = scene::WriteImage8(path, w, h, 3, rgb.data()); !written)
        return Fail(kExitUsage, written.error().message);
      if (Status written = scene::WriteImage8(scene::AlphaImagePath(path), w, h, 1, alpha.data());
          !written)
        return Fail(kExitUsage, written.error().message);
    }
  }

  int failed = 0, passed = 0;
  for (const RunRecord& r : runs) failed += r.failed, passed += r.passed;
  if (o.json) {
    // One object: the first run's fields at the top level (the documented contract), with
    // "expect" summed over all runs; several runs also list each run in "runs".
    Json top = RunToJson(o, ls.scene, runs.front());
    top["expect"] = {{"passed", passed}, {"failed", failed}};
    if (runs.size() > 1) {
      Json all = Json::array();
      for (const RunRecord& r : runs) all.push_back(RunToJson(o, ls.scene, r));
      top["runs"] = std::move(all);
    }
    std::printf("%s\n", top.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
  } else {
    if (o.backend == "vulkan") std::printf("device: %s\n", DeviceText().c_str());
    for (const RunRecord& r : runs) {
      std::vector<double> t = r.times_ms;
      std::sort(t.begin(), t.end());
      std::printf("%s: %s %s %dx%d: %d passed, %d failed (%.3f ms)\n", o.scene.c_str(),
                  o.backend.c_str(), r.profile.c_str(), ls.scene.width, ls.scene.height, r.passed,
                  r.failed, t.empty() ? 0.0 : t[t.size() / 2]);
    }
  }
  return failed > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace

Action AddRunCommand(CLI::App& root) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = root.add_subcommand("run", "render a scene file and check its expected pixels");
  sub->add_option("SCENE", o->scene, "scene file (JSON)")->required();
  sub->add_option("--backend", o->backend, "reference (CPU interpreter) or vulkan")
      ->check(CLI::IsMember({"reference", "vulkan"}));
  sub->add_option("--precision", o->precision,
                  "numeric profile: float, clamp, fixed8, fixed12, default or key=value,... "
                  "(default: every profile the scene lists)");
  sub->add_option("-o,--output", o->output,
                  "write the image (format from the extension: .png, .tga, .exr, ...)");
  sub->add_flag("--json", o->json, "print one JSON object with the probes and timings");
  sub->add_option("--repeat", o->repeat, "render N times and report the timings")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--alpha", o->alpha,
                  "with -o: 'separate' (default) writes colour as opaque RGB to IMAGE and alpha "
                  "as a grey IMAGE.alpha.EXT; 'keep' writes one RGBA image")
      ->check(CLI::IsMember({"separate", "keep"}));
  AddBudgetOptions(sub, &o->max_frame_pixels, &o->max_image_pixels);
  AddDeviceOption(sub, &o->device);
  return [o] {
    if (int rc = ApplyDeviceOptionOrFail(o->device)) return rc;
    return RunSceneCommand(*o);
  };
}

}  // namespace ps1x::cli
