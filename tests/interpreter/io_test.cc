// The interpreter's inputs and outputs: a gradient input (interp::Gradient) gives bit for bit
// the output of the array of its values (scene::Input::At, the scene files' formula) on
// either executor and with either kernel set, on sizes whose rows and tiles do not line up;
// and Options::write_color off leaves `color` empty and everything else as it was.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "runtime/fuzz/generator.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene.h"
#include "tests/interpreter/output_difference.h"

namespace ps1x::interp {
namespace {

using testing::Bits;
using testing::Difference;

ir::Program Compile(const char* text) {
  FrontendOptions options;
  FrontendResult r = CompileText(SourceFile("io_test.psh", text), options);
  EXPECT_TRUE(r.program) << text;
  return r.program ? *r.program : ir::Program{};
}

Options With(Engine engine, bool baseline = false, bool write_color = true) {
  Options o;
  o.engine = engine;
  o.threads = 1;
  o.baseline_simd = baseline;
  o.write_color = write_color;
  return o;
}

Float4 RandomCorner(fuzz::Rng& rng, float lo, float hi) {
  return {rng.Uniform(lo, hi), rng.Uniform(lo, hi), rng.Uniform(lo, hi), rng.Uniform(lo, hi)};
}

// Shaders that read both colours and two coordinate sets unclamped (ps.1.4 texcrd), the
// second with fog from a gradient fog input.
const char* const kShaders[] = {
    "ps.1.4\ntexcrd r1.rgb, t0\ntexcrd r2.rgb, t1\nmad r0.rgb, v0, r1, v1\n"
    "add r0.rgb, r0, r2\n+mul r0.a, v0.a, v1.a\n",
    "ps.1.1\ntexcoord t0\nmad r0, v0, t0, v1\n",
};

TEST(InterpInputs, GradientGivesTheValuesOfItsPixelArray) {
  fuzz::Rng rng(20261224);
  const int sizes[][2] = {{1, 1}, {7, 3}, {257, 5}, {256, 3}, {300, 2}, {5, 257}, {1024, 1}};
  for (const char* text : kShaders) {
    ir::Program program = Compile(text);
    for (const auto& [w, h] : sizes) {
      // Colours beyond [0, 1] test the saturation on load; coordinates are read as they are.
      scene::Input g[5];
      for (int i = 0; i < 5; ++i) {
        const float r = i < 2 ? 1.5f : 4.0f;
        g[i].top_left = RandomCorner(rng, -r, r);
        g[i].top_right = RandomCorner(rng, -r, r);
        g[i].bottom_left = RandomCorner(rng, -r, r);
        g[i].gradient = true;
      }
      // Channels of the colours that vary along one axis only, or not at all (the tiled
      // executor finishes those ahead): channel ch of colour i varies along x and y (mode 0),
      // x only (1), y only (2) or neither (3), for mode (ch + i) % 4.
      for (int i = 0; i < 2; ++i)
        for (int ch = 0; ch < 4; ++ch) {
          const int mode = (ch + i) % 4;
          if (mode == 1 || mode == 3) g[i].bottom_left[ch] = g[i].top_left[ch];
          if (mode == 2 || mode == 3) g[i].top_right[ch] = g[i].top_left[ch];
        }
      std::vector<Float4> pixels[5];
      Inputs array, gradient;
      PixelInput* array_in[5] = {&array.colors[0], &array.colors[1], &array.texcoords[0],
                                 &array.texcoords[1], &array.fog};
      PixelInput* gradient_in[5] = {&gradient.colors[0], &gradient.colors[1],
                                    &gradient.texcoords[0], &gradient.texcoords[1], &gradient.fog};
      for (int i = 0; i < 5; ++i) {
        const Gradient grad{g[i].top_left, g[i].top_right, g[i].bottom_left};
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            pixels[i].push_back(g[i].At(x, y, w, h));
            const Float4 at = grad.At(x, y, w, h);
            for (int ch = 0; ch < 4; ++ch)
              ASSERT_EQ(Bits(at[ch]), Bits(pixels[i].back()[ch])) << x << "," << y;
          }
        array_in[i]->pixels = pixels[i];
        gradient_in[i]->gradient = grad;  // and no pixel array
      }
      for (Inputs* in : {&array, &gradient}) {
        in->width = w;
        in->height = h;
        in->post.fog = backend::FogMode::kLinear;
        in->post_values.fog_start = -2;
        in->post_values.fog_end = 3;
      }
      for (const char* profile : {"fixed8", "float"}) {
        auto model = ResolveNumericModel(profile, program.version.code());
        ASSERT_TRUE(model);
        Output reference;
        ASSERT_EQ(interp::Run(program, *model, array, &reference, With(Engine::kSimple)), "");
        for (const Options& o :
             {With(Engine::kSimple), With(Engine::kTiled), With(Engine::kTiled, true)}) {
          Output out;
          ASSERT_EQ(interp::Run(program, *model, gradient, &out, o), "");
          EXPECT_EQ(Difference(reference, out), "")
              << text << profile << " " << w << "x" << h << " engine " << int(o.engine)
              << (o.baseline_simd ? " baseline" : "");
        }
        // TracePixel reads the gradient too.
        Trace trace;
        ASSERT_EQ(interp::TracePixel(program, *model, gradient, w - 1, h - 1, &trace), "");
        EXPECT_EQ(trace.rgba8, reference.rgba8.back());
      }
    }
  }
}

TEST(InterpInputs, APixelArrayTakesPrecedenceOverAGradient) {
  // A cross-check replaces a scene's inputs by the values the GPU captured.
  ir::Program program = Compile("ps.1.1\nmov r0, v0\n");
  auto model = ResolveNumericModel("float", 11);
  ASSERT_TRUE(model);
  const std::vector<Float4> pixels(300 * 2, Float4{0.25f, 0.5f, 0.75f, 1});
  Inputs in;
  in.width = 300;
  in.height = 2;
  in.colors[0].gradient = Gradient{{0, 0, 0, 0}, {1, 1, 1, 1}, {1, 0, 1, 0}};
  in.colors[0].pixels = pixels;
  for (const Options& o :
       {With(Engine::kSimple), With(Engine::kTiled), With(Engine::kTiled, true)}) {
    Output out;
    ASSERT_EQ(interp::Run(program, *model, in, &out, o), "");
    for (const Float4& c : out.color) EXPECT_EQ(c, pixels[0]);
  }
}

TEST(InterpInputs, GradientValuesFollowTheFormula) {
  // Corners chosen so that every step is exact: at (1, 0) of a 4x2 image u = 0.375, v = 0.25.
  const Gradient g{{0, 1, -2, 0.5f}, {8, 1, 2, 0.5f}, {0, 5, -2, 4.5f}};
  const Float4 v = g.At(1, 0, 4, 2);
  EXPECT_EQ(v[0], 3.0f);   // 0 + 0.375 * 8
  EXPECT_EQ(v[1], 2.0f);   // 1 + 0.25 * 4
  EXPECT_EQ(v[2], -0.5f);  // -2 + 0.375 * 4
  EXPECT_EQ(v[3], 1.5f);   // 0.5 + 0.25 * 4
}

TEST(InterpOutputs, WriteColorOffLeavesColorEmptyAndTheRestAsItWas) {
  // texkill discards the pixels whose coordinate has a negative component; the alpha test
  // discards more after the shader.
  ir::Program program = Compile("ps.1.1\ntexkill t0\nmul r0, v0, c0\n");
  fuzz::Rng rng(7);
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{300, 7}}) {
    Inputs in;
    in.width = w;
    in.height = h;
    in.colors[0].gradient = Gradient{{0, 0, 0, 0}, {1, 1, 1, 1}, {0.5f, 1, 0, 0.25f}};
    in.texcoords[0].gradient = Gradient{{-1, 1, 1, 1}, {1, 1, 1, 1}, {-1, 1, 1, 1}};
    in.constants[0] = {rng.Uniform(0, 2), rng.Uniform(0, 2), rng.Uniform(0, 2), 1};
    in.clear = {0.25f, 0.5f, 0.75f, 1};
    in.post.alpha = backend::AlphaFunc::kGreater;
    in.post_values.alpha_ref = 100;
    auto model = ResolveNumericModel("fixed8", 11);
    ASSERT_TRUE(model);
    for (bool baseline : {false, true}) {
      for (Engine engine : {Engine::kSimple, Engine::kTiled}) {
        Output with, without;
        ASSERT_EQ(interp::Run(program, *model, in, &with, With(engine, baseline)), "");
        ASSERT_EQ(interp::Run(program, *model, in, &without, With(engine, baseline, false)), "");
        EXPECT_EQ(with.color.size(), size_t(w) * h);
        EXPECT_TRUE(without.color.empty());
        EXPECT_EQ(without.width, w);
        EXPECT_EQ(without.height, h);
        EXPECT_EQ(with.rgba8, without.rgba8);
        EXPECT_EQ(with.discarded, without.discarded);
        if (w > 1) {
          size_t discarded = 0;
          for (uint8_t d : without.discarded) discarded += d;
          EXPECT_GT(discarded, 0u);
          EXPECT_LT(discarded, size_t(w) * h);
        }
        // An output that had colours before loses them.
        ASSERT_EQ(interp::Run(program, *model, in, &with, With(engine, baseline, false)), "");
        EXPECT_TRUE(with.color.empty());
      }
    }
  }
}

}  // namespace
}  // namespace ps1x::interp
