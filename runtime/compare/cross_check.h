// The GPU-versus-reference cross-check of one scene in one numeric profile.
//
// Both executions see exactly the same inputs: the GPU draw also captures the interpolated
// inputs its fragment shader received (an input-capture pass of the same draw), and the
// reference interpreter is fed those per-pixel arrays. Every pixel is then compared.
//
// Differences are attributed to three causes, each measured on its own:
//
//   rasterization  The captured inputs are compared with the scene's analytic gradient
//                  (scene::Input::At at each pixel centre), and the reference is run a second
//                  time on the analytic inputs: pixels whose output changes are
//                  "rasterization" pixels. They are reported, never counted as mismatches
//                  (the cross-check itself uses the captured inputs).
//   cube-tie       A mismatching pixel whose cube lookup sits on a face tie (two or three
//                  direction components of the same magnitude): the reference is re-run with
//                  the other tie rule (NumericModel::filter.cube_ties) and the pixel matches
//                  the GPU that way. The device then breaks ties by another rule, which the
//                  Vulkan specification allows; `cube_ties=` selects it. Pixels whose
//                  reference output depends on the tie rule at all are counted as
//                  "cube-tie pixels".
//   filtering      A mismatching pixel of a shader that samples a linear-filtered stage is a
//                  "filtering" mismatch when it matches (a) after re-running the reference
//                  with another filter arithmetic (filter=float, filter=fixed with 8
//                  sub-texel bits), or (b) after re-running both executions with every such
//                  stage switched to point sampling. The difference then lies in the texture
//                  unit's filter arithmetic, not in the shader's.
//   arithmetic     Every other mismatching pixel: the two executions computed the shader's
//                  ps.1.x arithmetic differently on identical inputs.
//
// Targets (the numeric model's contract): profiles with a range clamp or a quantization step
// (clamp, fixed8, fixed12, custom ones with range= or step=) must agree exactly; `float` (no
// clamp, no step) within 1 unit of the 8-bit output. Filtering and cube-tie mismatches fail the
// check like arithmetic ones; the classification only says where to look.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "frontend/semantics/numeric_model.h"
#include "frontend/support/result.h"
#include "runtime/compare/diff.h"
#include "runtime/compare/divergence.h"
#include "runtime/compare/gpu_trace.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::compare {

/// One interpolated input as the fragment shader received it.
struct CapturedInput {
  std::string name;                 ///< "v0", "v1", "t0" .. "t5"
  std::vector<tex::Float4> values;  ///< W*H, row 0 first
};

/// What the GPU side is asked to draw: the scene under `model`, with `stages` (the scene's
/// stage state, possibly with filters changed) instead of scene.stages.
struct GpuRequest {
  const scene::LoadedScene* scene = nullptr;
  const NumericModel* model = nullptr;
  tex::StageArray stages{};
  bool capture_inputs = true;
  /// Also trace pixel (trace_x, trace_y): draw the traced variant and return its registers
  /// after each instruction in GpuRun::trace.
  bool trace = false;
  int trace_x = 0;
  int trace_y = 0;
};

struct GpuRun {
  interp::Output frame;               ///< colour, rgba8, discard mask, depth
  std::vector<CapturedInput> inputs;  ///< every input the shader reads, when captured
  std::string device;                 ///< the device's name
  std::vector<std::string> notes;     ///< runtime notes (substituted border colours, ...)
  /// Scenes with geometry: W*H, 1 where the GPU's mesh covers the pixel; empty for the quad.
  std::vector<uint8_t> covered;
  /// When the request traces: the GPU's trace, or why there is none (a runner that cannot
  /// trace leaves both empty).
  std::optional<GpuTrace> trace;
  std::string trace_error;
};

/// Draws a request. On failure an error with a one-sentence message: ErrorKind::kNoDevice when
/// there is no usable device (CLI exit code 4), another kind when the scene cannot be drawn
/// (CLI exit code 1).
using GpuRunner = std::function<Result<GpuRun>(const GpuRequest&)>;

/// Per-channel 8-bit tolerance of a profile: 0 when it clamps or quantizes, else 1.
int ToleranceFor(const NumericModel& model);
/// Depth tolerance: 0 when the profile clamps or quantizes, else 1/255.
float DepthToleranceFor(const NumericModel& model);

enum class MismatchKind { kArithmetic, kFiltering, kCubeTie };
const char* MismatchKindName(MismatchKind k);  ///< "arithmetic", "filtering", "cube-tie"

/// One line of the reference's single-pixel trace.
struct TraceLine {
  size_t index = 0;         ///< instruction index in the program
  int line = 0;             ///< 1-based line in the shader source (0 when unknown)
  std::string instruction;  ///< canonical text (ir::PrintInstruction)
  std::string destination;  ///< "r0", "t1" or "" (no destination)
  tex::Float4 value{};      ///< the whole destination register after the instruction
};

/// The first mismatching pixel, explained as far as the two executions allow.
struct FirstMismatch {
  PixelPair pixel;
  MismatchKind kind = MismatchKind::kArithmetic;
  std::vector<TraceLine> reference_trace;  ///< the reference's registers after each instruction
  /// Where the executions first diverge, or what could not be determined about it.
  std::string divergence;
  /// The first diverging instruction, when both traces were obtained and they differ.
  std::optional<Divergence> first_divergence;
  /// The GPU's registers after each instruction (the traced variant), same shape as
  /// reference_trace; empty when the GPU could not be traced.
  std::vector<TraceLine> gpu_trace;
};

struct CheckResult {
  std::string scene;      ///< the scene path as given
  std::string precision;  ///< Describe(model)
  std::string device;
  std::string shader;  ///< the shader's file name, or "(inline)"
  int version_code = 11;
  int width = 0;
  int height = 0;
  int tolerance_8bit = 0;
  float depth_tolerance = 0;

  DiffResult diff;        ///< GPU against the reference fed the captured inputs
  size_t arithmetic = 0;  ///< mismatching pixels classified arithmetic
  size_t filtering = 0;   ///< mismatching pixels classified filtering
  size_t cube_tie = 0;    ///< mismatching pixels classified cube-tie
  /// Pixels whose reference output changes with the other cube-face tie rule (reported,
  /// whether or not they mismatch).
  size_t cube_tie_pixels = 0;
  std::vector<MismatchKind> kinds;  ///< W*H; meaningful where diff.mismatch_mask is set

  bool inputs_captured = false;
  std::vector<InputDeviation> inputs;  ///< captured against analytic, per input read
  size_t rasterization_pixels = 0;     ///< reference output changes with analytic inputs
  int rasterization_max_diff_8bit = 0;
  bool linear_filtering = false;  ///< the shader samples a linear-filtered stage
  /// Scenes with geometry. Pixels the GPU's mesh does not cover keep the clear colour on both
  /// sides (they are "not covered" and never mismatch); pixels where the GPU's coverage and
  /// the reference rasterizer's differ are rasterization differences, reported, never failing.
  bool has_geometry = false;
  size_t covered_pixels = 0;        ///< covered on the GPU
  size_t not_covered_pixels = 0;    ///< not covered on the GPU
  size_t coverage_differences = 0;  ///< GPU coverage != reference rasterizer coverage
  std::vector<std::string> notes;

  std::optional<FirstMismatch> first_mismatch;

  interp::Output reference;  ///< the reference on the captured inputs
  interp::Output gpu;

  bool passed() const { return diff.mismatched == 0; }
};

struct CheckOptions {
  /// Also run the reference on the analytic inputs to count rasterization pixels.
  bool measure_rasterization = true;
  /// Re-run with point sampling / other filter arithmetic to classify filtering mismatches,
  /// and with the other cube-face tie rule to find tie pixels.
  bool classify_filtering = true;
};

/// Runs the cross-check. Succeeds with `result` filled (passed or not), or fails with the GPU
/// runner's error (ErrorKind::kNoDevice when there is no device) or an
/// ErrorKind::kInvalidInput error (also for a reference that cannot run).
Status CrossCheck(const scene::LoadedScene& scene, const NumericModel& model, const GpuRunner& gpu,
                  const CheckOptions& options, CheckResult* result);

/// Builds the interpreter's inputs for `scene` with the captured arrays in place of the
/// scene's own (inputs not captured keep the scene's values). The result points into
/// `captured`.
interp::Inputs InputsFromCapture(const scene::LoadedScene& scene,
                                 const std::vector<CapturedInput>& captured);

/// The reference trace of pixel (x, y), one line per instruction.
Result<std::vector<TraceLine>> ReferenceTrace(const scene::LoadedScene& scene,
                                              const NumericModel& model,
                                              const interp::Inputs& inputs, int x, int y);

}  // namespace ps1x::compare
