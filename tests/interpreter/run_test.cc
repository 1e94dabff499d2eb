// Whole-image runs: batching, threading, per-pixel inputs, tracing and input errors.
#include <gtest/gtest.h>

#include <bit>

#include "tests/interpreter/test_util.h"

namespace ps1x::interp {
namespace {

using testing::Compile;
using testing::Grid;
using testing::Model;

// A 37x23 image (not a multiple of the batch size) whose v0 and TC(0) vary per pixel.
struct Image {
  int w = 37, h = 23;
  std::vector<Float4> colors, coords;
  Inputs inputs;
  Image() {
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        colors.push_back({(x + 0.5f) / w, (y + 0.5f) / h, 0.5f, 1});
        coords.push_back({(x + 0.5f) / w * 2 - 0.5f, (y + 0.5f) / h, 0, 1});
      }
    }
    inputs.width = w;
    inputs.height = h;
    inputs.colors[0].pixels = colors;
    inputs.texcoords[0].pixels = coords;
    inputs.stages[0].texture = Grid(4);
    inputs.stages[0].sampler.filter = Filter::kLinear;
  }
};

constexpr const char* kShader =
    "ps.1.1\ndef c0, 0.3, 0.6, 0.9, 0.5\ntex t0\nmul r1, t0, v0\nmad r0, r1, c0, v0_bias\n"
    "texkill t0\n";

TEST(RunTest, PerPixelInputsReachEachPixel) {
  Image img;
  ir::Program p = Compile("ps.1.1\nmov r0, v0\n");
  Output out;
  ASSERT_EQ(interp::Run(p, Model("float", p), img.inputs, &out), "");
  ASSERT_EQ(out.color.size(), size_t(img.w * img.h));
  // Pixel (x, y) is element y * w + x and carries v0 = ((x + 0.5)/w, (y + 0.5)/h, 0.5, 1).
  EXPECT_EQ(out.color[5 * img.w + 7][0], 7.5f / img.w);
  EXPECT_EQ(out.color[5 * img.w + 7][1], 5.5f / img.h);
}

TEST(RunTest, ThreadCountDoesNotChangeTheResult) {
  Image img;
  // Make it big enough to be split.
  img.inputs.width = 37;
  ir::Program p = Compile(kShader);
  for (const char* precision : {"float", "fixed8"}) {
    NumericModel m = Model(precision, p);
    Output one, two;
    ASSERT_EQ(interp::Run(p, m, img.inputs, &one, {.threads = 1}), "");
    ASSERT_EQ(interp::Run(p, m, img.inputs, &two, {.threads = 2}), "");
    ASSERT_EQ(one.color.size(), two.color.size());
    for (size_t i = 0; i < one.color.size(); ++i) {
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_EQ(std::bit_cast<uint32_t>(one.color[i][ch]),
                  std::bit_cast<uint32_t>(two.color[i][ch]));
      ASSERT_EQ(one.discarded[i], two.discarded[i]);
    }
  }
}

TEST(RunTest, LargeImageSplitAcrossThreadsMatchesTrace) {
  // 256x64 pixels, split over two threads; every 97th pixel is re-run through TracePixel.
  const int w = 256, h = 64;
  std::vector<Float4> colors;
  for (int i = 0; i < w * h; ++i) colors.push_back({float(i % w) / w, float(i / w) / h, 0, 1});
  Inputs in;
  in.width = w;
  in.height = h;
  in.colors[0].pixels = colors;
  ir::Program p = Compile("ps.1.1\ndef c0, 0.3, 0.6, 0.9, 0.5\nmad_x2 r0, v0, c0, -v0_bias\n");
  NumericModel m = Model("fixed8", p);
  Output out;
  ASSERT_EQ(interp::Run(p, m, in, &out, {.threads = 2}), "");
  for (int i = 0; i < w * h; i += 97) {
    Trace t;
    ASSERT_EQ(TracePixel(p, m, in, i % w, i / w, &t), "");
    EXPECT_EQ(t.color, out.color[i]) << "pixel " << i;
    EXPECT_EQ(t.rgba8, out.rgba8[i]) << "pixel " << i;
  }
}

TEST(RunTest, DiscardedPixelsAreFlagged) {
  Image img;
  ir::Program p = Compile(kShader);
  Output out;
  ASSERT_EQ(interp::Run(p, Model("float", p), img.inputs, &out), "");
  // TC(0).x = (x + 0.5)/37 * 2 - 0.5 < 0 exactly for x <= 8 ((8.5/37)*2 = 0.459 < 0.5).
  for (int x = 0; x < img.w; ++x) EXPECT_EQ(out.discarded[3 * img.w + x] != 0, x <= 8) << x;
  EXPECT_EQ(out.rgba8[3 * img.w], (std::array<uint8_t, 4>{0, 0, 0, 0}));
}

TEST(RunTest, TraceShowsTheRegistersAfterEachInstruction) {
  Inputs in;
  ir::Program p = Compile(
      "ps.1.4\ndef c0, 0.25, 0.25, 0.25, 0.25\ndef c1, 0.5, 0.5, 0.5, 0.5\n"
      "mov r0, c0\nadd r1, r0, c1\nmov r0.rgb, r1\n+mov r0.a, r1.r\n");
  Trace t;
  ASSERT_EQ(TracePixel(p, Model("float", p), in, 0, 0, &t), "");
  ASSERT_EQ(t.steps.size(), 4u);
  EXPECT_EQ(t.initial.r[0], (Float4{0, 0, 0, 0}));
  EXPECT_EQ(t.initial.c[1], (Float4{0.5f, 0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(t.steps[0].registers.r[0], (Float4{0.25f, 0.25f, 0.25f, 0.25f}));
  EXPECT_EQ(t.steps[1].registers.r[1], (Float4{0.75f, 0.75f, 0.75f, 0.75f}));
  // Both halves of the pair show the state after the pair.
  EXPECT_EQ(t.steps[2].index, 2u);
  EXPECT_EQ(t.steps[3].index, 3u);
  EXPECT_EQ(t.steps[2].registers.r[0], (Float4{0.75f, 0.75f, 0.75f, 0.75f}));
  EXPECT_EQ(t.steps[3].registers.r[0], t.steps[2].registers.r[0]);
  EXPECT_EQ(t.color, (Float4{0.75f, 0.75f, 0.75f, 0.75f}));
}

TEST(RunTest, InputErrors) {
  ir::Program p = Compile("ps.1.1\nmov r0, v0\n");
  NumericModel m = Model("float", p);
  Inputs in;
  in.width = 4;
  in.height = 4;
  std::vector<Float4> three(3);
  in.colors[0].pixels = three;
  Output out;
  EXPECT_NE(interp::Run(p, m, in, &out), "");
  EXPECT_TRUE(out.color.empty());
  in.colors[0].pixels = {};
  in.texcoords[2].pixels = three;
  EXPECT_NE(interp::Run(p, m, in, &out), "");
  in.texcoords[2].pixels = {};
  in.width = 0;
  EXPECT_NE(interp::Run(p, m, in, &out), "");
  in.width = 4;
  Trace t;
  EXPECT_NE(TracePixel(p, m, in, 4, 0, &t), "");
  EXPECT_EQ(TracePixel(p, m, in, 3, 3, &t), "");
}

TEST(RunTest, ProgramsTheInterpreterCannotRunAreRejected) {
  ir::Program p = Compile("ps.1.1\nmov r0, v0\n");
  NumericModel m = Model("float", p);
  Inputs in;
  Output out;
  ir::Program bad = p;
  bad.instructions[0].src[0].reg.index = 9;
  EXPECT_NE(interp::Run(bad, m, in, &out), "");
  bad = p;
  bad.instructions[0].dst.reg = {ir::RegFile::kConst, 12};
  EXPECT_NE(interp::Run(bad, m, in, &out), "");
  bad = p;
  bad.instructions[0].shift = 5;
  EXPECT_NE(interp::Run(bad, m, in, &out), "");
  bad = p;
  bad.defs.push_back({20, {0, 0, 0, 0}, {}});
  EXPECT_NE(interp::Run(bad, m, in, &out), "");
}

TEST(RunTest, EmptyProgramOutputsZero) {
  ir::Program p;
  Inputs in;
  Output out;
  ASSERT_EQ(interp::Run(p, NumericModel{}, in, &out), "");
  EXPECT_EQ(out.rgba8[0], (std::array<uint8_t, 4>{0, 0, 0, 0}));
}

}  // namespace
}  // namespace ps1x::interp
