// What a ShaderCache saves (<ps1x/ps1x_cache.h>): a compile (text to validated SPIR-V) against
// the same request answered from memory, from a cache folder, and by LoadCompiled of a saved
// result. Run with --benchmark_repetitions and compare the medians of one run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_cache.h"

namespace {

// ps.1.1: 2 tex + 4 arithmetic, as bench/gpu's tex_arith_11.
constexpr const char* kShader =
    "ps.1.1\n"
    "def c0, 0.5, 0.5, 0.5, 1.0\n"
    "tex t0\n"
    "tex t1\n"
    "dp3_sat r0, t1_bx2, v0_bx2\n"
    "mul r0, r0, t0\n"
    "mul r1.rgb, r0, c0\n"
    "+mov r1.a, t1.a\n"
    "add r0, r0, r1\n";

ps1x::CompileOptions Fixed8() {
  ps1x::CompileOptions o;
  o.precision = "fixed8";
  return o;
}

void BM_Compile(benchmark::State& state) {
  const ps1x::CompileOptions o = Fixed8();
  for (auto _ : state) benchmark::DoNotOptimize(ps1x::Compile(kShader, "s.psh", o));
}
BENCHMARK(BM_Compile)->Unit(benchmark::kMicrosecond);

void BM_MemoryHit(benchmark::State& state) {
  const ps1x::CompileOptions o = Fixed8();
  ps1x::ShaderCache cache;
  cache.Compile(kShader, "s.psh", o);
  for (auto _ : state) benchmark::DoNotOptimize(cache.Compile(kShader, "s.psh", o));
}
BENCHMARK(BM_MemoryHit)->Unit(benchmark::kMicrosecond);

void BM_FolderHit(benchmark::State& state) {
  const ps1x::CompileOptions o = Fixed8();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "ps1x_bench_cache_folder";
  std::filesystem::remove_all(dir);
  ps1x::ShaderCache(ps1x::ShaderCacheOptions{.directory = dir.string()})
      .Compile(kShader, "s.psh", o);
  for (auto _ : state) {
    // A new cache each time: nothing in memory, one entry in the folder.
    ps1x::ShaderCache cache({.directory = dir.string()});
    benchmark::DoNotOptimize(cache.Compile(kShader, "s.psh", o));
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_FolderHit)->Unit(benchmark::kMicrosecond);

void BM_LoadCompiled(benchmark::State& state) {
  const auto saved = ps1x::SaveCompiled(ps1x::Compile(kShader, "s.psh", Fixed8()));
  if (saved.empty()) std::abort();
  for (auto _ : state) benchmark::DoNotOptimize(ps1x::LoadCompiled(saved, "s.psh"));
}
BENCHMARK(BM_LoadCompiled)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
