// `ps1x fuzz --count N --seed S --precision P[,P...] [--device D] [--out DIR] [--jobs J]
// [--time-limit SECONDS]`: random valid ps.1.0-1.4 programs and scenes, each cross-checked on
// the Vulkan device against the reference in every profile, failures reduced and written to
// DIR (docs/fuzz.md). Progress goes to standard error, the JSON summary to standard output.
// Exit codes: 0 no mismatch, 2 bad usage, 3 a mismatch (or a generator bug), 4 no usable
// Vulkan device.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ps1x/ps1x_compile.h"
#include "ps1x/ps1x_fuzz.h"
#include "ps1x/ps1x_run.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/device_option.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

struct FuzzCommandOptions {
  uint64_t count = 100;
  uint64_t seed = 1;
  std::string precision = "fixed8,fixed12,clamp,float";
  std::string device;
  std::string out;
  int jobs = 1;
  double time_limit = 0;
  int variants = 1;
  std::string versions = "1.0-1.4";
  int size = 8;
  int linear_percent = 0;
  bool no_reduce = false;
  bool quiet = false;
};

bool ParseVersions(const std::string& text, int* lo, int* hi) {
  auto code = [](const std::string& v) -> int {
    if (v.size() == 3 && v[0] == '1' && v[1] == '.' && v[2] >= '0' && v[2] <= '4')
      return 10 + (v[2] - '0');
    return -1;
  };
  const size_t dash = text.find('-');
  *lo = code(text.substr(0, dash));
  *hi = dash == std::string::npos ? *lo : code(text.substr(dash + 1));
  return *lo > 0 && *hi >= *lo;
}

int FuzzCommand(const FuzzCommandOptions& o) {
  FuzzOptions c;
  c.count = o.count;
  c.seed = o.seed;
  c.precisions.clear();
  std::stringstream list(o.precision);
  for (std::string p; std::getline(list, p, ',');) {
    if (p.empty()) continue;
    if (!ResolvePrecision(p, 11)) {
      if (std::string why; !ResolvePrecision(p, 14, &why)) {
        std::fprintf(stderr, "ps1x: error: --precision: '%s': %s\n", p.c_str(), why.c_str());
        return kExitUsage;
      }
    }
    c.precisions.push_back(p);
  }
  if (c.precisions.empty()) {
    std::fprintf(stderr, "ps1x: error: --precision: give at least one profile\n");
    return kExitUsage;
  }
  if (!ParseVersions(o.versions, &c.min_version, &c.max_version)) {
    std::fprintf(stderr,
                 "ps1x: error: --versions: expected 1.X or 1.X-1.Y with X, Y in 0..4, got '%s'\n",
                 o.versions.c_str());
    return kExitUsage;
  }
  c.out_dir = o.out;
  c.jobs = o.jobs;
  c.time_limit_s = o.time_limit;
  c.variants = o.variants;
  c.reduce = !o.no_reduce;
  c.width = c.height = o.size;
  c.linear_percent = o.linear_percent;
  if (!o.quiet)
    c.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  if (int rc = ApplyDeviceOptionOrFail(o.device)) return rc;
  // Without a usable device the campaign stops at its first check with kNoDevice.
  RunStatus device_status = RunStatus::kOk;
  std::string device_error;
  Device* device = ProcessDevice(&device_status, &device_error);
  const FuzzResult result = RunFuzzCampaign(c, device);
  if (result.status == RunStatus::kInvalidInput) return Fail(kExitUsage, result.error);
  const int rc = result.status == RunStatus::kOk         ? kExitOk
                 : result.status == RunStatus::kNoDevice ? kExitNoDevice
                                                         : kExitCheckFailed;
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(result.summary_json);
  summary["device_info"] = DeviceJson();
  if (summary.contains("device") && summary["device"].get<std::string>().empty())
    summary["device"] = DeviceText();
  std::printf(
      "%s\n",
      summary.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
  if (rc == 4) std::fprintf(stderr, "ps1x: error: no usable Vulkan device\n");
  if (!o.quiet && rc != 4)
    std::fprintf(stderr,
                 "ps1x fuzz: %s programs in %.1f s (%.2f/s), %s mismatched, %s variant failures, "
                 "%s generator bugs on %s\n",
                 summary["programs"].dump().c_str(), summary["elapsed_s"].get<double>(),
                 summary["programs_per_s"].get<double>(), summary["mismatched"].dump().c_str(),
                 summary["variant_failures"].dump().c_str(),
                 summary["generator_bugs"].dump().c_str(),
                 summary["device"].get<std::string>().c_str());
  return rc;
}

}  // namespace

Action AddFuzzCommand(CLI::App& root) {
  auto o = std::make_shared<FuzzCommandOptions>();
  CLI::App* sub = root.add_subcommand(
      "fuzz", "cross-check random valid ps.1.x programs on the device and reduce each failure");
  sub->add_option("--count", o->count, "number of programs (default 100)")
      ->check(CLI::Range(uint64_t(1), uint64_t(100000000)));
  sub->add_option("--seed", o->seed, "seed: the same seed gives the same programs (default 1)");
  sub->add_option("--precision", o->precision,
                  "comma-separated profiles (default fixed8,fixed12,clamp,float)");
  AddDeviceOption(sub, &o->device);
  sub->add_option("--out", o->out,
                  "write each failing case, reduced, as NAME.psh, NAME.json and NAME.txt here");
  sub->add_option("--jobs", o->jobs, "worker threads (device calls are serialized; default 1)")
      ->check(CLI::Range(1, 64));
  sub->add_option("--time-limit", o->time_limit,
                  "stop starting programs after this many seconds (0: no limit)")
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--variants", o->variants,
                  "metamorphic variants per program in the quantized profiles (default 1)")
      ->check(CLI::Range(0, 16));
  sub->add_option("--versions", o->versions,
                  "versions to generate, 1.X or 1.X-1.Y (default 1.0-1.4)");
  sub->add_option("--size", o->size, "framebuffer edge of every scene (default 8)")
      ->check(CLI::Range(1, 256));
  sub->add_option("--linear-percent", o->linear_percent,
                  "percent of sampled stages with linear filtering (default 0: point)")
      ->check(CLI::Range(0, 100));
  sub->add_flag("--no-reduce", o->no_reduce, "write failing cases as found, without reduction");
  sub->add_flag("--quiet", o->quiet, "no progress lines on standard error");
  return [o] { return FuzzCommand(*o); };
}

}  // namespace ps1x::cli
