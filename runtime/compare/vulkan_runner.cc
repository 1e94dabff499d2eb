#include "runtime/compare/vulkan_runner.h"

#include <optional>
#include <utility>

#include "runtime/compare/scene_draw.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::compare {
namespace {

GpuStatus Fail(const vulkan::Error& e, std::string* error) {
  *error = "vulkan: " + e.message;
  return e.kind == vulkan::ErrorKind::kNoDevice ? GpuStatus::kNoDevice : GpuStatus::kInvalidInput;
}

GpuStatus Run(const GpuRequest& req, GpuRun* out, std::string* error) {
  const scene::LoadedScene& ls = *req.scene;
  std::optional<glsl::TraceOptions> trace;
  if (req.trace) trace = glsl::TraceOptions{uint32_t(req.trace_x), uint32_t(req.trace_y)};
  std::optional<SceneDrawRequest> request =
      MakeSceneDrawRequest(ls, *req.model, req.stages, trace, error);
  if (!request) return GpuStatus::kInvalidInput;
  request->request.capture_inputs = req.capture_inputs;

  auto ctx = ProcessContext();
  if (!ctx) return Fail(ctx.error(), error);
  auto drawn = vulkan::Draw(**ctx, request->request);
  if (!drawn) return Fail(drawn.error(), error);
  vulkan::DrawResult& r = *drawn;

  CopyDrawnFrame(r, request->writes_depth, &out->frame);
  out->inputs.clear();
  for (vulkan::CapturedInput& c : r.inputs) out->inputs.push_back({c.name, std::move(c.values)});
  const vulkan::DeviceInfo& info = (*ctx)->info();
  out->device = vulkan::DescribeDevice(vulkan::ListingOf(info));
  out->notes = std::move(r.notes);
  out->trace.reset();
  out->trace_error.clear();
  if (req.trace)
    out->trace = DecodeGpuTrace(r.storage, ls.program.instructions.size(), &out->trace_error);
  out->covered = std::move(r.covered);
  return GpuStatus::kOk;
}

}  // namespace

GpuRunner VulkanRunner() {
  return &Run;
}

}  // namespace ps1x::compare
