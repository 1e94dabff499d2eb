// <ps1x/ps1x_fuzz.h>: the fuzz campaign of runtime/fuzz on a ps1x::Device.
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "frontend/semantics/numeric_model.h"
#include "ps1x/ps1x_fuzz.h"
#include "runtime/api/internal.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/fuzz/campaign.h"

namespace ps1x {
namespace {

// The sentence that rejects `o`, or "".
std::string OptionsError(const FuzzOptions& o) {
  if (o.count < 1 || o.count > 100000000) return "the count must be 1 to 100000000 programs";
  if (o.precisions.empty()) return "give at least one precision";
  for (const std::string& p : o.precisions) {
    if (ResolveNumericModel(p, 11)) continue;
    if (Result<NumericModel> model = ResolveNumericModel(p, 14); !model)
      return "invalid precision '" + p + "': " + model.error().message;
  }
  if (o.jobs < 1 || o.jobs > 64) return "the jobs must be 1 to 64 threads";
  if (!(o.time_limit_s >= 0) || !std::isfinite(o.time_limit_s))
    return "the time limit must be a number of seconds, 0 or more";
  if (o.variants < 0 || o.variants > 16) return "the variants must be 0 to 16 per program";
  if (o.reduce_budget < 1) return "the reduction budget must be at least 1 check";
  if (o.min_version < 10 || o.max_version > 14 || o.min_version > o.max_version)
    return "the versions must be a range within 10 (ps.1.0) to 14 (ps.1.4)";
  if (o.width < 1 || o.width > 256 || o.height < 1 || o.height > 256)
    return "the framebuffer must be 1 to 256 pixels each way";
  if (o.linear_percent < 0 || o.linear_percent > 100)
    return "the linear filtering share must be 0 to 100 percent";
  return "";
}

FuzzResult Fail(RunStatus status, std::string error) {
  FuzzResult r;
  r.status = status;
  r.error = std::move(error);
  return r;
}

FuzzResult RunCampaignUnguarded(const FuzzOptions& o, Device* device) {
  if (std::string why = OptionsError(o); !why.empty()) return Fail(RunStatus::kInvalidInput, why);
  fuzz::CampaignOptions c;
  c.count = o.count;
  c.seed = o.seed;
  c.profiles = o.precisions;
  c.out_dir = o.out_dir;
  c.jobs = o.jobs;
  c.time_limit_s = o.time_limit_s;
  c.variants = o.variants;
  c.reduce = o.reduce;
  c.reduce_budget = o.reduce_budget;
  c.generator.min_version = o.min_version;
  c.generator.max_version = o.max_version;
  c.generator.width = o.width;
  c.generator.height = o.height;
  c.generator.linear_percent = o.linear_percent;
  c.progress = o.progress;
  compare::GpuRunner gpu;
  if (device != nullptr && device->context)
    gpu = [device,
           run = compare::VulkanRunner(device->context.get())](const compare::GpuRequest& request) {
      std::lock_guard<std::mutex> lock(device->mutex);  // other calls on the device wait
      return run(request);
    };
  else
    gpu = [](const compare::GpuRequest&) -> Result<compare::GpuRun> {
      return Error{ErrorKind::kNoDevice, "no usable Vulkan device"};
    };
  int exit_code = 0;
  const nlohmann::ordered_json summary = fuzz::RunCampaign(c, gpu, &exit_code);

  FuzzResult r;
  r.status = exit_code == 0   ? RunStatus::kOk
             : exit_code == 4 ? RunStatus::kNoDevice
                              : RunStatus::kFailed;
  if (r.status == RunStatus::kNoDevice) r.error = "no usable Vulkan device";
  r.programs = summary.value("programs", uint64_t(0));
  r.mismatched = summary.value("mismatched", uint64_t(0));
  r.variant_failures = summary.value("variant_failures", uint64_t(0));
  r.generator_bugs = summary.value("generator_bugs", uint64_t(0));
  r.scene_errors = summary.value("scene_errors", uint64_t(0));
  r.elapsed_s = summary.value("elapsed_s", 0.0);
  r.programs_per_s = summary.value("programs_per_s", 0.0);
  r.time_limit_reached = summary.value("time_limit_reached", false);
  r.device = summary.value("device", std::string());
  r.summary_json = summary.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  return r;
}

}  // namespace

FuzzResult RunFuzzCampaign(const FuzzOptions& options, Device* device) noexcept {
  return api::Guard([] { return std::string("running a fuzz campaign"); },
                    [&] { return RunCampaignUnguarded(options, device); },
                    [](api::Failure f) { return Fail(RunStatus::kInvalidInput, f.sentence); },
                    [] {
                      FuzzResult r;
                      r.status = RunStatus::kInvalidInput;
                      return r;
                    });
}

}  // namespace ps1x
