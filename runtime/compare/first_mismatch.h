// The explanation of a check's first mismatching pixel: the reference's trace, and the GPU's
// trace from one more draw of the traced variant with the same inputs and variant, compared
// instruction by instruction (divergence.h).
#pragma once

#include <string>

#include "runtime/compare/cross_check.h"

namespace ps1x::compare {

/// Fills fm->reference_trace, fm->gpu_trace, fm->first_divergence and fm->divergence for
/// the pixel fm->pixel. `request` is the check's GPU request (scene, model, stages);
/// `captured` the interpreter inputs built from the GPU's captured inputs; `gpu_rgba8` the
/// untraced draw's value at the pixel (the traced draw must reproduce it).
void ExplainFirstMismatch(const scene::LoadedScene& scene, const NumericModel& model,
                          const GpuRunner& gpu, const GpuRequest& request,
                          const interp::Inputs& captured, const std::array<uint8_t, 4>& gpu_rgba8,
                          const std::string& shader, FirstMismatch* fm);

/// The GPU trace as trace lines (the destination register after each instruction).
std::vector<TraceLine> GpuTraceLines(const scene::LoadedScene& scene, const GpuTrace& trace);

}  // namespace ps1x::compare
