// The tiled executor against the simple one (interpreter.h Engine), bit for bit: random valid
// programs of every version from the fuzz generator, on images that end in a partial tile,
// in the built-in profiles and in custom ones with every rounding rule, with the AVX2 and the
// baseline kernels, with the value analysis's plan (Options::optimize) and without it, and on
// one to several threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "runtime/fuzz/generator.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene_loader.h"
#include "tests/interpreter/output_difference.h"

namespace ps1x::interp {
namespace {

using testing::Bits;
using testing::Difference;

Options With(Engine engine, int threads, bool baseline = false) {
  Options o;
  o.engine = engine;
  o.threads = threads;
  o.baseline_simd = baseline;
  return o;
}

// The built-in profiles and custom ones that cover the other rounding rules, a range that is
// not [-8, 8] and quantization of everything or of some values only.
const char* const kProfiles[] = {
    "fixed8",
    "fixed12",
    "clamp",
    "float",
    "range=2,step=1/100,round=up,quantize=all",
    "range=4,step=1/64,round=floor,quantize=writes+fetches",
    "min=-1.5,max=3,step=1/255,round=zero,quantize=writes+colors+texcoords,cnd_quirk=1",
};

struct Loaded {
  fuzz::Case c;
  std::optional<scene::LoadedScene> scene;
};

Loaded Load(uint64_t seed, uint64_t index, const fuzz::GeneratorOptions& options) {
  Loaded l;
  l.c = fuzz::GenerateCase(seed, index, options);
  EXPECT_TRUE(l.c.program) << l.c.rejection;
  if (!l.c.program) return l;
  scene::LoadResult r = scene::LoadSceneText("gen.json", l.c.scene.dump());
  EXPECT_TRUE(r.scene) << r.messages;
  if (r.scene) l.scene.emplace(std::move(*r.scene));
  return l;
}

TEST(TiledTest, RandomProgramsMatchTheSimpleExecutorInEveryProfile) {
  fuzz::GeneratorOptions g;
  g.width = 37;  // 37 x 29 = 1073 pixels: four tiles and a partial one
  g.height = 29;
  g.linear_percent = 30;
  int compared = 0;
  for (uint64_t i = 0; i < 240; ++i) {
    Loaded l = Load(2027, i, g);
    if (!l.scene) continue;
    const Inputs inputs = l.scene->MakeInputs();
    for (const char* profile : kProfiles) {
      auto model = ResolveNumericModel(profile, l.c.version);
      ASSERT_TRUE(model) << profile << ": " << model.error().message;
      Output simple, tiled, baseline, literal;
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &simple, With(Engine::kSimple, 1)), "");
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &tiled, With(Engine::kTiled, 1)), "");
      Options every_step = With(Engine::kTiled, 1);
      every_step.optimize = false;
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &literal, every_step), "");
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &baseline, With(Engine::kTiled, 1, true)),
                "");
      EXPECT_EQ(Difference(simple, tiled), "") << profile << "\n" << l.c.shader;
      EXPECT_EQ(Difference(simple, baseline), "") << profile << " (baseline kernels)\n"
                                                  << l.c.shader;
      EXPECT_EQ(Difference(simple, literal), "") << profile << " (every step)\n" << l.c.shader;
      ++compared;
    }
  }
  EXPECT_GE(compared, 240 * 7 * 9 / 10);
}

TEST(TiledTest, TheThreadCountDoesNotChangeAnyBit) {
  fuzz::GeneratorOptions g;
  g.width = 131;  // 131 x 97 = 12707 pixels: up to three workers, the last tile partial
  g.height = 97;
  g.linear_percent = 50;
  for (uint64_t i = 0; i < 12; ++i) {
    Loaded l = Load(4099, i, g);
    if (!l.scene) continue;
    const Inputs inputs = l.scene->MakeInputs();
    for (const char* profile : {"fixed8", "float"}) {
      auto model = ResolveNumericModel(profile, l.c.version);
      ASSERT_TRUE(model);
      Output simple, one, two, three;
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &simple, With(Engine::kSimple, 2)), "");
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &one, With(Engine::kTiled, 1)), "");
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &two, With(Engine::kTiled, 2)), "");
      ASSERT_EQ(interp::Run(*l.c.program, *model, inputs, &three, With(Engine::kTiled, 3)), "");
      EXPECT_EQ(Difference(one, two), "") << profile << "\n" << l.c.shader;
      EXPECT_EQ(Difference(one, three), "") << profile << "\n" << l.c.shader;
      EXPECT_EQ(Difference(simple, one), "") << profile << "\n" << l.c.shader;
    }
  }
}

// Per-pixel inputs with the values where float32 breaks (NaN, infinities, -0, denormals,
// halfway codes), through modifiers, every arithmetic opcode, shifts, _sat and a texcrd that
// passes a NaN texture coordinate to r0 unclamped.
TEST(TiledTest, SpecialValuesKeepTheirBitPatterns) {
  const char* text =
      "ps.1.4\n"
      "def c0, 0.5, -0.25, 1, 0.75\n"
      "texcrd r1.rgb, t0\n"
      "texcrd r2.rgb, t1\n"
      "mad_x2 r3.rgb, r1, c0, -v0_bx2\n"
      "+mov r3.a, r1.g\n"
      "lrp r4, v1, r3, r3_bias\n"
      "cmp r5.rgb, r1, r4, -r3\n"
      "+add r5.a, r4.a, c0.a\n"
      "cnd_d2 r3, r5, r4, r4_bias\n"
      "dp3 r4.a, 1 - r3, r1\n"
      "mul_sat r5.rgb, r3, r2_x2\n"
      "+add r5.a, r4.a, r3.b\n"
      "sub r0.rgb, r1, r5\n"
      "+mov r0.a, r3.a\n";
  fuzz::Rng rng(5);
  const float special[] = {0.0f,      -0.0f,  1e-40f, -1e-40f, 0.5f / 255,  -1.0f,
                           1.0f,      1e30f,  -1e30f, NAN,     -NAN,        INFINITY,
                           -INFINITY, 127.5f, 0.2f,   -7.99f,  1.17549e-38f};
  const int w = 53, h = 41;
  std::vector<Float4> t0(size_t(w) * h), t1(t0.size()), v0(t0.size()), v1(t0.size());
  auto pick = [&] {
    return rng.Chance(1, 2) ? special[rng.Below(sizeof special / sizeof special[0])]
                            : rng.Uniform(-3, 3);
  };
  for (size_t p = 0; p < t0.size(); ++p)
    for (int ch = 0; ch < 4; ++ch) {
      t0[p][ch] = pick();
      t1[p][ch] = pick();
      v0[p][ch] = pick();
      v1[p][ch] = pick();
    }
  Inputs in;
  in.width = w;
  in.height = h;
  in.texcoords[0].pixels = t0;
  in.texcoords[1].pixels = t1;
  in.colors[0].pixels = v0;
  in.colors[1].pixels = v1;
  auto compiled = fuzz::CompileShader(text);
  ASSERT_TRUE(compiled) << compiled.error().message;
  for (const char* profile : kProfiles) {
    auto model = ResolveNumericModel(profile, 14);
    ASSERT_TRUE(model);
    Output simple, tiled, baseline;
    ASSERT_EQ(interp::Run(*compiled, *model, in, &simple, With(Engine::kSimple, 1)), "");
    ASSERT_EQ(interp::Run(*compiled, *model, in, &tiled, With(Engine::kTiled, 1)), "");
    ASSERT_EQ(interp::Run(*compiled, *model, in, &baseline, With(Engine::kTiled, 1, true)), "");
    EXPECT_EQ(Difference(simple, tiled), "") << profile;
    EXPECT_EQ(Difference(simple, baseline), "") << profile;
    // Without a range clamp NaN inputs reach r0, so the comparison saw NaN bit patterns.
    if (std::string(profile) != "float") continue;
    size_t nans = 0;
    for (const Float4& c : simple.color) nans += std::isnan(c[0]) || std::isnan(c[3]);
    EXPECT_GT(nans, 0u);
  }
}

}  // namespace
}  // namespace ps1x::interp
