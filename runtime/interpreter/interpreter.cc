#include "runtime/interpreter/interpreter.h"

#include <cmath>

#include "frontend/ir/analysis.h"
#include "frontend/ir/verify.h"
#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/internal.h"
#include "runtime/interpreter/post_shader.h"

namespace ps1x::interp {
namespace detail {

std::string Prepare(const ir::Program& program, const NumericModel& model, const Inputs& in,
                    Prepared* prep) {
  // The executor assumes what ir::Verify checks (registers exist, pairs and texm sequences
  // are complete); a validated program always passes.
  const std::vector<ir::Problem> problems =
      ir::VerifyProgram(program, ir::VerifyLevel::kExecutable);
  if (!problems.empty()) return "the program cannot be executed: " + problems.front().message;
  if (in.width < 1 || in.height < 1) return "the image must be at least 1x1 pixels";
  const size_t count = size_t(in.width) * size_t(in.height);
  for (const PixelInput& p : in.colors)
    if (!p.pixels.empty() && p.pixels.size() != count)
      return "a colour input has " + std::to_string(p.pixels.size()) + " values for " +
             std::to_string(count) + " pixels";
  for (const PixelInput& p : in.texcoords)
    if (!p.pixels.empty() && p.pixels.size() != count)
      return "a texture-coordinate input has " + std::to_string(p.pixels.size()) + " values for " +
             std::to_string(count) + " pixels";
  if (!in.fog.pixels.empty() && in.fog.pixels.size() != count)
    return "the fog input has " + std::to_string(in.fog.pixels.size()) + " values for " +
           std::to_string(count) + " pixels";
  if (std::string post = CheckPostShader(in); !post.empty()) return post;
  prep->program = &program;
  prep->model = &model;
  prep->inputs = &in;
  prep->version = program.version.code();
  Float4 raw[kNumConstants];
  for (int i = 0; i < kNumConstants; ++i) raw[i] = in.constants[i];
  for (const ir::Constant& d : program.defs) raw[d.index] = d.value;  // last def wins
  for (int i = 0; i < kNumConstants; ++i)
    for (int ch = 0; ch < 4; ++ch) prep->constants[i][ch] = sem::LoadConstant(raw[i][ch], model);
  const ir::Access access = ir::Analyze(program);
  prep->writes_depth = access.writes_depth;
  prep->reads_colors = access.reads_colors;
  prep->reads_texcoords = access.reads_texcoords;
  return {};
}

}  // namespace detail

sem::DrawFacts KnownInputs(const Inputs& inputs) {
  auto known = [](const PixelInput& p) -> std::optional<sem::DrawFacts::Value> {
    if (!p.pixels.empty() || p.gradient) return std::nullopt;
    for (float x : p.value)
      if (!std::isfinite(x)) return std::nullopt;
    return p.value;
  };
  sem::DrawFacts facts;
  for (size_t i = 0; i < facts.colors.size(); ++i) facts.colors[i] = known(inputs.colors[i]);
  for (size_t i = 0; i < facts.texcoords.size(); ++i)
    facts.texcoords[i] = known(inputs.texcoords[i]);
  return facts;
}

Float4 Gradient::At(int x, int y, int width, int height) const {
  // float32 throughout, in the documented order (this library is built without contraction).
  const float u = (float(x) + 0.5f) / float(width);
  const float v = (float(y) + 0.5f) / float(height);
  Float4 out;
  for (int c = 0; c < 4; ++c) {
    const float dx = top_right[c] - top_left[c];
    const float dy = bottom_left[c] - top_left[c];
    const float a = u * dx;
    const float b = v * dy;
    const float s = top_left[c] + a;
    out[c] = s + b;
  }
  return out;
}

bool WritesDepth(const ir::Program& program) {
  return ir::WritesDepth(program);
}

std::string Run(const ir::Program& program, const NumericModel& model, const Inputs& inputs,
                Output* out, const Options& options) {
  detail::Prepared prep;
  if (std::string err = detail::Prepare(program, model, inputs, &prep); !err.empty()) {
    *out = Output{};
    return err;
  }
  // Every element is written below; an `out` that already has the size keeps its storage,
  // so a caller that renders repeatedly does not pay for fresh pages each time.
  const size_t count = size_t(inputs.width) * size_t(inputs.height);
  out->width = inputs.width;
  out->height = inputs.height;
  out->color.resize(options.write_color ? count : 0);
  out->rgba8.resize(count);
  out->discarded.resize(count);
  out->depth_written = prep.writes_depth;
  out->depth.resize(prep.writes_depth ? count : 0);
  if (options.engine == Engine::kSimple)
    detail::RunSimple(prep, out, options.threads);
  else
    detail::RunTiled(prep, out, options.threads, options.baseline_simd, options.optimize);
  detail::ApplyPostShader(inputs, out);
  return {};
}

std::string TracePixel(const ir::Program& program, const NumericModel& model, const Inputs& inputs,
                       int x, int y, Trace* trace) {
  *trace = Trace{};
  detail::Prepared prep;
  if (std::string err = detail::Prepare(program, model, inputs, &prep); !err.empty()) return err;
  if (x < 0 || y < 0 || x >= inputs.width || y >= inputs.height)
    return "the traced pixel lies outside the image";
  const size_t pixel = size_t(y) * size_t(inputs.width) + size_t(x);
  detail::TraceSimple(prep, pixel, trace);
  uint8_t discarded = trace->discarded;
  detail::ApplyPostShader(inputs, pixel, &trace->color, &trace->rgba8, &discarded);
  trace->discarded = discarded != 0;
  return {};
}

}  // namespace ps1x::interp
