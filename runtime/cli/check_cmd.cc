// `ps1x check SCENE... [--precision P] [--report DIR [--replace]] [--json] [--jobs N]`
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

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_files.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/device_option.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

using Json = nlohmann::ordered_json;

struct CheckCommandOptions {
  std::vector<std::string> scenes;
  std::string precision;
  std::string report;
  std::string device;
  bool replace = false;
  bool json = false;
  int jobs = 1;
  int64_t max_image_pixels = kDefaultMaxImagePixels;
  int64_t max_frame_pixels = kDefaultMaxFramePixels;
};

// Precedence of exit codes over several scenes: bad usage, then invalid input, then a failed
// check.
int Rank(int c) {
  return c == kExitUsage ? 3 : c == kExitInvalidInput ? 2 : c == kExitCheckFailed ? 1 : 0;
}

// Everything one scene produces, kept until it is printed in the order the scenes were named.
struct SceneOutcome {
  std::string err;  // standard error text
  std::string out;  // summary lines
  std::vector<Json> entries;
  std::vector<CheckResult> results;
  int rc = kExitOk;
  bool no_device = false;
  std::string no_device_message;
  size_t failed_checks = 0;

  void Raise(int code) {
    if (Rank(code) > Rank(rc)) rc = code;
  }
  void Error(const std::string& scene, const std::string& precision, const std::string& message) {
    Json j = {{"scene", scene}};
    if (!precision.empty()) j["precision"] = precision;
    j["error"] = message;
    entries.push_back(std::move(j));
  }
};

SceneOutcome CheckOne(const std::string& path, const CheckCommandOptions& o) {
  SceneOutcome r;
  files::ReadResult text = files::ReadInput(path);
  if (!text.ok) {
    r.err += "ps1x: error: cannot read '" + files::ShowPath(path) + "': " + text.error + "\n";
    r.Error(path, "", "cannot read the file: " + text.error);
    r.Raise(kExitUsage);
    return r;
  }
  SceneLoadOptions load_options;
  load_options.max_image_pixels = o.max_image_pixels;
  load_options.max_frame_pixels = o.max_frame_pixels;
  SceneLoad loaded = LoadSceneText(path, std::move(text.text), load_options);
  r.err += loaded.diagnostics;
  if (!loaded.scene) {
    r.Error(path, "", "the scene or its shader is invalid");
    r.Raise(kExitInvalidInput);
    return r;
  }
  std::vector<std::string> names;
  if (!o.precision.empty())
    names.push_back(o.precision);
  else
    names = loaded.info.precisions;
  for (const std::string& name : names) {
    std::string error;
    if (!ResolvePrecision(name, loaded.info.version_code, &error)) {
      r.err += path + ": error: precision '" + name + "': " + error + "\n";
      r.Error(path, name, error);
      r.Raise(o.precision.empty() ? kExitInvalidInput : kExitUsage);
      continue;
    }
    RunStatus status = RunStatus::kOk;
    Device* device = ProcessDevice(&status, &error);
    if (device == nullptr) {
      r.no_device = true;
      r.no_device_message = error;
      return r;
    }
    CheckOptions options;
    options.precisions = {name};
    std::vector<CheckResult> checked = CheckScene(*loaded.scene, options, device);
    for (CheckResult& result : checked) {
      if (result.status == RunStatus::kNoDevice) {
        r.no_device = true;
        r.no_device_message = result.error;
        return r;
      }
      if (result.status != RunStatus::kOk && result.status != RunStatus::kFailed) {
        r.err += path + ": " + result.precision + ": error: " + result.error + "\n";
        r.Error(path, result.precision, result.error);
        r.Raise(kExitInvalidInput);
        continue;
      }
      if (!result.passed()) {
        r.err += result.error;
        r.Raise(kExitCheckFailed);
        ++r.failed_checks;
      }
      if (!o.json) r.out += result.summary + "\n";
      r.entries.push_back(Json::parse(result.json));
      r.results.push_back(std::move(result));
    }
  }
  return r;
}

// "12/40 scenes, 1 failed, about 8 s left" on one line of a terminal.
class Progress {
 public:
  Progress(size_t total, bool enabled)
      : total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  void Clear() {
    if (shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }
  void Show(size_t done, size_t failed) {
    if (!enabled_ || done >= total_) return;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double left = done ? elapsed / double(done) * double(total_ - done) : 0.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "\r\033[Kps1x check: %zu/%zu scenes, %zu failed", done, total_,
                  failed);
    std::string line = buf;
    if (done) {
      std::snprintf(buf, sizeof buf, ", about %.0f s left", left);
      line += buf;
    }
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  size_t total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  bool shown_ = false;
};

int CheckCommand(const CheckCommandOptions& o) {
  // A --precision value must be valid for some version; it is resolved per scene below.
  if (!o.precision.empty()) {
    if (!ResolvePrecision(o.precision, 11)) {
      std::string error;
      if (!ResolvePrecision(o.precision, 14, &error))
        return Fail(kExitUsage, "--precision: " + error);
    }
  }
  ReportOptions report_options;
  report_options.replace = o.replace;
  if (!o.report.empty()) {
    // Refused before any work is done; checked again when the report is moved into place.
    if (std::string refused = CheckReportFolder(o.report, report_options); !refused.empty())
      return Fail(kExitUsage, refused);
  }

  // Scenes are checked in parallel; the draws share the one device and are serialized, while
  // loading, the reference interpreter and the comparison run on every core.

  const size_t total = o.scenes.size();
  std::vector<SceneOutcome> outcomes(total);
  std::vector<bool> finished(total, false);
  std::mutex mutex;  // guards `finished`, the printing position and the progress line
  size_t printed = 0, done = 0, failed = 0;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  Progress progress(total, ::isatty(STDERR_FILENO) == 1);

  auto worker = [&] {
    for (;;) {
      size_t i = next.fetch_add(1);
      if (i >= total || stop.load()) return;
      SceneOutcome r = CheckOne(o.scenes[i], o);
      std::lock_guard<std::mutex> lock(mutex);
      if (r.no_device) stop = true;
      failed += r.failed_checks + (Rank(r.rc) >= Rank(kExitInvalidInput) ? 1 : 0);
      outcomes[i] = std::move(r);
      finished[i] = true;
      ++done;
      // Print every finished scene that follows the last one printed, in command-line order.
      progress.Clear();
      for (; printed < total && finished[printed] && !stop; ++printed) {
        std::fputs(outcomes[printed].err.c_str(), stderr);
        std::fputs(outcomes[printed].out.c_str(), stdout);
        std::fflush(stdout);
      }
      progress.Show(done, failed);
    }
  };
  const size_t jobs = std::min<size_t>(size_t(o.jobs), std::max<size_t>(total, 1));
  std::vector<std::thread> threads;
  for (size_t t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  progress.Clear();

  for (const SceneOutcome& r : outcomes)
    if (r.no_device) return Fail(kExitNoDevice, r.no_device_message);

  std::vector<CheckResult> results;
  Json scenes = Json::array();
  int rc = kExitOk;
  for (SceneOutcome& r : outcomes) {
    if (Rank(r.rc) > Rank(rc)) rc = r.rc;
    for (Json& j : r.entries) scenes.push_back(std::move(j));
    for (CheckResult& c : r.results) results.push_back(std::move(c));
  }
  if (!o.json && !results.empty()) std::printf("device: %s\n", results.front().device.c_str());
  if (!o.report.empty()) {
    if (std::string written = WriteCheckReport(o.report, results, report_options);
        !written.empty()) {
      Fail(kExitUsage, written);
      rc = kExitUsage;
    }
  }
  if (o.json) {
    size_t failed_checks = 0;
    for (const CheckResult& r : results) failed_checks += r.passed() ? 0 : 1;
    Json top;
    top["device"] = results.empty() ? "" : results.front().device;
    top["device_info"] = DeviceJson();
    top["passed"] = rc == kExitOk;
    top["checks"] = results.size();
    top["failed"] = failed_checks;
    top["scenes"] = std::move(scenes);
    std::printf("%s\n", top.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
  }
  return rc;
}

}  // namespace

Action AddCheckCommand(CLI::App& root) {
  auto o = std::make_shared<CheckCommandOptions>();
  CLI::App* sub = root.add_subcommand(
      "check", "draw scenes on the GPU and compare every pixel with the reference interpreter");
  sub->add_option("SCENE", o->scenes, "scene files (JSON)")->required();
  sub->add_option("--precision", o->precision,
                  "numeric profile: float, clamp, fixed8, fixed12, default or key=value,... "
                  "(default: every profile each scene lists)");
  sub->add_option("--report", o->report,
                  "write reference, GPU and diff images and an index.html into this folder");
  sub->add_flag("--replace", o->replace,
                "let --report replace a folder holding an earlier report (without it such a "
                "folder is refused)");
  sub->add_flag("--json", o->json, "print one JSON object with every check");
  o->jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  sub->add_option("--jobs,-j", o->jobs,
                  "scenes checked at once (default: one per core); output and report keep the "
                  "order of the scenes on the command line")
      ->check(CLI::Range(1, 1024));
  AddBudgetOptions(sub, &o->max_frame_pixels, &o->max_image_pixels);
  AddDeviceOption(sub, &o->device);
  return [o] {
    if (int rc = ApplyDeviceOptionOrFail(o->device)) return rc;
    return CheckCommand(*o);
  };
}

}  // namespace ps1x::cli
