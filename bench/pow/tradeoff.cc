// x^n on ps.1.x: error against cost of the ways to compute it, in one run.
//
// Methods, for each exponent n:
//   chapter m=M   max(A'x + B', 0)^M with the `_x4` multiplier table (runtime/pow fit + emit),
//                 ps.1.1, x in v0; M = 2 ... 32; (n, M) pairs outside the table are listed as
//                 skipped with the emitter's reason;
//   successive    integer n only: the shortest addition chain of `mul`s whose registers fit
//                 (ps.1.1: r0, r1 and x in v0; beyond 8 instructions ps.1.4 in two phases,
//                 x from t0 through texcrd, the colour channels only, as ps.1.4 temporaries
//                 lose alpha at the phase marker);
//   LUT 8-bit /   a 256-entry 1D texture of (i/255)^n (rgba8 codes round(255 y), or 16-bit
//   LUT 16-bit    l16 codes round(65535 y) decoded to float), linear filter, clamp, sampled by
//                 ps.1.4 `texld r0, t0` at u = (255 x + 0.5) / 256 (texel i is centred on
//                 x = i/255; the affine map is the vertex stage's work and costs no slot);
//   GLSL pow      pow(x, n) in float32 GLSL, drawn as raw SPIR-V: the ground truth and the
//                 time base.
//
// Columns: instruction slots (arithmetic + texture, a co-issued pair counts once), texture
// stages, the maximal |error| in ideal math (the program's own operations in double, only
// `_sat` clamping; texture entries as stored), the maximal |error| on the reference
// interpreter under `fixed8` and `fixed12` over the 256 input codes x = c/255 against exact
// (c/255)^n, and the lavapipe frame time at SIZE x SIZE as a ratio to the GLSL pow shader of
// the same n (ps.1.x methods translated in the `float` and in the `fixed8` profile).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "backend/glsl/numeric_helpers.h"
#include "backend/spirv/compiler.h"
#include "bench/gpu/shader_bench.h"
#include "bench/pow/addition_chain.h"
#include "bench/pow/ideal_eval.h"
#include "bench/pow/plot.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/pow/emit.h"
#include "runtime/pow/fit.h"
#include "runtime/vulkan/reflection_request.h"

namespace ps1x::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kCodes = 256;

enum class InputKind : uint8_t {
  kColor,   ///< v0 = (x, x, x, x)
  kCoord,   ///< t0 = (x, x, x, 1), read by texcrd
  kLut,     ///< t0 = ((255 x + 0.5) / 256, 0, 0, 1), sampled from the 1D table in stage 0
  kGlslPow  ///< the GLSL pow shader: v0 = (x, x, x, x)
};

struct Row {
  double n = 0;
  MethodKind kind = MethodKind::kChapter;
  std::string method;   ///< "chapter m=4"
  std::string detail;   ///< version, table, chain
  std::string skipped;  ///< why the method does not apply to n (empty when it does)
  std::string text;     ///< the ps.1.x program
  InputKind input = InputKind::kColor;
  int m = 0;
  std::shared_ptr<const tex::Texture> lut;
  std::vector<double> lut_values;  ///< entries as stored, exactly decoded
  int arith = 0, tex = 0, stages = 0;
  double ideal = kNaN, fixed8 = kNaN, fixed12 = kNaN;
  std::vector<double> ms_float, ms_fixed8;
  double check = kNaN;  ///< chapter: |dense evaluation - pow::MaxAbsError|
};

std::string Sci(double v) {
  if (std::isnan(v)) return "—";
  char buf[32];
  if (v == 0) return "0";
  std::snprintf(buf, sizeof buf, "%.2e", v);
  return buf;
}

std::string Fixed(double v, int digits) {
  if (std::isnan(v)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double Min(const std::vector<double>& v) {
  return v.empty() ? 0 : *std::min_element(v.begin(), v.end());
}

std::string ExponentText(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", n);
  return buf;
}

// Slots of a program: texture and arithmetic, the second half of a co-issued pair free.
void CountSlots(const ir::Program& p, Row* row) {
  row->arith = row->tex = 0;
  for (const ir::Instruction& ins : p.instructions) {
    if (ins.coissue) continue;
    const ir::SlotCost c = ir::SlotCostOf(ins.op, p.version.code());
    row->arith += c.arith;
    row->tex += c.texture;
  }
}

// The 1D table of (i/255)^n with `bits`-bit UNORM entries.
void BuildLut(double n, int bits, Row* row) {
  const double levels = bits == 8 ? 255.0 : 65535.0;
  std::vector<double> codes;
  row->lut_values.clear();
  for (int i = 0; i < kCodes; ++i) {
    const double y = std::pow(i / 255.0, n);
    const double k = std::round(y * levels);
    row->lut_values.push_back(k / levels);
    if (bits == 8) {
      codes.insert(codes.end(), {k, k, k, 255.0});
    } else {
      codes.push_back(k);
    }
  }
  auto t = tex::MakeTexture(TextureType::k1d, kCodes, 1, 1,
                            bits == 8 ? tex::TexelFormat::kRgba8 : tex::TexelFormat::kL16,
                            std::move(codes));
  if (t) row->lut = std::make_shared<const tex::Texture>(std::move(*t));
}

// Ideal-math value of a LUT row: the linear filter between the entries, exact weights.
double LutIdeal(const Row& row, double x) {
  const double s = 255.0 * x;  // = u * 256 - 0.5
  const int i0 = std::clamp(int(std::floor(s)), 0, kCodes - 1);
  const int i1 = std::min(i0 + 1, kCodes - 1);
  const double w = std::clamp(s - i0, 0.0, 1.0);
  return (1 - w) * row.lut_values[size_t(i0)] + w * row.lut_values[size_t(i1)];
}

// Max |f(x) - x^n| over a dense grid of [0, 1] (2^18 intervals, both ends included).
double DenseMaxError(const std::function<double(double)>& f, double n) {
  const int steps = 1 << 18;
  double worst = 0;
  for (int i = 0; i <= steps; ++i) {
    const double x = double(i) / steps;
    worst = std::max(worst, std::abs(f(x) - std::pow(x, n)));
  }
  return worst;
}

tex::StageArray Stages(const Row& row) {
  tex::StageArray stages{};
  if (row.lut) {
    stages[0].texture = row.lut;
    stages[0].sampler.filter = tex::Filter::kLinear;
    stages[0].sampler.SetAddress(tex::AddressMode::kClamp);
  }
  return stages;
}

vulkan::Float4 InputAt(InputKind kind, float x) {
  switch (kind) {
    case InputKind::kColor:
    case InputKind::kGlslPow:
      return {x, x, x, x};
    case InputKind::kCoord:
      return {x, x, x, 1};
    case InputKind::kLut:
      return {(255.0f * x + 0.5f) / 256.0f, 0, 0, 1};
  }
  return {};
}

// Max |r0.r - (c/255)^n| over the 256 codes on the reference interpreter.
double InterpreterError(const Row& row, const ir::Program& program, const char* profile,
                        std::string* error) {
  Result<NumericModel> model = ResolveNumericModel(profile, program.version.code());
  if (!model) {
    *error = model.error().message;
    return kNaN;
  }
  std::vector<tex::Float4> values;
  for (int c = 0; c < kCodes; ++c) {
    // Exact values: c/255 as the nearest float; (c + 0.5)/256 is exact.
    const float x = float(c) / 255.0f;
    values.push_back(row.input == InputKind::kLut ? tex::Float4{float((c + 0.5) / 256.0), 0, 0, 1}
                                                  : InputAt(row.input, x));
  }
  interp::Inputs in;
  in.width = kCodes;
  in.height = 1;
  if (row.input == InputKind::kColor)
    in.colors[0].pixels = values;
  else
    in.texcoords[0].pixels = values;
  in.stages = Stages(row);
  interp::Output out;
  *error = interp::Run(program, *model, in, &out);
  if (!error->empty()) return kNaN;
  double worst = 0;
  for (int c = 0; c < kCodes; ++c)
    worst = std::max(worst, std::abs(double(out.color[size_t(c)][0]) - std::pow(c / 255.0, row.n)));
  return worst;
}

vulkan::InputGradient Gradient(InputKind kind) {
  return {InputAt(kind, 0.0f), InputAt(kind, 1.0f), InputAt(kind, 0.0f)};
}

std::optional<vulkan::DrawRequest> PowRequest(double n, uint32_t size, std::string* error) {
  const std::string glsl =
      "#version 450\nlayout(location = 0) in vec4 ps1x_v0;\nlayout(location = 0) out vec4 o;\n"
      "void main() { o = pow(ps1x_v0, vec4(" +
      glsl::FloatLiteral(float(n)) + ")); }\n";
  Diagnostics diags;
  auto words = spirv::CompileFragment(glsl, {}, diags);
  if (!words) {
    *error = "the GLSL pow shader does not compile";
    return std::nullopt;
  }
  vulkan::DrawRequest req;
  req.width = req.height = size;
  req.fragment_spirv = std::move(*words);
  const vulkan::InputGradient g = Gradient(InputKind::kGlslPow);
  vulkan::Varying v;
  v.name = "v0";
  v.location = 0;
  v.top_left = g.top_left;
  v.top_right = g.top_right;
  v.bottom_left = g.bottom_left;
  req.varyings = {v};
  return req;
}

std::optional<vulkan::DrawRequest> Ps1xRequest(const Row& row, const char* profile, uint32_t size,
                                               std::string* error) {
  backend::SamplerVariant variant;
  if (row.lut) variant.type[0] = TextureType::k1d;
  std::optional<TranslatedShader> t = Translate(row.method, row.text, profile, variant, error);
  if (!t) return std::nullopt;
  vulkan::ShaderBindings b;
  b.colors[0] = Gradient(InputKind::kColor);
  b.texcoords[0] = Gradient(row.input == InputKind::kLut ? InputKind::kLut : InputKind::kCoord);
  b.stages = Stages(row);
  auto req = vulkan::MakeDrawRequest(t->reflection, t->spirv, b, size, size);
  if (!req) {
    *error = req.error().message;
    return std::nullopt;
  }
  return std::move(*req);
}

std::vector<Row> BuildRows(double n, std::string* error) {
  std::vector<Row> rows;
  Row pow_row;
  pow_row.n = n;
  pow_row.kind = MethodKind::kGlslPow;
  pow_row.method = "GLSL pow";
  pow_row.detail = "float32 `pow(x, n)`";
  pow_row.input = InputKind::kGlslPow;
  pow_row.ideal = 0;
  rows.push_back(pow_row);

  for (int m = 2; m <= 32; m *= 2) {
    Row r;
    r.n = n;
    r.kind = MethodKind::kChapter;
    r.m = m;
    r.method = "chapter m=" + std::to_string(m);
    r.input = InputKind::kColor;
    pow::EmitRequest req;
    req.version_code = 11;
    req.m = m;
    req.n = n;
    req.input = pow::Operand{'v', 0, 0};
    Result<pow::EmittedShader> s = pow::EmitPowerShader(req);
    if (!s) {
      r.skipped = s.error().message;
      rows.push_back(r);
      continue;
    }
    r.text = s->text;
    r.detail = "ps.1.1, table " + s->table.ToString();
    rows.push_back(r);
  }

  Row chain_row;
  chain_row.n = n;
  chain_row.kind = MethodKind::kSuccessive;
  chain_row.method = "successive mul";
  if (n != std::floor(n) || n < 2 || n > 1 << 16) {
    chain_row.skipped =
        "n is not an integer: a chain of multiplications computes integer "
        "powers only";
  } else {
    std::optional<ChainProgram> cp = SuccessiveMultiplication(int(n));
    if (!cp) {
      chain_row.skipped =
          "no addition chain of at most 16 multiplications (two ps.1.4 phases of 8) "
          "reaches n with its values in the registers";
    } else {
      chain_row.text = cp->text;
      chain_row.detail = cp->description;
      chain_row.input = cp->x_from_texcrd ? InputKind::kCoord : InputKind::kColor;
    }
  }
  rows.push_back(chain_row);

  for (int bits : {8, 16}) {
    Row r;
    r.n = n;
    r.kind = bits == 8 ? MethodKind::kLut8 : MethodKind::kLut16;
    r.method = "LUT " + std::to_string(bits) + "-bit";
    r.detail = std::string("ps.1.4 `texld`, 256 x ") + (bits == 8 ? "rgba8" : "l16") + ", linear";
    r.input = InputKind::kLut;
    r.text = "ps.1.4\ntexld r0, t0\n";
    BuildLut(n, bits, &r);
    if (!r.lut) {
      *error = "the lookup texture could not be built";
      return {};
    }
    r.stages = 1;
    rows.push_back(r);
  }
  return rows;
}

// Errors and slot counts of one row (everything except the GPU timing).
bool Evaluate(Row* row, std::string* error) {
  if (!row->skipped.empty() || row->kind == MethodKind::kGlslPow) return true;
  std::optional<ir::Program> p = Parse(row->method, row->text, error);
  if (!p) return false;
  CountSlots(*p, row);
  if (row->kind == MethodKind::kLut8 || row->kind == MethodKind::kLut16) {
    row->ideal = DenseMaxError([&](double x) { return LutIdeal(*row, x); }, row->n);
  } else {
    std::string unsupported;
    row->ideal = DenseMaxError([&](double x) { return IdealR0(*p, x, &unsupported); }, row->n);
    if (!unsupported.empty()) {
      *error = row->method + ": " + unsupported;
      return false;
    }
  }
  if (row->kind == MethodKind::kChapter) {
    // Independent check of the dense evaluation: pow::MaxAbsError on the constants as the
    // program holds them (c0 = A', c1 = B', float32), scaled back by K^(1/m).
    pow::EmitRequest req;
    req.m = row->m;
    req.n = row->n;
    req.input = pow::Operand{'v', 0, 0};
    Result<pow::EmittedShader> s = pow::EmitPowerShader(req);
    double a_prime = kNaN, b_prime = kNaN;
    for (const ir::Constant& d : p->defs) {
      if (d.index == 0) a_prime = d.value[0];
      if (d.index == 1) b_prime = d.value[0];
    }
    if (s && !std::isnan(a_prime) && !std::isnan(b_prime))
      row->check =
          std::abs(pow::MaxAbsError(a_prime * s->ab_range, b_prime * s->ab_range, row->m, row->n) -
                   row->ideal);
  }
  row->fixed8 = InterpreterError(*row, *p, "fixed8", error);
  if (std::isnan(row->fixed8)) return false;
  row->fixed12 = InterpreterError(*row, *p, "fixed12", error);
  return !std::isnan(row->fixed12);
}

int Main(int argc, char** argv) {
  CLI::App app{"x^n on ps.1.x: error against cost"};
  std::vector<double> exponents{2.5, 8, 16, 18, 32, 64, 128, 500};
  uint32_t size = 1024;
  int rounds = 6;
  uint32_t draws = 8;
  std::string md_path, svg_path;
  app.add_option("--exponents", exponents, "exponents n > 1")->delimiter(',');
  app.add_option("--size", size, "framebuffer width and height")->check(CLI::Range(16, 4096));
  app.add_option("--rounds", rounds, "interleaved rounds of draws")->check(CLI::Range(1, 50));
  app.add_option("--draws", draws, "timed draws per request")->check(CLI::Range(1, 100));
  app.add_option("--out", md_path, "also write the table to this Markdown file");
  app.add_option("--svg", svg_path, "write the error/cost plot to this SVG file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (double n : exponents)
    if (!(n > 1 && n <= pow::kMaxExponent)) {
      std::fprintf(stderr, "ps1x_tradeoff: exponent %g is outside (1, %g]\n", n, pow::kMaxExponent);
      return 2;
    }
  const auto started = std::chrono::steady_clock::now();
  std::string error;
  vulkan::Context* ctx = SharedContext(&error);
  if (ctx == nullptr) {
    std::fprintf(stderr, "ps1x_tradeoff: no usable Vulkan device: %s\n", error.c_str());
    return 4;
  }

  std::vector<Row> rows;
  for (double n : exponents) {
    std::vector<Row> r = BuildRows(n, &error);
    if (r.empty()) {
      std::fprintf(stderr, "ps1x_tradeoff: n = %g: %s\n", n, error.c_str());
      return 1;
    }
    for (Row& row : r) {
      if (!Evaluate(&row, &error)) {
        std::fprintf(stderr, "ps1x_tradeoff: n = %g, %s:\n%s\n", n, row.method.c_str(),
                     error.c_str());
        return 1;
      }
      rows.push_back(std::move(row));
    }
  }

  // GPU requests: the pow shader once, every ps.1.x row in `float` and in `fixed8`.
  struct Job {
    size_t row;
    bool fixed8;
    vulkan::DrawRequest request;
  };
  std::vector<Job> jobs;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!r.skipped.empty()) continue;
    std::optional<vulkan::DrawRequest> req;
    if (r.kind == MethodKind::kGlslPow) {
      req = PowRequest(r.n, size, &error);
      if (!req) break;
      jobs.push_back({i, false, std::move(*req)});
      continue;
    }
    for (bool f8 : {false, true}) {
      req = Ps1xRequest(r, f8 ? "fixed8" : "float", size, &error);
      if (!req) break;
      jobs.push_back({i, f8, std::move(*req)});
    }
    if (!req) break;
  }
  if (!error.empty()) {
    std::fprintf(stderr, "ps1x_tradeoff: %s\n", error.c_str());
    return 1;
  }
  std::string source;
  for (int round = 0; round < rounds; ++round)
    for (Job& j : jobs) {
      Row& r = rows[j.row];
      if (!TimeDraw(j.request, draws, j.fixed8 ? &r.ms_fixed8 : &r.ms_float, &source, &error)) {
        std::fprintf(stderr, "ps1x_tradeoff: n = %g, %s: %s\n", r.n, r.method.c_str(),
                     error.c_str());
        return 1;
      }
    }

  std::ostringstream md;
  md << "# x^n on ps.1.x: error against cost\n\n";
  md << "- device: " << DeviceDescription(*ctx) << "\n";
  md << "- host: " << HostDescription() << "\n";
  md << "- date: " << UtcNow() << "\n";
  md << "- timing: " << size << "x" << size << " RGBA8, " << rounds << " interleaved rounds x "
     << draws << " timed draws after one warm-up draw per request (source: " << source
     << "); ratio = median frame time / median frame time of `GLSL pow` for the same n, "
        "in brackets the same ratio of the minimum frame times (the least-disturbed draw on "
        "this shared machine)\n\n";
  md << "| n | method | detail | slots (arith+tex) | stages | ideal max err | fixed8 max err "
        "| fixed12 max err | time float (x pow) | time fixed8 (x pow) |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  double worst_check = 0;
  std::vector<std::string> skipped;
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!r.skipped.empty()) {
      skipped.push_back("n = " + ExponentText(r.n) + ", " + r.method + ": " + r.skipped);
      md << "| " << ExponentText(r.n) << " | " << r.method << " | skipped (see below) | — | — "
         << "| — | — | — | — | — |\n";
      continue;
    }
    // The pow row of this exponent is the first row with the same n.
    double base = 0, base_min = 0;
    for (const Row& p : rows)
      if (p.n == r.n && p.kind == MethodKind::kGlslPow) {
        base = Median(p.ms_float);
        base_min = Min(p.ms_float);
      }
    if (!std::isnan(r.check)) worst_check = std::max(worst_check, r.check);
    md << "| " << ExponentText(r.n) << " | " << r.method << " | " << r.detail << " | ";
    if (r.kind == MethodKind::kGlslPow)
      md << "— | 0 | 0 (reference) | — | — | 1.00 (" << Fixed(Median(r.ms_float), 2) << " ms; min "
         << Fixed(Min(r.ms_float), 2) << " ms) | — |\n";
    else
      md << r.arith + r.tex << " (" << r.arith << "+" << r.tex << ") | " << r.stages << " | "
         << Sci(r.ideal) << " | " << Sci(r.fixed8) << " | " << Sci(r.fixed12) << " | "
         << Fixed(Median(r.ms_float) / base, 2) << " (min " << Fixed(Min(r.ms_float) / base_min, 2)
         << ") | " << Fixed(Median(r.ms_fixed8) / base, 2) << " (min "
         << Fixed(Min(r.ms_fixed8) / base_min, 2) << ") |\n";
  }
  md << "\nSkipped (the method does not apply):\n\n";
  for (const std::string& s : skipped) md << "- " << s << "\n";
  md << "\nCheck: the dense evaluation of each chapter program's text agrees with "
        "`pow::MaxAbsError` on the program's float32 `def` constants to "
     << Sci(worst_check)
     << ". The ideal error includes the 6-decimal rounding of A' and B' in the `def`s "
        "(visible where n = m, whose real-number fit is exact).\n";
  md << "\nThe programs (shown for the last exponent, n = " << ExponentText(exponents.back())
     << "):\n";
  for (const Row& r : rows) {
    if (r.n != exponents.back() || r.text.empty()) continue;
    md << "\n" << r.method << " (" << r.detail << "):\n\n```\n" << r.text << "```\n";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  md << "\nTotal run time " << Fixed(seconds, 1) << " s.\n";
  std::fputs(md.str().c_str(), stdout);
  if (!md_path.empty()) {
    std::ofstream f(md_path);
    f << md.str();
    if (!f) {
      std::fprintf(stderr, "ps1x_tradeoff: cannot write %s\n", md_path.c_str());
      return 1;
    }
  }
  if (!svg_path.empty()) {
    std::vector<PlotPoint> points;
    for (const Row& r : rows) {
      if (!r.skipped.empty() || r.kind == MethodKind::kGlslPow) continue;
      points.push_back({r.n, r.kind, r.m, r.arith + r.tex, r.ideal, r.fixed8});
    }
    if (!WritePlot(svg_path, exponents, points, "Table: tradeoff.md.", &error)) {
      std::fprintf(stderr, "ps1x_tradeoff: %s\n", error.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace ps1x::bench

int main(int argc, char** argv) {
  return ps1x::bench::Main(argc, argv);
}
