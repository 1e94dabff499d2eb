// Frame time of the headless runtime at 1024x1024: a constant-colour shader and a shader
// with a clamp-and-quantize chain (the cost model of the fixed-point profiles). Each
// benchmark iteration is one draw request with ten timed draws; the reported time is their
// median as the runtime measures it (argument 0: GPU timestamps where the device has them;
// argument 1: the wall clock around submit + wait), and `request_wall_ms` is the whole
// request including setup, the warm-up draw and readback.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "backend/spirv/compiler.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::vulkan {
namespace {

Context* SharedContext() {
  static std::unique_ptr<Context> ctx = [] {
    auto c = Context::Create({});
    return c.ok() ? std::move(c.value()) : nullptr;
  }();
  return ctx.get();
}

constexpr const char* kConstant = R"(#version 450
layout(location = 0) out vec4 o;
void main() { o = vec4(0.25, 0.5, 0.75, 1.0); })";

// 40 dependent operations, each clamped to [-1, 1] and rounded to a multiple of 1/255.
std::string QuantizedChain() {
  std::string s = R"(#version 450
layout(location = 2) in vec4 t0;
layout(location = 0) out vec4 o;
precise vec4 q(precise vec4 x) { return roundEven(clamp(x, -1.0, 1.0) * 255.0) / 255.0; }
void main() {
  precise vec4 r = t0;
)";
  for (int i = 0; i < 40; ++i) s += "  r = q(r * 0.75 + vec4(0.1));\n";
  s += "  o = r;\n}\n";
  return s;
}

void RunDraw(benchmark::State& state, const std::string& glsl, bool with_input, bool wall) {
  Context* ctx = SharedContext();
  if (ctx == nullptr) {
    state.SkipWithError("no Vulkan device");
    return;
  }
  auto words = spirv::Compile(glsl, {.validate = false});
  if (!words.ok()) {
    state.SkipWithError(words.error().message.c_str());
    return;
  }
  DrawRequest req;
  req.width = 1024;
  req.height = 1024;
  req.fragment_spirv = *words;
  if (with_input) {
    Varying t0;
    t0.name = "t0";
    t0.location = 2;
    t0.top_left = {0, 0, 0, 1};
    t0.top_right = {1, 0, 0, 1};
    t0.bottom_left = {0, 1, 0, 1};
    req.varyings = {t0};
  }
  req.repeat = 10;
  req.wall_clock_timing = wall;
  double wall_total = 0;
  std::string source;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = Draw(*ctx, req);
    const auto t1 = std::chrono::steady_clock::now();
    if (!r.ok()) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    state.SetIterationTime(r->timing->median_ms * 1e-3);
    wall_total += std::chrono::duration<double, std::milli>(t1 - t0).count();
    source = r->timing->source;
  }
  // Setup, warm-up draw, readback and the ten timed draws.
  state.counters["request_wall_ms"] = wall_total / double(state.iterations());
  state.SetLabel(ctx->info().name + ", " + source);
}

// Argument 0: the runtime's default timing source; 1: the wall clock.
void BM_ConstantColour1024(benchmark::State& state) {
  RunDraw(state, kConstant, false, state.range(0) != 0);
}
void BM_QuantizedChain1024(benchmark::State& state) {
  RunDraw(state, QuantizedChain(), true, state.range(0) != 0);
}

BENCHMARK(BM_ConstantColour1024)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QuantizedChain1024)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ps1x::vulkan

BENCHMARK_MAIN();
