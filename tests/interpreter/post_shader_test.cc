// The steps after the shader on the reference interpreter (runtime/interpreter/post_shader.h):
// the fog factor and its code, and the same frame from both executors and from TracePixel.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "runtime/interpreter/post_shader.h"
#include "tests/interpreter/test_util.h"

namespace ps1x::interp {
namespace {

using backend::FogMode;

TEST(PostShaderInterp, FogFactorsByHand) {
  backend::PostValues v;
  v.fog_start = 0.5f;
  v.fog_end = 2.5f;
  v.fog_density = 0.5f;
  EXPECT_EQ(FogFactor(FogMode::kLinear, 1.0f, v), 0.75f);  // (2.5 - 1) / 2
  EXPECT_EQ(FogFactor(FogMode::kFactor, 0.3f, v), 0.3f);
  EXPECT_EQ(FogFactor(FogMode::kExp, 0.0f, v), 1.0f);
  EXPECT_EQ(FogFactor(FogMode::kExp, 2.0f, v), float(std::exp(-1.0)));
  EXPECT_EQ(FogFactor(FogMode::kExp2, 2.0f, v), float(std::exp(-1.0)));  // (0.5 * 2)^2 = 1
  // The code: Round_even(255 f) within [0, 1]; a NaN factor gives 0.
  EXPECT_EQ(FogFactorCode(0.75f), 191);  // 191.25
  EXPECT_EQ(FogFactorCode(0.25f), 64);   // 63.75
  EXPECT_EQ(FogFactorCode(1.5f), 255);
  EXPECT_EQ(FogFactorCode(-0.5f), 0);
  EXPECT_EQ(FogFactorCode(std::nanf("")), 0);
  EXPECT_EQ(FogFactorCode(0.5f / 255.0f * 3.0f), 2);  // 1.5: the tie goes to even
  // (C F + G (255 - F) + 127) / 255.
  EXPECT_EQ(backend::FogBlend(51, 255, 191), 102);
  EXPECT_EQ(backend::FogBlend(102, 128, 64), 121);
  EXPECT_EQ(backend::FogBlend(200, 0, 255), 200);
  EXPECT_EQ(backend::FogBlend(200, 9, 0), 9);
}

TEST(PostShaderInterp, BothExecutorsAndTheTraceAgree) {
  // A texkill shader with the alpha test and linear fog over a 37 x 5 image: gradients of
  // alpha, of the kill coordinate and of the fog input.
  const ir::Program program = testing::Compile("ps.1.1\ntexkill t0\nmov r0, v0\n");
  const NumericModel model = testing::Model("fixed8", program);
  const int w = 37, h = 5;
  std::vector<Float4> colors, coords, fog;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      colors.push_back({0.1f * float(y), 0.5f, 1.0f - float(x) / w, float(x) / w});
      coords.push_back({float(x - 3), 0, 0, 1});
      fog.push_back({float(y) * 0.7f - 0.5f, 0, 0, 1});
    }
  Inputs in;
  in.width = w;
  in.height = h;
  in.colors[0].pixels = colors;
  in.texcoords[0].pixels = coords;
  in.fog.pixels = fog;
  in.post = {backend::AlphaFunc::kGreater, FogMode::kLinear};
  in.post_values.alpha_ref = 100;
  in.post_values.fog_start = 0;
  in.post_values.fog_end = 2;
  in.post_values.fog_color = {10, 200, 30};
  in.clear = {0, 0, 1, 1};
  Output simple, tiled;
  Options o;
  o.engine = Engine::kSimple;
  ASSERT_EQ(interp::Run(program, model, in, &simple, o), "");
  o.engine = Engine::kTiled;
  ASSERT_EQ(interp::Run(program, model, in, &tiled, o), "");
  int discarded = 0, fogged = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + size_t(x);
      EXPECT_EQ(simple.rgba8[i], tiled.rgba8[i]) << x << "," << y;
      EXPECT_EQ(simple.discarded[i], tiled.discarded[i]) << x << "," << y;
      Trace t;
      ASSERT_EQ(TracePixel(program, model, in, x, y, &t), "");
      EXPECT_EQ(t.rgba8, simple.rgba8[i]) << x << "," << y;
      EXPECT_EQ(t.discarded, simple.discarded[i] != 0) << x << "," << y;
      // texkill kills x < 3; the test kills an alpha code of 100 or less (the code of x / 37
      // is Round(255 x / 37): 96 at x = 14, 103 at x = 15); everything else survives, fogged
      // where f < 1 (y >= 1: d = 0.2 .. 2.3).
      const bool dead = x <= 14;
      EXPECT_EQ(simple.discarded[i] != 0, dead) << x << "," << y;
      if (dead) {
        EXPECT_EQ(simple.rgba8[i], (std::array<uint8_t, 4>{0, 0, 255, 255}));
      }
      discarded += dead;
      fogged += !dead && y >= 1;
    }
  EXPECT_EQ(discarded, 15 * h);
  EXPECT_GT(fogged, 0);
  // Row 4: d = 2.3, f < 0: every survivor has the fog colour and its own alpha.
  const std::array<uint8_t, 4> last = simple.rgba8[size_t(4) * w + 20];
  EXPECT_EQ(last[0], 10);
  EXPECT_EQ(last[1], 200);
  EXPECT_EQ(last[2], 30);
}

TEST(PostShaderInterp, BadValuesAreErrors) {
  const ir::Program program = testing::Compile("ps.1.1\nmov r0, v0\n");
  const NumericModel model = testing::Model("fixed8", program);
  Inputs in;
  in.post.alpha = backend::AlphaFunc::kLess;
  in.post_values.alpha_ref = -1;
  Output out;
  EXPECT_EQ(interp::Run(program, model, in, &out), "the alpha reference -1 is outside 0 to 255");
  in = {};
  in.post.fog = FogMode::kLinear;
  in.post_values.fog_start = in.post_values.fog_end = 3;
  EXPECT_EQ(interp::Run(program, model, in, &out),
            "linear fog needs a fog end that differs from the fog start");
  in.post_values.fog_end = INFINITY;
  EXPECT_EQ(interp::Run(program, model, in, &out), "the fog start, end and density must be finite");
}

}  // namespace
}  // namespace ps1x::interp
