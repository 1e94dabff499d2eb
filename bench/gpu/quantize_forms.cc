// ps1x_bench_quantize: the ways a quantized profile can turn a code r = Round(x * 255) back
// into a value, measured on the device and checked against the reference.
//
// The shaders are written by ps1x in fixed8 (with the value analysis); each form replaces the
// last line of the quantize helpers, `q = ...`, so everything else in the frame is the same:
//   division      r / 255.0                   (OpFDiv: a device may be 2.5 ULP off)
//   reciprocal    r * fl(1/255)               (one multiply)
//   two products  (r * hi) + (r * lo)         (the reference's Dequantize, semantics.h)
//   fma           fma(r, hi, r * lo)          (ps1x's form where r * hi is exact)
// A lookup (a constant table of Dequantize(k) indexed by the code) is exact by construction
// but is not drawn: llvmpipe had not finished compiling the ps.1.1 shader with a 511-entry
// table after 9 minutes (0.8 GB); a real GPU would read it from memory four times per write.
// For each form the host counts the codes of the profile's range for which it differs from
// Dequantize (the fma both fused and unfused; the division correctly rounded, which is the
// best a device may do), then the device draws every form in interleaved rounds.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "backend/glsl/numeric_helpers.h"
#include "backend/spirv/compiler.h"
#include "bench/gpu/shader_bench.h"
#include "frontend/semantics/semantics.h"
#include "runtime/vulkan/reflection_request.h"

namespace ps1x::bench {
namespace {

struct BenchShader {
  const char* name;
  const char* about;
  const char* text;
  int max_code;  // codes of the register range in fixed8: 255 (ps.1.1) or 2040 (ps.1.4)
};

const BenchShader kShaders[] = {
    {"arith8_11", "ps.1.1, 8 arithmetic instructions (bench/gpu's shader)", R"(ps.1.1
def c0, 0.5, 0.25, 0.75, 1.0
def c1, 0.1, 0.2, 0.3, 0.4
mul r0, v0, c0
mad r1, v1, c1, r0
add_x2 r0, r0, r1
sub r1, r0, v1
dp3 r0, r1_bx2, v0_bx2
lrp r1, v0, r0, r1
mad_sat r0, r1, c0, v1
mul r0, r0, r1
)",
     255},
    {"arith8_14", "ps.1.4, 8 arithmetic instructions, range [-8, 8]", R"(ps.1.4
def c0, 0.5, 0.25, 0.75, 1.0
def c1, 0.1, 0.2, 0.3, 0.4
mul r0, v0, c0
mad_x4 r1, v1, c1, r0
add_x2 r0, r0, r1
sub r1, r0, v1
dp3 r0, r1_bx2, v0_bx2
lrp r1, v0, r0, r1
mad r0, r1, c0, v1
mul_sat r0, r0, r1
)",
     2040},
};

struct Form {
  const char* name;
  bool on_device_exact;  // exact on any conformant Vulkan device, by the precision rules
};
const Form kForms[] = {
    {"division", false}, {"reciprocal", false}, {"two products", true}, {"fma", true}};
constexpr int kNumForms = int(std::size(kForms));

// The GLSL expression of form `f` for the code vector `r`; `lut` is the table's name.
std::string FormExpr(int f, const sem::QuantizeStep& s) {
  const std::string hi = glsl::FloatLiteral(s.hi), lo = glsl::FloatLiteral(s.lo);
  switch (f) {
    case 0:
      return "r / 255.0";
    case 1:
      return "r * " + glsl::FloatLiteral(1.0f / 255.0f);
    case 2:
      return "(r * " + hi + ") + (r * " + lo + ")";
    default:
      return "fma(r, vec4(" + hi + "), r * " + lo + ")";
  }
}

// Host check: the codes in [-max_code, max_code] for which form `f` differs from Dequantize.
int HostMismatches(int f, const sem::QuantizeStep& s, int max_code) {
  int bad = 0;
  for (int k = -max_code; k <= max_code; ++k) {
    const float r = float(k);
    const float want = sem::Dequantize(r, s);
    volatile float got = 0;
    switch (f) {
      case 0:
        got = r / 255.0f;
        break;
      case 1:
        got = r * (1.0f / 255.0f);
        break;
      case 2:
        got = (r * s.hi) + (r * s.lo);
        break;
      default: {
        volatile float p = r * s.lo;
        volatile float unfused_hi = r * s.hi;
        const float fused = std::fma(r, s.hi, float(p));
        const float unfused = float(unfused_hi) + float(p);
        got = fused == unfused ? fused : std::nanf("");
        break;
      }
    }
    if (std::bit_cast<uint32_t>(float(got)) != std::bit_cast<uint32_t>(want)) ++bad;
  }
  return bad;
}

// `glsl` with the last line of every quantize helper replaced by form `f`.
std::string WithForm(const std::string& glsl, int f, const sem::QuantizeStep& s) {
  static const std::regex line(R"((  precise vec4 q = )(\(r \* [^;]*|fma\(r[^;]*);)");
  return std::regex_replace(glsl, line, "$1" + FormExpr(f, s) + ";");
}

int Main(int argc, char** argv) {
  CLI::App app{"ps1x: the quantization forms on the device"};
  uint32_t size = 1024;
  int rounds = 7;
  uint32_t draws = 6;
  std::string out_path, json_path;
  app.add_option("--size", size, "framebuffer width and height")->check(CLI::Range(16, 4096));
  app.add_option("--rounds", rounds, "interleaved rounds of draws")->check(CLI::Range(1, 50));
  app.add_option("--draws", draws, "timed draws per request")->check(CLI::Range(1, 100));
  app.add_option("--out", out_path, "also write the tables to this Markdown file");
  app.add_option("--json", json_path, "also write the figures to this JSON file");
  CLI11_PARSE(app, argc, argv);

  std::string error;
  vulkan::Context* ctx = SharedContext(&error);
  if (ctx == nullptr) {
    std::fprintf(stderr, "ps1x_bench_quantize: no usable Vulkan device: %s\n", error.c_str());
    return 4;
  }
  const sem::QuantizeStep step = sem::QuantizeStepOf(255.0f);
  vulkan::ShaderBindings bindings;
  bindings.colors[0] = vulkan::InputGradient{
      {0.2f, 0.5f, 0.9f, 1.0f}, {0.9f, 0.5f, 0.6f, 1.0f}, {0.4f, 0.9f, 0.7f, 0.5f}};
  bindings.colors[1] = vulkan::InputGradient{
      {0.1f, 0.2f, 0.1f, 0.0f}, {0.3f, 0.1f, 0.2f, 0.5f}, {0.2f, 0.3f, 0.0f, 0.2f}};

  nlohmann::json doc;
  std::ostringstream md;
  md << "# Turning quantization codes back into values: the forms compared\n\n";
  md << "- device: " << DeviceDescription(*ctx) << "\n- host: " << HostDescription()
     << "\n- date: " << UtcNow() << "\n- settings: " << size << "x" << size << ", " << rounds
     << " interleaved rounds x " << draws << " timed draws, fixed8 with the value analysis\n\n";
  doc["device"] = DeviceDescription(*ctx);
  doc["host"] = HostDescription();
  doc["date"] = UtcNow();

  std::string source;
  for (const BenchShader& s : kShaders) {
    // Requests: float, then every form.
    std::vector<vulkan::DrawRequest> requests;
    std::optional<TranslatedShader> flt = Translate(s.name, s.text, "float", {}, &error);
    std::optional<TranslatedShader> f8 = Translate(s.name, s.text, "fixed8", {}, &error);
    if (!flt || !f8) {
      std::fprintf(stderr, "ps1x_bench_quantize: %s\n", error.c_str());
      return 1;
    }
    auto add = [&](const backend::Reflection& refl, const std::vector<uint32_t>& words) {
      auto req = vulkan::MakeDrawRequest(refl, words, bindings, size, size);
      if (!req) return false;
      requests.push_back(std::move(*req));
      return true;
    };
    bool ok = add(flt->reflection, flt->spirv);
    for (int f = 0; f < kNumForms && ok; ++f) {
      Diagnostics diags;
      const std::string glsl = WithForm(f8->glsl, f, step);
      auto words = spirv::CompileFragment(glsl, {}, diags);
      if (!words) std::fprintf(stderr, "%s\n", diags.Format({"form", glsl}).substr(0, 400).c_str());
      ok = words && add(f8->reflection, *words);
    }
    if (!ok) {
      std::fprintf(stderr, "ps1x_bench_quantize: %s: a form did not compile or draw\n", s.name);
      return 1;
    }
    std::vector<std::vector<double>> samples(requests.size());
    for (int r = 0; r < rounds; ++r)
      for (size_t i = 0; i < requests.size(); ++i)
        if (!TimeDraw(requests[i], draws, &samples[i], &source, &error)) {
          std::fprintf(stderr, "ps1x_bench_quantize: %s: %s\n", s.name, error.c_str());
          return 1;
        }
    const double flt_ms = Median(samples[0]);
    const double two_ms = Median(samples[3]);
    md << "## `" << s.name << "`: " << s.about << "\n\n"
       << "Codes checked on the host: " << 2 * s.max_code + 1 << " (every code of the range)."
       << " Frame times: medians over " << samples[0].size() << " draws (" << source
       << ").\n\n| form | codes that differ from the reference | exact on every conformant "
          "device | frame time | / two products | / float |\n|---|---|---|---|---|---|\n";
    {
      char row[128];
      std::snprintf(row, sizeof row, "| float (no quantization) | - | - | %.2f ms | - | 1.00 |\n",
                    flt_ms);
      md << row;
    }
    nlohmann::json js = {{"shader", s.name}, {"float_ms", flt_ms}};
    for (int f = 0; f < kNumForms; ++f) {
      const double ms = Median(samples[size_t(f) + 1]);
      const int bad = HostMismatches(f, step, s.max_code);
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %d | %s | %.2f ms | %.2f | %.2f |\n", kForms[f].name,
                    bad, kForms[f].on_device_exact && bad == 0 ? "yes" : "no", ms, ms / two_ms,
                    ms / flt_ms);
      md << row;
      js["forms"].push_back({{"form", kForms[f].name},
                             {"host_mismatches", bad},
                             {"median_ms", ms},
                             {"ratio_to_two_products", ms / two_ms},
                             {"ratio_to_float", ms / flt_ms}});
    }
    md << "\n";
    doc["shaders"].push_back(js);
  }
  std::fputs(md.str().c_str(), stdout);
  if (!out_path.empty()) std::ofstream(out_path) << md.str();
  if (!json_path.empty()) std::ofstream(json_path) << doc.dump(2) << "\n";
  return 0;
}

}  // namespace
}  // namespace ps1x::bench

int main(int argc, char** argv) {
  return ps1x::bench::Main(argc, argv);
}
