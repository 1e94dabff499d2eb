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
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/device_option.h"
#include "runtime/cli/output.h"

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
  int64_t max_image_pixels = kDefaultMaxImagePixels;
  int64_t max_frame_pixels = kDefaultMaxFramePixels;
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

Json RunToJson(const RunOptions& o, const SceneInfo& s, const SceneResult& r) {
  Json j;
  j["backend"] = o.backend;
  if (o.backend == "vulkan") {
    j["device"] = DeviceText();
    j["device_info"] = DeviceJson();
  }
  j["precision"] = r.precision;
  j["size"] = {s.width, s.height};
  Json probes = Json::array();
  for (const Probe& p : r.probes) {
    Json pj;
    pj["pixel"] = {p.pixel[0], p.pixel[1]};
    pj["rgba8"] = {p.rgba8[0], p.rgba8[1], p.rgba8[2], p.rgba8[3]};
    pj["rgba"] = {p.rgba[0], p.rgba[1], p.rgba[2], p.rgba[3]};
    if (p.depth) pj["depth"] = *p.depth;
    pj["discarded"] = p.discarded;
    if (s.has_geometry) pj["covered"] = p.covered;
    pj["checked"] = p.applies;
    if (p.applies) pj["passed"] = p.passed;
    probes.push_back(std::move(pj));
  }
  j["probes"] = std::move(probes);
  j["expect"] = {{"passed", r.passed}, {"failed", r.failed}};
  const Timing t = r.timing.value_or(Timing{});
  j["timing_ms"] = {
      {"median", t.median_ms}, {"min", t.min_ms}, {"max", t.max_ms}, {"runs", int(t.runs)}};
  return j;
}

int RunSceneCommand(const RunOptions& o) {
  if (o.repeat < 1) {
    std::fprintf(stderr, "ps1x: error: --repeat must be at least 1\n");
    return kExitUsage;
  }
  std::string scene_text;
  if (!ReadCommandLineFile(o.scene, &scene_text)) return kExitUsage;
  SceneLoadOptions load_options;
  load_options.max_image_pixels = o.max_image_pixels;
  load_options.max_frame_pixels = o.max_frame_pixels;
  SceneLoad loaded = LoadSceneText(o.scene, std::move(scene_text), load_options);
  std::fputs(loaded.diagnostics.c_str(), stderr);
  if (!loaded.scene) return kExitInvalidInput;
  const SceneInfo& info = loaded.info;

  // The profiles to run, checked for the shader's version.
  std::vector<std::string> profiles;
  std::string error;
  if (!o.precision.empty()) {
    if (!ResolvePrecision(o.precision, info.version_code, &error)) {
      std::fprintf(stderr, "ps1x: error: --precision: %s\n", error.c_str());
      return kExitUsage;
    }
    profiles.push_back(o.precision);
  } else {
    for (const std::string& name : info.precisions) {
      if (!ResolvePrecision(name, info.version_code, &error)) {
        std::fprintf(stderr, "%s: error: precision: %s\n", o.scene.c_str(), error.c_str());
        return kExitInvalidInput;
      }
      profiles.push_back(name);
    }
  }

  const bool vulkan = o.backend == "vulkan";
  Device* device = nullptr;
  if (vulkan) {
    RunStatus status = RunStatus::kOk;
    device = ProcessDevice(&status, &error);
    if (device == nullptr) {
      std::fprintf(stderr, "ps1x: error: %s\n", error.c_str());
      return status == RunStatus::kNoDevice ? kExitNoDevice : kExitInvalidInput;
    }
  }
  std::vector<SceneResult> runs;
  for (const std::string& profile : profiles) {
    SceneOptions options;
    options.precision = profile;
    options.backend = vulkan ? Backend::kVulkan : Backend::kReference;
    options.repeat = uint32_t(o.repeat);
    SceneResult r = RunScene(*loaded.scene, options, device);
    if (r.status != RunStatus::kOk && r.status != RunStatus::kFailed) {
      if (vulkan) {
        std::fprintf(stderr, "ps1x: error: %s\n", r.error.c_str());
        return r.status == RunStatus::kNoDevice ? kExitNoDevice : kExitInvalidInput;
      }
      std::fprintf(stderr, "%s: error: %s\n", o.scene.c_str(), r.error.c_str());
      return kExitInvalidInput;
    }
    for (const Probe& p : r.probes) {
      if (!p.applies) continue;
      for (const std::string& f : p.failures)
        std::fprintf(stderr, "%s: %s: %s\n", o.scene.c_str(), r.precision.c_str(), f.c_str());
    }
    runs.push_back(std::move(r));
  }

  if (!o.output.empty()) {
    const AlphaImage alpha = o.alpha == "keep" ? AlphaImage::kKeep : AlphaImage::kSeparate;
    for (const SceneResult& r : runs) {
      std::string path = ImagePathFor(o.output, r.precision, runs.size() > 1);
      if (std::string written = WriteFrameImage(path, r.frame, alpha); !written.empty())
        return Fail(kExitUsage, written);
    }
  }

  size_t failed = 0, passed = 0;
  for (const SceneResult& r : runs) failed += r.failed, passed += r.passed;
  if (o.json) {
    // One object: the first run's fields at the top level (the documented contract), with
    // "expect" summed over all runs; several runs also list each run in "runs".
    Json top = RunToJson(o, info, runs.front());
    top["expect"] = {{"passed", passed}, {"failed", failed}};
    if (runs.size() > 1) {
      Json all = Json::array();
      for (const SceneResult& r : runs) all.push_back(RunToJson(o, info, r));
      top["runs"] = std::move(all);
    }
    std::printf("%s\n", top.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
  } else {
    if (vulkan) std::printf("device: %s\n", DeviceText().c_str());
    for (const SceneResult& r : runs) {
      std::vector<double> t = r.timing ? r.timing->samples_ms : std::vector<double>();
      std::sort(t.begin(), t.end());
      std::printf("%s: %s %s %dx%d: %zu passed, %zu failed (%.3f ms)\n", o.scene.c_str(),
                  o.backend.c_str(), r.precision.c_str(), info.width, info.height, r.passed,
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
