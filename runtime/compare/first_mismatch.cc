#include "runtime/compare/first_mismatch.h"

#include <utility>

#include "frontend/ir/printer.h"

namespace ps1x::compare {
namespace {

bool Exact(const NumericModel& m) {
  return m.clamp_range || m.quantizes();
}

}  // namespace

std::vector<TraceLine> GpuTraceLines(const scene::LoadedScene& scene, const GpuTrace& trace) {
  std::vector<TraceLine> lines;
  const auto& insts = scene.program.instructions;
  for (size_t i = 0; i < trace.steps.size() && i < insts.size(); ++i) {
    const ir::Instruction& inst = insts[i];
    TraceLine l;
    l.index = i;
    if (scene.shader_file && !inst.span.empty())
      l.line = int(scene.shader_file->Locate(inst.span.begin).line);
    l.instruction = ir::PrintInstruction(inst);
    if (inst.has_dst) {
      l.destination = ir::PrintRegister(inst.dst.reg);
      if (const tex::Float4* v = trace.steps[i].registers.Find(inst.dst.reg)) l.value = *v;
    }
    lines.push_back(std::move(l));
  }
  return lines;
}

void ExplainFirstMismatch(const scene::LoadedScene& scene, const NumericModel& model,
                          const GpuRunner& gpu, const GpuRequest& request,
                          const interp::Inputs& captured, const std::array<uint8_t, 4>& gpu_rgba8,
                          const std::string& shader, FirstMismatch* fm) {
  const int x = fm->pixel.x, y = fm->pixel.y;
  Result<std::vector<TraceLine>> reference_trace = ReferenceTrace(scene, model, captured, x, y);
  if (!reference_trace) {
    fm->divergence = "the reference trace failed: " + reference_trace.error().message;
    return;
  }
  fm->reference_trace = std::move(*reference_trace);
  interp::Trace reference;
  std::string error = interp::TracePixel(scene.program, model, captured, x, y, &reference);
  if (!error.empty()) {
    fm->divergence = "the reference trace failed: " + error;
    return;
  }
  const std::string filtering =
      fm->kind == MismatchKind::kFiltering
          ? "; the pixel matches when the filter weights or the filter mode change, so the "
            "difference lies in a linear-filtered texture fetch"
          : "";
  const std::string shown =
      "; the reference trace for this pixel (on the captured inputs) is shown";

  GpuRequest traced = request;
  traced.capture_inputs = false;
  traced.trace = true;
  traced.trace_x = x;
  traced.trace_y = y;
  Result<GpuRun> ran = gpu(traced);
  if (!ran) {
    fm->divergence = "the traced GPU draw failed (" + ran.error().message + ")" + filtering + shown;
    return;
  }
  const GpuRun& run = *ran;
  if (!run.trace) {
    fm->divergence =
        "the GPU's registers could not be traced (" +
        (run.trace_error.empty() ? std::string("the GPU runner does not trace") : run.trace_error) +
        ")" + filtering + shown;
    return;
  }
  fm->gpu_trace = GpuTraceLines(scene, *run.trace);
  std::string reproduced;
  const size_t i = size_t(y) * size_t(scene.scene.width) + size_t(x);
  if (i < run.frame.rgba8.size() && run.frame.rgba8[i] != gpu_rgba8)
    reproduced = "; note: the traced draw gave this pixel a different colour than the checked draw";
  fm->first_divergence =
      FindDivergence(scene.program, scene.shader_file.get(), reference, *run.trace, Exact(model));
  if (fm->first_divergence) {
    fm->divergence = DescribeDivergence(*fm->first_divergence, shader) + filtering + reproduced;
  } else {
    fm->divergence =
        "the GPU's traced registers agree with the reference at every instruction, so the "
        "difference arises outside the traced state (the render target or the depth and "
        "stencil attachments)" +
        filtering + reproduced;
  }
}

}  // namespace ps1x::compare
