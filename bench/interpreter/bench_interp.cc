// Throughput of the reference interpreter in megapixels per second ("Mpix/s"), for the simple
// and the tiled executor: a few shaders under the float and fixed8 profiles on a 512x512 image
// with per-pixel inputs (BM_Interpret), and the 1024x1024 scenes of bench/interpreter/scenes
// (BM_Scene: interp::Run alone, the scene's inputs evaluated once before the timing; and
// BM_SceneCodes: the same with Options::write_color off, the RGBA8 codes and discard flags
// only), which compare_lavapipe.py also draws on lavapipe.
//   ps1x_bench_interp [--benchmark_filter=...] [--benchmark_format=json]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frontend/frontend.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene_loader.h"

namespace {

using namespace ps1x;

constexpr int kSize = 512;

const char* const kShaders[] = {
    // 0: one mov
    "ps.1.1\nmov r0, v0\n",
    // 1: eight arithmetic instructions with modifiers, shifts and a co-issued pair
    "ps.1.1\n"
    "def c0, 0.3, 0.6, 0.9, 0.5\n"
    "def c1, 0.25, 0.5, 0.75, 1\n"
    "mul r0, v0, c0\n"
    "mad r1, v1_bx2, c1, r0\n"
    "dp3_sat r1.rgb, r1, v0_bx2\n"
    "+mov r1.a, v1.a\n"
    "lrp r0, r1.a, r0, r1\n"
    "add_x2 r0, r0, -r1_bias\n"
    "sub r1, 1 - r0, c1\n"
    "cnd r0, r0.a, r0, r1\n",
    // 2: a bilinear texture fetch modulated by the diffuse colour
    "ps.1.1\ntex t0\nmul_x2 r0, t0, v0\n",
};
const char* const kNames[] = {"mov", "arith8", "tex"};

struct Scene {
  std::vector<tex::Float4> colors0, colors1, coords;
  interp::Inputs inputs;
  Scene() {
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        float u = (x + 0.5f) / kSize, v = (y + 0.5f) / kSize;
        colors0.push_back({u, v, 0.5f, 1});
        colors1.push_back({1 - u, v * 0.5f, u * v, 0.75f});
        coords.push_back({u * 3, v * 3, 0, 1});
      }
    }
    inputs.width = inputs.height = kSize;
    inputs.colors[0].pixels = colors0;
    inputs.colors[1].pixels = colors1;
    inputs.texcoords[0].pixels = coords;
    std::vector<double> codes;
    for (int i = 0; i < 64 * 64; ++i)
      codes.insert(codes.end(), {double(i % 256), double((i * 7) % 256), double(i / 64 * 4), 255});
    inputs.stages[0].texture = std::make_shared<const tex::Texture>(
        *tex::MakeTexture(TextureType::k2d, 64, 64, 1, tex::TexelFormat::kRgba8, codes));
    inputs.stages[0].sampler.filter = tex::Filter::kLinear;
  }
};

void BM_Interpret(benchmark::State& state) {
  static const Scene scene;
  const int shader = static_cast<int>(state.range(0));
  const bool fixed8 = state.range(1) != 0;
  FrontendOptions options;
  options.skip_validation = true;
  FrontendResult compiled = CompileText(SourceFile("bench.psh", kShaders[shader]), options);
  if (!compiled.program) {
    state.SkipWithError("the benchmark shader does not parse");
    return;
  }
  NumericModel model = *ResolveNumericModel(fixed8 ? "fixed8" : "float", 11);
  interp::Options run_options;
  run_options.threads = static_cast<int>(state.range(2));
  run_options.engine = state.range(3) ? interp::Engine::kTiled : interp::Engine::kSimple;
  interp::Output out;
  for (auto _ : state) {
    std::string err = interp::Run(*compiled.program, model, scene.inputs, &out, run_options);
    if (!err.empty()) state.SkipWithError(err.c_str());
    benchmark::DoNotOptimize(out.rgba8.data());
  }
  state.SetLabel(std::string(kNames[shader]) + (fixed8 ? "/fixed8" : "/float") + "/threads:" +
                 std::to_string(state.range(2)) + (state.range(3) ? "/tiled" : "/simple"));
  state.counters["Mpix/s"] = benchmark::Counter(double(kSize) * kSize / 1e6,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_Interpret)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}, {0, 1}})
    ->ArgNames({"shader", "fixed8", "threads", "tiled"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One scene of bench/interpreter/scenes, loaded once.
struct LoadedBenchScene {
  std::optional<scene::LoadedScene> scene;
  interp::Inputs inputs;
};

// `write_color` off (BM_SceneCodes): only the RGBA8 codes and the discard flags are written,
// which is what lavapipe's draw produces (an RGBA8 image). `optimize` off (BM_SceneEveryStep):
// the tiled plan runs every clamp and quantization, without the value analysis.
void BM_Scene(benchmark::State& state, const LoadedBenchScene* s, const std::string& profile,
              interp::Engine engine, int threads, bool write_color, bool optimize) {
  auto model = ResolveNumericModel(profile, s->scene->program.version.code());
  if (!model) {
    state.SkipWithError(model.error().message.c_str());
    return;
  }
  interp::Options options;
  options.threads = threads;
  options.engine = engine;
  options.write_color = write_color;
  options.optimize = optimize;
  interp::Output out;
  for (auto _ : state) {
    std::string err = interp::Run(s->scene->program, *model, s->inputs, &out, options);
    if (!err.empty()) state.SkipWithError(err.c_str());
    benchmark::DoNotOptimize(out.rgba8.data());
  }
  state.counters["Mpix/s"] = benchmark::Counter(double(s->inputs.width) * s->inputs.height / 1e6,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

void RegisterScenes() {
  static std::vector<std::unique_ptr<LoadedBenchScene>> scenes;
  for (const char* name : {"arith", "texture", "ps14"}) {
    const std::string path =
        std::string(PS1X_SOURCE_DIR) + "/bench/interpreter/scenes/" + name + ".json";
    std::ifstream file(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (!file) {
      std::fprintf(stderr, "ps1x_bench_interp: cannot read %s\n", path.c_str());
      continue;
    }
    scene::LoadResult r = scene::LoadSceneText(path, std::move(text));
    if (!r.scene) {
      std::fprintf(stderr, "%s", r.messages.c_str());
      continue;
    }
    auto s = std::make_unique<LoadedBenchScene>();
    s->scene.emplace(std::move(*r.scene));
    s->inputs = s->scene->MakeInputs();
    for (const char* profile : {"fixed8", "float"})
      for (int threads : {1, 2}) {
        const std::string tail =
            std::string(name) + "/" + profile + "/threads:" + std::to_string(threads) + "/";
        for (auto [engine, engine_name] : {std::pair{interp::Engine::kSimple, "simple"},
                                           std::pair{interp::Engine::kTiled, "tiled"}})
          benchmark::RegisterBenchmark(("BM_Scene/" + tail + engine_name).c_str(), BM_Scene,
                                       s.get(), std::string(profile), engine, threads, true, true)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime();
        benchmark::RegisterBenchmark(("BM_SceneCodes/" + tail + "tiled").c_str(), BM_Scene, s.get(),
                                     std::string(profile), interp::Engine::kTiled, threads, false,
                                     true)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("BM_SceneEveryStep/" + tail + "tiled").c_str(), BM_Scene,
                                     s.get(), std::string(profile), interp::Engine::kTiled, threads,
                                     true, false)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    scenes.push_back(std::move(s));
  }
}

}  // namespace

int main(int argc, char** argv) {
  RegisterScenes();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
