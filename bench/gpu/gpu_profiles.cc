// Cost of the ps.1.x numeric model on the GPU, and cost of the ps1x compiler against glslang.
//
// For three ps.1.x shaders (texture + arithmetic ps.1.1, 8 arithmetic instructions ps.1.1,
// a two-phase ps.1.4 shader with a dependent read) this program measures, in one run:
//
//  1. the lavapipe frame time at SIZE x SIZE in each profile (float, clamp, fixed8, fixed12),
//     reported as a ratio to `float`. The draws are interleaved (round-robin over shaders and
//     profiles, ROUNDS rounds of DRAWS timed draws after one warm-up draw each) and the
//     median over all timed draws of a (shader, profile) is used;
//  2. the compile time of ps.1.x text to validated SPIR-V through ps1x (lex, parse, validate,
//     GLSL writer, glslang, SPIRV-Tools validation) against glslang alone on the generated GLSL
//     with the same options (glslang parse + link + GlslangToSpv with the optimizer off, then
//     the same SPIRV-Tools validation), median of REPS interleaved repetitions after warm-up.
//
// The table goes to standard output and, with --out, to a Markdown file.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "bench/gpu/shader_bench.h"
#include "frontend/frontend.h"
#include "runtime/texture/texture.h"
#include "runtime/vulkan/reflection_request.h"

namespace ps1x::bench {
namespace {

using vulkan::Float4;
using vulkan::InputGradient;

constexpr const char* kProfiles[] = {"float", "clamp", "fixed8", "fixed12"};
constexpr int kNumProfiles = 4;

struct BenchShader {
  const char* name;
  const char* description;
  const char* text;
};

const BenchShader kShaders[] = {
    {"tex_arith_11", "ps.1.1, 2 tex + 4 arithmetic (dp3 lighting, modulate, co-issue)",
     R"(ps.1.1
def c0, 0.8, 0.7, 0.6, 1.0
def c1, 0.1, 0.1, 0.15, 0.0
tex t0
tex t1
dp3_sat r0, t0_bx2, v0_bx2
mad r0, r0, c0, c1
mul r0, r0, t1
mad_sat r0.rgb, t1, v1, r0
+mov r0.a, t1.a
)"},
    {"arith8_11", "ps.1.1, 8 arithmetic instructions, no texture",
     R"(ps.1.1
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
)"},
    {"two_phase_14", "ps.1.4, 2 phases, 3 texld (one dependent) + texcrd + 4 arithmetic",
     R"(ps.1.4
def c0, 0.05, 0.05, 0.0, 0.0
def c1, 0.9, 0.8, 0.7, 1.0
texld r0, t0
texcrd r1.rgb, t1
mad r1.rgb, r0_bx2, c0, r1
phase
texld r2, r1
texld r3, t2
mul r0.rgb, r2, r3
+mov r0.a, r3.a
mad_sat r0, r0, v0, c1
)"},
};

// A 256 x 256 RGBA8 texture with a smooth pattern: each channel a different low-frequency
// sum of sines, so linear filtering does real work.
std::shared_ptr<const tex::Texture> PatternTexture(int seed) {
  const int n = 256;
  std::vector<double> codes;
  codes.reserve(size_t(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 4; ++c) {
        const double f = 0.5 + 0.25 * std::sin(0.07 * (x + 13 * seed) * (c + 1)) +
                         0.25 * std::cos(0.05 * (y + 7 * seed) * (c + 2));
        codes.push_back(std::round(255.0 * std::clamp(f, 0.0, 1.0)));
      }
  auto t = tex::MakeTexture(TextureType::k2d, n, n, 1, tex::TexelFormat::kRgba8, std::move(codes));
  return t ? std::make_shared<const tex::Texture>(std::move(*t)) : nullptr;
}

vulkan::ShaderBindings Bindings() {
  vulkan::ShaderBindings b;
  // v0: a direction-like colour varying over the quad; v1: a small varying specular colour.
  b.colors[0] =
      InputGradient{{0.2f, 0.5f, 0.9f, 1.0f}, {0.9f, 0.5f, 0.6f, 1.0f}, {0.4f, 0.9f, 0.7f, 0.5f}};
  b.colors[1] =
      InputGradient{{0.1f, 0.2f, 0.1f, 0.0f}, {0.3f, 0.1f, 0.2f, 0.5f}, {0.2f, 0.3f, 0.0f, 0.2f}};
  // Texture coordinates: two repeats of the texture across the quad.
  for (int i = 0; i < 6; ++i)
    b.texcoords[size_t(i)] = InputGradient{{0, 0, 0, 1}, {2, 0, 0, 1}, {0, 2, 0, 1}};
  tex::SamplerState linear_wrap;
  linear_wrap.filter = tex::Filter::kLinear;
  for (int s = 0; s < 4; ++s) {
    b.stages[size_t(s)].texture = PatternTexture(s);
    b.stages[size_t(s)].sampler = linear_wrap;
  }
  return b;
}

double MillisecondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

struct CompileTimes {
  std::vector<double> frontend, writer, glslang, validate, ps1x_total, glslang_total;
};

// Interleaved compile-time repetitions of one (shader, profile). Returns false on an error.
bool MeasureCompile(const BenchShader& s, const std::string& profile, int warmup, int reps,
                    CompileTimes* out, std::string* error) {
  const backend::SamplerVariant variant;  // all stages 2d
  std::optional<TranslatedShader> reference = Translate(s.name, s.text, profile, variant, error);
  if (!reference) return false;
  const std::string glsl = reference->glsl;
  const SourceFile file{s.name, s.text};
  glsl::Options options;
  options.model = reference->model;
  options.variant = variant;
  spirv::CompileOptions no_validation;
  no_validation.validate = false;
  bool ok = true;
  for (int i = 0; i < warmup + reps; ++i) {
    const bool keep = i >= warmup;
    // ps1x: text to validated SPIR-V, the same calls as Translate() (model resolution too).
    const double total = MillisecondsOf([&] {
      std::string e;
      ok = ok && Translate(s.name, s.text, profile, variant, &e).has_value();
    });
    // The same work in parts.
    std::optional<ir::Program> program;
    const double fe = MillisecondsOf([&] { program = CompileText(file).program; });
    std::optional<glsl::Output> generated;
    Diagnostics diags;
    const double wr = MillisecondsOf([&] {
      if (program) generated = glsl::Generate(*program, options, diags);
    });
    std::optional<std::vector<uint32_t>> words;
    const double gl =
        MillisecondsOf([&] { words = spirv::CompileFragment(glsl, no_validation, diags); });
    const double va = MillisecondsOf([&] { ok = ok && words && spirv::Validate(*words).ok(); });
    // glslang alone, with the same validation.
    const double gl_total =
        MillisecondsOf([&] { ok = ok && spirv::CompileFragment(glsl, {}, diags).has_value(); });
    ok = ok && program && generated && generated->glsl == glsl;
    if (!ok) {
      *error = std::string(s.name) + " (" + profile + "): a compile-time repetition failed";
      return false;
    }
    if (!keep) continue;
    out->frontend.push_back(fe);
    out->writer.push_back(wr);
    out->glslang.push_back(gl);
    out->validate.push_back(va);
    out->ps1x_total.push_back(total);
    out->glslang_total.push_back(gl_total);
  }
  return true;
}

double Min(const std::vector<double>& v) {
  return v.empty() ? 0 : *std::min_element(v.begin(), v.end());
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int Main(int argc, char** argv) {
  CLI::App app{"ps1x GPU profile and compile-time benchmark"};
  uint32_t size = 1024;
  int rounds = 5;
  uint32_t draws = 6;
  int compile_reps = 61;
  std::string out_path;
  app.add_option("--size", size, "framebuffer width and height")->check(CLI::Range(16, 4096));
  app.add_option("--rounds", rounds, "interleaved rounds of draws")->check(CLI::Range(1, 50));
  app.add_option("--draws", draws, "timed draws per request")->check(CLI::Range(1, 100));
  app.add_option("--compile-reps", compile_reps, "compile repetitions")->check(CLI::Range(1, 1000));
  app.add_option("--out", out_path, "also write the tables to this Markdown file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  std::string error;
  vulkan::Context* ctx = SharedContext(&error);
  if (ctx == nullptr) {
    std::fprintf(stderr, "ps1x_bench_gpu: no usable Vulkan device: %s\n", error.c_str());
    return 4;
  }
  const auto started = std::chrono::steady_clock::now();
  std::ostringstream md;
  md << "# GPU cost of the ps.1.x numeric profiles, and ps1x compile time\n\n";
  md << "- device: " << DeviceDescription(*ctx) << "\n";
  md << "- host: " << HostDescription() << "\n";
  md << "- date: " << UtcNow() << "\n";
  md << "- settings: " << size << "x" << size << " RGBA8, " << rounds << " interleaved rounds x "
     << draws << " timed draws (after one warm-up draw per request), " << compile_reps
     << " compile repetitions (after 3 warm-up)\n\n";

  // Draw requests for every (shader, profile).
  const vulkan::ShaderBindings bindings = Bindings();
  const int num_shaders = int(std::size(kShaders));
  std::vector<std::vector<vulkan::DrawRequest>> requests(static_cast<size_t>(num_shaders));
  for (int s = 0; s < num_shaders; ++s) {
    for (const char* profile : kProfiles) {
      std::optional<TranslatedShader> t =
          Translate(kShaders[s].name, kShaders[s].text, profile, {}, &error);
      if (!t) {
        std::fprintf(stderr, "ps1x_bench_gpu: %s\n", error.c_str());
        return 1;
      }
      auto req = vulkan::MakeDrawRequest(t->reflection, t->spirv, bindings, size, size);
      if (!req) {
        std::fprintf(stderr, "ps1x_bench_gpu: %s: %s\n", kShaders[s].name,
                     req.error().message.c_str());
        return 1;
      }
      requests[size_t(s)].push_back(std::move(*req));
    }
  }

  // Frame times, interleaved.
  std::vector<std::vector<std::vector<double>>> samples(
      static_cast<size_t>(num_shaders), std::vector<std::vector<double>>(kNumProfiles));
  std::string source;
  for (int r = 0; r < rounds; ++r)
    for (int s = 0; s < num_shaders; ++s)
      for (int p = 0; p < kNumProfiles; ++p)
        if (!TimeDraw(requests[size_t(s)][size_t(p)], draws, &samples[size_t(s)][size_t(p)],
                      &source, &error)) {
          std::fprintf(stderr, "ps1x_bench_gpu: %s (%s): %s\n", kShaders[s].name, kProfiles[p],
                       error.c_str());
          return 1;
        }

  md << "## Frame time per profile, ratio to `float`\n\n";
  md << "Timing source: " << source
     << ". Each cell: median(profile) / median(float) of the same shader over all timed "
        "draws, then in brackets the median frame time and the ratio of the minimum frame "
        "times (the least-disturbed draw; on a shared, loaded machine the median includes "
        "time slices lost to other processes).\n\n";
  md << "| shader | float | clamp | fixed8 | fixed12 |\n|---|---|---|---|---|\n";
  for (int s = 0; s < num_shaders; ++s) {
    const double base = Median(samples[size_t(s)][0]);
    const double base_min = Min(samples[size_t(s)][0]);
    md << "| `" << kShaders[s].name << "`";
    for (int p = 0; p < kNumProfiles; ++p) {
      const double m = Median(samples[size_t(s)][size_t(p)]);
      const double lo = Min(samples[size_t(s)][size_t(p)]);
      md << " | **" << Fixed(m / base, 2) << "x** (" << Fixed(m, 2) << " ms; min "
         << Fixed(lo / base_min, 2) << "x)";
    }
    md << " |\n";
  }
  md << "\n";
  for (int s = 0; s < num_shaders; ++s)
    md << "- `" << kShaders[s].name << "`: " << kShaders[s].description << "\n";
  md << "\n";

  // Compile times.
  md << "## Compile time: ps1x (ps.1.x text to validated SPIR-V) against glslang\n\n";
  md << "Microseconds. `ps1x total` = lex + parse + validate + GLSL writer + glslang + "
        "SPIRV-Tools validation, one call chain; `glslang+val` = glslang (parse, link, "
        "GlslangToSpv, optimizer off) + SPIRV-Tools validation on the same GLSL text, the same "
        "options. The parts (`front end`, `writer`, `glslang`, `spirv-val`) are timed "
        "separately in the same repetitions (minimum shown). ratio = ps1x total / "
        "glslang+val, from the medians and from the minima.\n\n";
  md << "| shader | profile | GLSL lines | front end | writer | glslang | spirv-val | "
        "ps1x total median (min) | glslang+val median (min) | ratio median | ratio min |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int s = 0; s < num_shaders; ++s) {
    for (const char* profile : kProfiles) {
      CompileTimes ct;
      if (!MeasureCompile(kShaders[s], profile, 3, compile_reps, &ct, &error)) {
        std::fprintf(stderr, "ps1x_bench_gpu: %s\n", error.c_str());
        return 1;
      }
      std::optional<TranslatedShader> t =
          Translate(kShaders[s].name, kShaders[s].text, profile, {}, &error);
      const int lines = t ? int(std::count(t->glsl.begin(), t->glsl.end(), '\n')) : 0;
      const double total = Median(ct.ps1x_total), base = Median(ct.glslang_total);
      const double total_min = Min(ct.ps1x_total), base_min = Min(ct.glslang_total);
      md << "| `" << kShaders[s].name << "` | " << profile << " | " << lines << " | "
         << Fixed(1e3 * Min(ct.frontend), 0) << " | " << Fixed(1e3 * Min(ct.writer), 0) << " | "
         << Fixed(1e3 * Min(ct.glslang), 0) << " | " << Fixed(1e3 * Min(ct.validate), 0) << " | "
         << Fixed(1e3 * total, 0) << " (" << Fixed(1e3 * total_min, 0) << ") | "
         << Fixed(1e3 * base, 0) << " (" << Fixed(1e3 * base_min, 0) << ") | "
         << Fixed(total / base, 2) << " | " << Fixed(total_min / base_min, 2) << " |\n";
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  md << "\nTotal run time " << Fixed(seconds, 1) << " s.\n";

  std::fputs(md.str().c_str(), stdout);
  if (!out_path.empty()) {
    std::ofstream f(out_path);
    f << md.str();
    if (!f) {
      std::fprintf(stderr, "ps1x_bench_gpu: cannot write %s\n", out_path.c_str());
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
