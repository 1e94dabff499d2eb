#include "runtime/compare/vulkan_runner.h"

#include <optional>
#include <utility>

#include "runtime/vulkan/context.h"
#include "runtime/vulkan/scene_draw.h"

namespace ps1x::compare {
namespace {

Result<GpuRun> Run(vulkan::Context* given, const GpuRequest& req) {
  vulkan::Context* context = given;
  if (context == nullptr) {
    auto ctx = vulkan::ProcessContext();
    if (!ctx) return Error{ctx.error().kind, "vulkan: " + ctx.error().message};
    context = *ctx;
  }
  const scene::LoadedScene& ls = *req.scene;
  vulkan::SceneDrawOptions options;
  options.stages = &req.stages;
  if (req.trace) options.trace = glsl::TraceOptions{uint32_t(req.trace_x), uint32_t(req.trace_y)};
  options.capture_inputs = req.capture_inputs;
  auto drawn = vulkan::DrawScene(*context, ls, *req.model, options);
  if (!drawn) return drawn.error();
  vulkan::SceneDrawn& r = *drawn;

  GpuRun run;
  run.frame = InterpreterFrame(std::move(r.frame));
  run.inputs.clear();
  for (vulkan::CapturedInput& c : r.inputs) run.inputs.push_back({c.name, std::move(c.values)});
  run.device = vulkan::DescribeDevice(vulkan::ListingOf(context->info()));
  run.notes = std::move(r.notes);
  run.trace.reset();
  run.trace_error.clear();
  if (req.trace) {
    Result<GpuTrace> trace = DecodeGpuTrace(r.storage, ls.program.instructions.size());
    if (trace)
      run.trace = std::move(*trace);
    else
      run.trace_error = trace.error().message;
  }
  run.covered = std::move(r.covered);
  return run;
}

}  // namespace

interp::Output InterpreterFrame(vulkan::DrawnFrame frame) {
  const size_t pixels = size_t(frame.width) * frame.height;
  interp::Output out;
  out.width = int(frame.width);
  out.height = int(frame.height);
  out.rgba8.resize(pixels);
  out.color.resize(pixels);
  out.discarded.assign(pixels, 0);
  for (size_t p = 0; p < pixels; ++p) {
    for (size_t c = 0; c < 4; ++c) {
      out.rgba8[p][c] = frame.rgba8[p * 4 + c];
      out.color[p][c] = float(frame.rgba8[p * 4 + c]) / 255.0f;
    }
    if (!frame.discarded.empty()) out.discarded[p] = frame.discarded[p];
  }
  out.depth_written = frame.writes_depth;
  out.depth = std::move(frame.depth);
  return out;
}

GpuRunner VulkanRunner(vulkan::Context* context) {
  return [context](const GpuRequest& req) { return Run(context, req); };
}

}  // namespace ps1x::compare
