#include "runtime/pow/optimize.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "frontend/frontend.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/pow/emit.h"

namespace ps1x::pow {
namespace {

constexpr int kCodes = 256;

// The program x^n with x = v0 for one table, compiled once; its two `def`s are rewritten per
// candidate.
struct Harness {
  ir::Program program;
  const NumericModel* model = nullptr;
  double n = 0;
  interp::Inputs inputs;
  std::vector<tex::Float4> x;

  Harness() : x(kCodes) {
    for (int c = 0; c < kCodes; ++c) {
      float v = static_cast<float>(c) / 255.0f;
      x[c] = {v, v, v, v};
    }
    inputs.width = kCodes;
    inputs.height = 1;
    inputs.colors[0].pixels = x;
  }

  // Max |r0.r - (c/255)^n| over the codes; the constants are set as `def` would print them.
  bool Measure(double a, double b, Candidate* out) {
    float fa = static_cast<float>(std::strtod(FormatConstant(a).c_str(), nullptr));
    float fb = static_cast<float>(std::strtod(FormatConstant(b).c_str(), nullptr));
    program.defs[0].value = {fa, fa, fa, fa};
    program.defs[1].value = {fb, fb, fb, fb};
    interp::Output result;
    interp::Options options;
    options.threads = 1;
    if (!interp::Run(program, *model, inputs, &result, options).empty()) return false;
    out->a_prime = fa;
    out->b_prime = fb;
    out->measured_error = -1;
    for (int c = 0; c < kCodes; ++c) {
      double e = std::fabs(static_cast<double>(result.color[c][0]) - std::pow(c / 255.0, n));
      if (!(e <= out->measured_error)) {  // also catches NaN
        out->measured_error = std::isnan(e) ? INFINITY : e;
        out->worst_code = c;
      }
    }
    return true;
  }
};

}  // namespace

Result<OptimizeResult> OptimizeConstants(const OptimizeRequest& req) {
  OptimizeResult res;
  Result<NumericModel> model = ResolveNumericModel(req.precision, req.version_code);
  if (!model) return model.error();
  res.model = *model;
  Result<PowerFit> fit = FitPower(req.n, req.m);
  if (!fit) return fit.error();
  res.fit = *fit;

  const MultiplierTable start = req.table ? *req.table : DefaultTable(req.m);
  const int v = req.version_code;
  // Candidate tables: the starting one, every uniform table, and every table one entry away
  // from the starting one; EmitPowerShader keeps those whose chain and range admit n.
  std::vector<MultiplierTable> tables{start};
  const int lo_shift = v >= 14 ? -3 : -1, hi_shift = MaxShift(v);
  for (int s = lo_shift; s <= hi_shift; ++s) tables.push_back(UniformTable(req.m, s));
  for (size_t i = 0; i < start.shifts.size(); ++i)
    for (int s = lo_shift; s <= hi_shift; ++s) {
      MultiplierTable t = start;
      t.shifts[i] = s;
      tables.push_back(t);
    }

  res.grid_step = model->quantize_constants && model->scale > 0 ? 1.0 / model->scale : 1.0 / 4096;
  const int w = std::clamp(req.window, 0, 64);
  bool have_best = false;
  std::vector<MultiplierTable> seen;
  for (size_t ti = 0; ti < tables.size(); ++ti) {
    const MultiplierTable& t = tables[ti];
    if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
    seen.push_back(t);
    EmitRequest er;
    er.version_code = v;
    er.m = req.m;
    er.n = req.n;
    er.input = Operand{'v', 0, 0};
    er.table = t;
    Result<EmittedShader> shader = EmitPowerShader(er);
    if (!shader) {
      if (ti == 0) return shader.error();
      continue;
    }
    SourceFile file("pow.psh", shader->text);
    FrontendResult compiled = CompileText(file);
    if (!compiled.program || compiled.program->defs.size() != 2)
      return Error{ErrorKind::kInternal,
                   "the emitted program does not compile: " + compiled.diagnostics.Format(file)};
    Harness h;
    h.program = std::move(*compiled.program);
    h.model = &res.model;
    h.n = req.n;

    Candidate c;
    c.table = t;
    if (ti == 0) {
      if (!h.Measure(shader->a_prime, shader->b_prime, &c))
        return Error{ErrorKind::kInternal,
                     "the reference interpreter cannot run the emitted program"};
      ++res.programs_run;
      res.emitted = c;
      res.best = c;
      have_best = true;
    }
    const double step = res.grid_step;
    const double a0 = std::round(shader->a_prime / step) * step;
    const double b0 = std::round(shader->b_prime / step) * step;
    for (int da = -w; da <= w; ++da)
      for (int db = -w; db <= w; ++db) {
        double a = a0 + da * step, b = b0 + db * step;
        if (std::fabs(a) > 1.0 || std::fabs(b) > 1.0) continue;
        if (!h.Measure(a, b, &c)) continue;
        ++res.programs_run;
        if (!have_best || c.measured_error < res.best.measured_error) {
          res.best = c;
          have_best = true;
        }
      }
  }

  EmitRequest best;
  best.version_code = v;
  best.m = req.m;
  best.n = req.n;
  best.input = Operand{'v', 0, 0};
  best.table = res.best.table;
  best.constants = std::array<double, 2>{res.best.a_prime, res.best.b_prime};
  Result<EmittedShader> text = EmitPowerShader(best);
  if (!text) return text.error();
  res.best_text = text->text;
  return res;
}

}  // namespace ps1x::pow
