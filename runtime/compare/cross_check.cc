#include "runtime/compare/cross_check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "frontend/ir/printer.h"
#include "runtime/compare/first_mismatch.h"

namespace ps1x::compare {
namespace {

bool Exact(const NumericModel& m) {
  return m.clamp_range || m.quantizes();
}

// Whether the program samples stage `s`: the scene loader's use analysis.
bool AnyLinearStage(const scene::LoadedScene& ls) {
  for (int s = 0; s < tex::kMaxStages; ++s)
    if (ls.use.sampled[size_t(s)] && ls.stages[size_t(s)].texture &&
        ls.stages[size_t(s)].sampler.filter == tex::Filter::kLinear)
      return true;
  return false;
}

tex::StageArray WithLinearAsPoint(const tex::StageArray& stages) {
  tex::StageArray out = stages;
  for (tex::StageState& s : out)
    if (s.sampler.filter == tex::Filter::kLinear) s.sampler.filter = tex::Filter::kPoint;
  return out;
}

// Whether the program samples a cube texture.
bool AnyCubeStage(const scene::LoadedScene& ls) {
  for (int s = 0; s < tex::kMaxStages; ++s)
    if (ls.use.sampled[size_t(s)] && ls.stages[size_t(s)].texture &&
        ls.stages[size_t(s)].texture->type == TextureType::kCube)
      return true;
  return false;
}

// A geometry input captured on the GPU against the reference rasterizer's interpolation, on
// the pixels both cover.
InputDeviation CompareMeshInput(const std::string& name, const std::vector<tex::Float4>& gpu,
                                const std::vector<tex::Float4>& cpu,
                                const std::vector<uint8_t>& gpu_covered,
                                const std::vector<uint8_t>& cpu_covered) {
  InputDeviation d;
  d.name = name;
  const size_t n = std::min({gpu.size(), cpu.size(), gpu_covered.size(), cpu_covered.size()});
  for (size_t i = 0; i < n; ++i) {
    if (!gpu_covered[i] || !cpu_covered[i]) continue;
    ++d.pixels;
    bool differs = false;
    for (int c = 0; c < 4; ++c) {
      const float a = gpu[i][size_t(c)], b = cpu[i][size_t(c)];
      if (std::memcmp(&a, &b, sizeof a) == 0) continue;
      differs = true;
      d.max_abs_diff = std::max(d.max_abs_diff, std::fabs(a - b));
      int32_t ia, ib;
      std::memcpy(&ia, &a, 4);
      std::memcpy(&ib, &b, 4);
      if (ia < 0) ia = int32_t(0x80000000u - uint32_t(ia));
      if (ib < 0) ib = int32_t(0x80000000u - uint32_t(ib));
      const int64_t u = std::abs(int64_t(ia) - int64_t(ib));
      d.max_ulps = std::max<uint32_t>(d.max_ulps, uint32_t(std::min<int64_t>(u, UINT32_MAX)));
    }
    if (differs) ++d.differing;
  }
  return d;
}

bool SameFrame(const interp::Output& a, const interp::Output& b, size_t i, int tolerance) {
  for (int c = 0; c < 4; ++c)
    if (std::abs(int(a.rgba8[i][c]) - int(b.rgba8[i][c])) > tolerance) return false;
  const bool ka = i < a.discarded.size() && a.discarded[i];
  const bool kb = i < b.discarded.size() && b.discarded[i];
  return ka == kb;
}

}  // namespace

int ToleranceFor(const NumericModel& model) {
  return Exact(model) ? 0 : 1;
}

float DepthToleranceFor(const NumericModel& model) {
  return Exact(model) ? 0.0f : 1.0f / 255.0f;
}

const char* MismatchKindName(MismatchKind k) {
  return k == MismatchKind::kFiltering ? "filtering"
         : k == MismatchKind::kCubeTie ? "cube-tie"
                                       : "arithmetic";
}

interp::Inputs InputsFromCapture(const scene::LoadedScene& scene,
                                 const std::vector<CapturedInput>& captured) {
  interp::Inputs in = scene.MakeInputs();
  const size_t n = size_t(scene.scene.width) * size_t(scene.scene.height);
  for (const CapturedInput& c : captured) {
    if (c.values.size() == n && c.name == "fog") in.fog.pixels = c.values;
    if (c.values.size() != n || c.name.size() != 2) continue;
    const int index = c.name[1] - '0';
    if (c.name[0] == 'v' && index >= 0 && index < interp::kNumColors)
      in.colors[size_t(index)].pixels = c.values;
    else if (c.name[0] == 't' && index >= 0 && index < interp::kNumTexcoords)
      in.texcoords[size_t(index)].pixels = c.values;
  }
  return in;
}

Result<std::vector<TraceLine>> ReferenceTrace(const scene::LoadedScene& scene,
                                              const NumericModel& model,
                                              const interp::Inputs& inputs, int x, int y) {
  std::vector<TraceLine> lines;
  interp::Trace trace;
  std::string error = interp::TracePixel(scene.program, model, inputs, x, y, &trace);
  if (!error.empty()) return Error{ErrorKind::kInvalidInput, error};
  for (const interp::TraceStep& step : trace.steps) {
    if (step.index >= scene.program.instructions.size()) continue;
    const ir::Instruction& inst = scene.program.instructions[step.index];
    TraceLine l;
    l.index = step.index;
    if (scene.shader_file && !inst.span.empty())
      l.line = int(scene.shader_file->Locate(inst.span.begin).line);
    l.instruction = ir::PrintInstruction(inst);
    if (inst.has_dst) {
      l.destination = ir::PrintRegister(inst.dst.reg);
      if (const tex::Float4* v = step.registers.Find(inst.dst.reg)) l.value = *v;
    }
    lines.push_back(std::move(l));
  }
  return lines;
}

Status CrossCheck(const scene::LoadedScene& ls, const NumericModel& model, const GpuRunner& gpu,
                  const CheckOptions& options, CheckResult* result) {
  CheckResult& r = *result;
  r = CheckResult{};
  r.scene = ls.scene.path;
  r.precision = Describe(model);
  r.shader = ls.scene.has_shader_source ? "(inline)" : ls.scene.shader_path;
  r.version_code = ls.program.version.code();
  r.width = ls.scene.width;
  r.height = ls.scene.height;
  r.tolerance_8bit = ToleranceFor(model);
  r.depth_tolerance = DepthToleranceFor(model);
  r.linear_filtering = AnyLinearStage(ls);

  // 1. The GPU draw with input capture.
  GpuRequest request;
  request.scene = &ls;
  request.model = &model;
  request.stages = ls.stages;
  request.capture_inputs = true;
  Result<GpuRun> ran = gpu(request);
  if (!ran) return ran.error();
  GpuRun& run = *ran;
  r.device = run.device;
  r.notes = run.notes;
  r.inputs_captured = !run.inputs.empty();

  // 2. The reference on exactly the inputs the fragment shader saw.
  const interp::Inputs captured = InputsFromCapture(ls, run.inputs);
  std::string message = interp::Run(ls.program, model, captured, &r.reference);
  if (!message.empty()) {
    return Error{ErrorKind::kInvalidInput,
                 "the reference interpreter cannot run the shader: " + message};
  }
  const size_t n = size_t(r.width) * size_t(r.height);
  const bool mesh = ls.mesh.has_value();
  if (mesh) {
    if (run.covered.size() != n) {
      return Error{ErrorKind::kInvalidInput,
                   "the GPU draw of the scene's mesh returned no coverage mask"};
    }
    r.has_geometry = true;
    // Pixels the GPU's mesh leaves uncovered show the clear colour on both sides.
    scene::ApplyCoverage(run.covered, ls.scene.clear, &r.reference);
    for (size_t i = 0; i < n; ++i) {
      (run.covered[i] ? r.covered_pixels : r.not_covered_pixels)++;
      if (i < ls.covered.size() && (run.covered[i] != 0) != (ls.covered[i] != 0))
        ++r.coverage_differences;
    }
  }
  r.gpu = std::move(run.frame);
  DiffOptions diff_options{r.tolerance_8bit, r.depth_tolerance};
  Result<DiffResult> diffed = DiffFrames(r.reference, r.gpu, diff_options);
  if (!diffed) return Error{ErrorKind::kInvalidInput, diffed.error().message};
  r.diff = std::move(*diffed);

  // 3. Rasterization: captured inputs against the analytic gradient, and the reference's
  //    output on the analytic inputs against its output on the captured ones.
  for (const CapturedInput& c : run.inputs) {
    if (c.name.size() != 2) continue;
    const int index = c.name[1] - '0';
    const auto& map = c.name[0] == 'v' ? ls.scene.colors : ls.scene.texcoords;
    scene::Input analytic;
    if (auto it = map.find(index); mesh && it != map.end() && it->second.from_geometry) {
      const auto& cpu = c.name[0] == 'v' ? ls.color_pixels[size_t(index) % 2]
                                         : ls.texcoord_pixels[size_t(index) % 6];
      r.inputs.push_back(CompareMeshInput(c.name, c.values, cpu, run.covered, ls.covered));
      continue;
    } else if (it != map.end()) {
      analytic = it->second;
    } else {
      // The defaults the runtime binds for an input the scene leaves out.
      const interp::Inputs defaults;
      const tex::Float4 v =
          c.name[0] == 'v' ? defaults.colors[size_t(index) % 2].value : defaults.texcoords[0].value;
      analytic.top_left = analytic.top_right = analytic.bottom_left = v;
    }
    r.inputs.push_back(CompareInput(c.name, c.values, analytic, r.width, r.height));
  }
  if (options.measure_rasterization && r.inputs_captured) {
    interp::Output analytic_out;
    message = interp::Run(ls.program, model, ls.MakeInputs(), &analytic_out);
    // With geometry the analytic side is the reference rasterizer: its inputs and coverage.
    if (message.empty() && mesh) scene::ApplyCoverage(ls.covered, ls.scene.clear, &analytic_out);
    if (message.empty()) {
      Result<DiffResult> rd = DiffFrames(r.reference, analytic_out, DiffOptions{0, 0.0f});
      if (rd) {
        r.rasterization_pixels = rd->mismatched;
        r.rasterization_max_diff_8bit = rd->max_abs_diff_8bit;
      }
    }
  }

  // 4. Classification of the mismatching pixels.
  r.kinds.assign(r.diff.pixels, MismatchKind::kArithmetic);
  auto reference_with = [&](const NumericModel& m, interp::Output* out) {
    const bool ok =
        interp::Run(ls.program, m, captured, out).empty() && out->rgba8.size() == r.diff.pixels;
    if (ok && mesh) scene::ApplyCoverage(run.covered, ls.scene.clear, out);
    return ok;
  };
  if (options.classify_filtering && AnyCubeStage(ls)) {
    // (c) cube-face ties: the reference with the other tie rule, same GPU frame.
    NumericModel other = model;
    other.filter.cube_ties =
        model.filter.cube_ties == CubeTieRule::kZYX ? CubeTieRule::kXYZ : CubeTieRule::kZYX;
    interp::Output ref_tie;
    if (reference_with(other, &ref_tie)) {
      for (size_t i = 0; i < r.diff.pixels; ++i) {
        if (SameFrame(ref_tie, r.reference, i, 0)) continue;
        ++r.cube_tie_pixels;
        if (r.diff.mismatch_mask[i] && SameFrame(ref_tie, r.gpu, i, r.tolerance_8bit))
          r.kinds[i] = MismatchKind::kCubeTie;
      }
    }
  }
  if (r.diff.mismatched > 0 && r.linear_filtering && options.classify_filtering) {
    // (a) the reference with the other filter arithmetics, same GPU frame.
    std::vector<interp::Output> others;
    for (FilterMath math : {FilterMath::kLavapipe, FilterMath::kFloat, FilterMath::kFixed}) {
      if (math == model.filter.math && math != FilterMath::kFixed) continue;
      NumericModel other = model;
      other.filter.math = math;
      other.filter.subtexel_bits = 8;
      if (other.filter == model.filter) continue;
      interp::Output out;
      if (reference_with(other, &out)) others.push_back(std::move(out));
    }
    // (b) both executions with point sampling.
    GpuRequest point_request = request;
    point_request.stages = WithLinearAsPoint(ls.stages);
    GpuRun point_run;
    interp::Output ref_point;
    Result<GpuRun> point_ran = gpu(point_request);
    bool have_point = point_ran.ok();
    if (have_point) {
      point_run = std::move(*point_ran);
      interp::Inputs point_inputs = InputsFromCapture(ls, point_run.inputs);
      point_inputs.stages = point_request.stages;
      have_point = interp::Run(ls.program, model, point_inputs, &ref_point).empty();
      if (have_point && mesh) scene::ApplyCoverage(point_run.covered, ls.scene.clear, &ref_point);
      have_point = have_point && point_run.frame.rgba8.size() == r.diff.pixels &&
                   ref_point.rgba8.size() == r.diff.pixels;
    }
    for (size_t i = 0; i < r.diff.pixels; ++i) {
      if (!r.diff.mismatch_mask[i] || r.kinds[i] != MismatchKind::kArithmetic) continue;
      bool filtering = std::any_of(others.begin(), others.end(), [&](const interp::Output& o) {
        return SameFrame(o, r.gpu, i, r.tolerance_8bit);
      });
      if (!filtering && have_point)
        filtering = SameFrame(ref_point, point_run.frame, i, r.tolerance_8bit);
      if (filtering) r.kinds[i] = MismatchKind::kFiltering;
    }
  }
  for (size_t i = 0; i < r.diff.pixels; ++i) {
    if (!r.diff.mismatch_mask[i]) continue;
    switch (r.kinds[i]) {
      case MismatchKind::kArithmetic:
        ++r.arithmetic;
        break;
      case MismatchKind::kFiltering:
        ++r.filtering;
        break;
      case MismatchKind::kCubeTie:
        ++r.cube_tie;
        break;
    }
  }

  // 5. The first mismatching pixel with both traces and where they first diverge.
  if (r.diff.first_mismatch) {
    FirstMismatch fm;
    fm.pixel = *r.diff.first_mismatch;
    const size_t i = size_t(fm.pixel.y) * size_t(r.width) + size_t(fm.pixel.x);
    fm.kind = r.kinds[i];
    // The reference trace, and the GPU's from one more draw of the traced variant.
    ExplainFirstMismatch(ls, model, gpu, request, captured, r.gpu.rgba8[i], r.shader, &fm);
    r.first_mismatch = std::move(fm);
  }
  return {};
}

}  // namespace ps1x::compare
