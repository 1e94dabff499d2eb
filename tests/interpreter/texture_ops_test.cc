// Texture-address instructions (§4.4, §4.5, §8.2; semantics.h TEXTURE ADDRESSING).
// Most tests sample Grid(4), a 4x4 rgba8 point-sampled texture whose texel (x, y) holds codes
// (64x, 64y, 0, 255), so the output code names the texel that was hit: a coordinate s picks
// texel floor(4s) (wrap addressing).
#include <gtest/gtest.h>

#include "tests/interpreter/test_util.h"

namespace ps1x::interp {
namespace {

using testing::Grid;
using testing::RunPixel;
using testing::Solid;
using Rgba8 = std::array<uint8_t, 4>;

void ExpectColor(const Trace& t, Float4 expected) {
  for (int ch = 0; ch < 4; ++ch) EXPECT_EQ(t.color[ch], expected[ch]) << "channel " << ch;
}

// A 4x4x4 rgba8 volume whose texel (x, y, z) holds (64x, 64y, 64z, 255).
std::shared_ptr<const Texture> Volume() {
  std::vector<double> codes;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) codes.insert(codes.end(), {x * 64.0, y * 64.0, z * 64.0, 255});
  return std::make_shared<const Texture>(
      *MakeTexture(TextureType::k3d, 4, 4, 4, TexelFormat::kRgba8, codes));
}

// A 4x4 cube map whose texel (x, y) of face f holds (40f, 60x, 60y, 255).
std::shared_ptr<const Texture> Cube() {
  std::vector<double> codes;
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) codes.insert(codes.end(), {f * 40.0, x * 60.0, y * 60.0, 255});
  return std::make_shared<const Texture>(
      *MakeTexture(TextureType::kCube, 4, 4, 1, TexelFormat::kRgba8, codes));
}

TEST(TextureOpsTest, TexSamplesItsOwnCoordinateSet) {
  Inputs in;
  in.stages[0].texture = Grid(4);
  in.texcoords[0].value = {0.625f, 0.125f, 0, 1};  // texel (2, 0)
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\nmov r0, t0\n", "float", in).rgba8, (Rgba8{128, 0, 0, 255}));
  // fixed8 quantizes the fetch: 128 * (1/255) -> 128/255 exactly.
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\nmov r0, t0\n", "fixed8", in).color[0], 128.0f / 255.0f);
}

TEST(TextureOpsTest, TexProjection) {
  Inputs in;
  in.stages[0].texture = Grid(4);
  // COUNT3: divide by z: (1.25, 0.25) / 2 = (0.625, 0.125) -> texel (2, 0).
  in.stages[0].projected = 3;
  in.texcoords[0].value = {1.25f, 0.25f, 2, 1};
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\nmov r0, t0\n", "float", in).rgba8, (Rgba8{128, 0, 0, 255}));
  // COUNT4: divide by w.
  in.stages[0].projected = 4;
  in.texcoords[0].value = {2.5f, 0.5f, 0, 4};
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\nmov r0, t0\n", "float", in).rgba8, (Rgba8{128, 0, 0, 255}));
  // ps.1.4 ignores projection: (2.5, 0.5) -> texel (10 mod 4, 2) = (2, 2).
  EXPECT_EQ(RunPixel("ps.1.4\ntexld r0, t0\n", "float", in).rgba8, (Rgba8{128, 128, 0, 255}));
}

TEST(TextureOpsTest, UnboundStageReadsOpaqueBlack) {
  ExpectColor(RunPixel("ps.1.1\ntex t0\nmov r0, t0\n"), {0, 0, 0, 1});
}

TEST(TextureOpsTest, TexcoordSaturatesAndSetsAlphaToOne) {
  Inputs in;
  in.texcoords[2].value = {1.5f, -0.25f, 0.5f, 0.3f};
  ExpectColor(RunPixel("ps.1.1\ntexcoord t2\nmov r0, t2\n", "float", in), {1, 0, 0.5f, 1});
}

TEST(TextureOpsTest, TexkillTestsEachOfXyz) {
  const char* text = "ps.1.1\ntexkill t1\nmov r0, c0\n";
  auto killed = [&](Float4 tc) {
    Inputs in;
    in.texcoords[1].value = tc;
    in.clear = {0.25f, 0.5f, 0.75f, 1};
    Trace t = RunPixel(text, "float", in);
    if (t.discarded) {
      // A discarded pixel keeps the clear colour: 63.75 -> 64, 127.5 -> 128, 191.25 -> 191.
      EXPECT_EQ(t.rgba8, (Rgba8{64, 128, 191, 255}));
    }
    return t.discarded;
  };
  EXPECT_TRUE(killed({-0.001f, 0, 0, 1}));
  EXPECT_TRUE(killed({0, -0.001f, 0, 1}));
  EXPECT_TRUE(killed({0, 0, -0.001f, 1}));
  EXPECT_FALSE(killed({0, 0, 0, -1}));     // w is ignored
  EXPECT_FALSE(killed({-0.0f, 0, 0, 1}));  // -0 is not below 0
  EXPECT_FALSE(killed({0.5f, 0.5f, 0.5f, 1}));
}

TEST(TextureOpsTest, Ps14TexkillTestsTheRegister) {
  Inputs in;
  in.texcoords[1].value = {0.5f, 0.25f, 0, 1};
  in.texcoords[2].value = {0.5f, -0.25f, 0, 1};
  // r1 = TC(1) (not negative); TC(2) has a negative y.
  EXPECT_FALSE(RunPixel("ps.1.4\ntexcrd r1.rgb, t1\nphase\ntexkill r1\nmov r0, r1\n", "float", in)
                   .discarded);
  EXPECT_TRUE(RunPixel("ps.1.4\ntexcrd r1.rgb, t2\nphase\ntexkill r1\nmov r0, r1\n", "float", in)
                  .discarded);
  EXPECT_TRUE(RunPixel("ps.1.4\ntexkill t2\nmov r0, c0\n", "float", in).discarded);
}

TEST(TextureOpsTest, TexbemUsesTheSampledStagesMatrix) {
  // du = 0.5, dv = -0.5 from t0; stage 1 matrix [M00, M01, M10, M11] = [0.5, 0.25, -0.25, 0.5].
  // u' = 0.25 + (0.5*0.5 + -0.25*-0.5) = 0.25 + 0.375 = 0.625 -> x = 2
  // v' = 0.25 + (0.25*0.5 + 0.5*-0.5) = 0.25 - 0.125 = 0.125 -> y = 0
  // (the identity matrix would give (0.75, -0.25): texel (3, 3)).
  Inputs in;
  in.stages[0].texture = Solid({0.5f, -0.5f, 0, 0});
  in.stages[1].texture = Grid(4);
  in.stages[1].bumpenv = {0.5f, 0.25f, -0.25f, 0.5f};
  in.texcoords[1].value = {0.25f, 0.25f, 0, 1};
  const char* text = "ps.1.1\ntex t0\ntexbem t1, t0\nmov r0, t1\n";
  EXPECT_EQ(RunPixel(text, "float", in).rgba8, (Rgba8{128, 0, 0, 255}));
  // Projection divides only the base coordinate: (0.5, 0.5) / 2 = (0.25, 0.25), same texel.
  in.stages[1].projected = 3;
  in.texcoords[1].value = {0.5f, 0.5f, 2, 1};
  EXPECT_EQ(RunPixel(text, "float", in).rgba8, (Rgba8{128, 0, 0, 255}));
}

TEST(TextureOpsTest, TexbemlLuminance) {
  // du = dv = 0, t0.b = 1; texel (2, 0) = (128, 0, 0, 255).
  // L = 1 * 0.5 + 0.25 = 0.75: (128 * 0.75, 0, 0, 255 * 0.75) = (96, 0, 0, 191.25 -> 191).
  Inputs in;
  in.stages[0].texture = Solid({0, 0, 1, 0});
  in.stages[1].texture = Grid(4);
  in.stages[1].lscale = 0.5f;
  in.stages[1].loffset = 0.25f;
  in.texcoords[1].value = {0.625f, 0.125f, 0, 1};
  const char* text = "ps.1.1\ntex t0\ntexbeml t1, t0\nmov r0, t1\n";
  EXPECT_EQ(RunPixel(text, "float", in).rgba8, (Rgba8{96, 0, 0, 191}));
  // L = 2 on texel (1, 0) = (64, 0, 0, 255): unclamped (128, 0, 0, 510 -> 255); with the
  // texbeml_clamp quirk L = 1: (64, 0, 0, 255).
  in.stages[1].lscale = 2;
  in.stages[1].loffset = 0;
  in.texcoords[1].value = {0.375f, 0.125f, 0, 1};
  EXPECT_EQ(RunPixel(text, "float", in).rgba8, (Rgba8{128, 0, 0, 255}));
  EXPECT_EQ(RunPixel(text, "texbeml_clamp=on", in).rgba8, (Rgba8{64, 0, 0, 255}));
}

TEST(TextureOpsTest, Texreg2) {
  Inputs in;
  in.stages[0].texture = Solid({0.125f, 0.375f, 0.625f, 0.875f});
  in.stages[1].texture = Grid(4);
  // ar: (a, r) = (0.875, 0.125) -> texel (3, 0)
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\ntexreg2ar t1, t0\nmov r0, t1\n", "float", in).rgba8,
            (Rgba8{192, 0, 0, 255}));
  // gb: (g, b) = (0.375, 0.625) -> texel (1, 2)
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\ntexreg2gb t1, t0\nmov r0, t1\n", "float", in).rgba8,
            (Rgba8{64, 128, 0, 255}));
  // rgb on a volume: (0.125, 0.375, 0.625) -> texel (0, 1, 2)
  in.stages[1].texture = Volume();
  EXPECT_EQ(RunPixel("ps.1.2\ntex t0\ntexreg2rgb t1, t0\nmov r0, t1\n", "float", in).rgba8,
            (Rgba8{0, 64, 128, 255}));
}

TEST(TextureOpsTest, Texm3x2tex) {
  // t0 = (0.5, 0.25, 1); u' = (0.25, 1, 0.25).t0 = 0.125 + 0.25 + 0.25 = 0.625;
  // v' = (0, 0, 0.125).t0 = 0.125 -> texel (2, 0).
  Inputs in;
  in.stages[0].texture = Solid({0.5f, 0.25f, 1, 1});
  in.stages[2].texture = Grid(4);
  in.texcoords[1].value = {0.25f, 1, 0.25f, 1};
  in.texcoords[2].value = {0, 0, 0.125f, 1};
  EXPECT_EQ(
      RunPixel("ps.1.1\ntex t0\ntexm3x2pad t1, t0\ntexm3x2tex t2, t0\nmov r0, t2\n", "float", in)
          .rgba8,
      (Rgba8{128, 0, 0, 255}));
}

TEST(TextureOpsTest, Texm3x2depth) {
  // z = (1, 0, 0).(0.5, 0.25, 1) = 0.5; w = TC(2).t0; depth = w == 0 ? 1 : sat(z / w).
  const char* text = "ps.1.3\ntex t0\ntexm3x2pad t1, t0\ntexm3x2depth t2, t0\nmov r0, t0\n";
  auto depth = [&](Float4 tc2) {
    Inputs in;
    in.stages[0].texture = Solid({0.5f, 0.25f, 1, 1});
    in.texcoords[1].value = {1, 0, 0, 1};
    in.texcoords[2].value = tc2;
    Trace t = RunPixel(text, "float", in);
    EXPECT_TRUE(t.depth_written);
    return t.depth;
  };
  EXPECT_EQ(depth({0, 4, 0, 1}), 0.5f);      // w = 1
  EXPECT_EQ(depth({0, 0, 0, 1}), 1.0f);      // w = 0
  EXPECT_EQ(depth({0, 1, 0, 1}), 1.0f);      // w = 0.25: 2 -> 1
  EXPECT_EQ(depth({0, -4, 0, 1}), 0.0f);     // w = -1: -0.5 -> 0
  EXPECT_EQ(depth({0, 0, 0.25f, 1}), 1.0f);  // w = 0.25: 2 -> 1
}

TEST(TextureOpsTest, Texm3x3AndBx2Source) {
  Inputs in;
  in.stages[0].texture = Solid({0.5f, 0.25f, 0.75f, 1});
  in.texcoords[1].value = {1, 0, 0, 1};
  in.texcoords[2].value = {0, 1, 0, 1};
  in.texcoords[3].value = {0, 0, 1, 1};
  // The identity rows give N = t0.rgb, with w = 1.
  ExpectColor(RunPixel("ps.1.2\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\n"
                       "texm3x3 t3, t0\nmov r0, t3\n",
                       "float", in),
              {0.5f, 0.25f, 0.75f, 1});
  // _bx2 applies to t0 before the dot products: 2 * (t0 - 0.5) = (0, -0.5, 0.5).
  ExpectColor(RunPixel("ps.1.2\ntex t0\ntexm3x3pad t1, t0_bx2\ntexm3x3pad t2, t0_bx2\n"
                       "texm3x3 t3, t0_bx2\nmov r0, t3\n",
                       "float", in),
              {0, -0.5f, 0.5f, 1});
}

TEST(TextureOpsTest, Texm3x3tex) {
  // N = t0.rgb = (0.125, 0.375, 0.625) -> volume texel (0, 1, 2).
  Inputs in;
  in.stages[0].texture = Solid({0.125f, 0.375f, 0.625f, 1});
  in.stages[3].texture = Volume();
  in.texcoords[1].value = {1, 0, 0, 1};
  in.texcoords[2].value = {0, 1, 0, 1};
  in.texcoords[3].value = {0, 0, 1, 1};
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\n"
                     "texm3x3tex t3, t0\nmov r0, t3\n",
                     "float", in)
                .rgba8,
            (Rgba8{0, 64, 128, 255}));
}

// N = (0, 0, 2) (not unit length), E = (0, 0.6, 0.8):
// N.E = 1.6, N.N = 4, k = 2 * 1.6 / 4 = 0.8, R = 0.8 * N - E = (0, -0.6, 0.8).
// Cube: |z| is largest, +Z face (4): sc = x = 0, tc = -y = 0.6; s = 0.5 * 0 + 0.5 = 0.5 ->
// x = 2; t = 0.5 * (0.6 / 0.8) + 0.5 = 0.875 -> y = 3. Texel (160, 120, 180, 255).
Inputs SpecInputs() {
  Inputs in;
  in.stages[0].texture = Solid({0, 0, 2, 1});
  in.stages[3].texture = Cube();
  in.texcoords[1].value = {1, 0, 0, 0};
  in.texcoords[2].value = {0, 1, 0, 0.6f};
  in.texcoords[3].value = {0, 0, 1, 0.8f};
  return in;
}

TEST(TextureOpsTest, Texm3x3specReflectsTheConstantEyeVector) {
  EXPECT_EQ(RunPixel("ps.1.1\ndef c0, 0, 0.6, 0.8, 0\ntex t0\ntexm3x3pad t1, t0\n"
                     "texm3x3pad t2, t0\ntexm3x3spec t3, t0, c0\nmov r0, t3\n",
                     "float", SpecInputs())
                .rgba8,
            (Rgba8{160, 120, 180, 255}));
}

TEST(TextureOpsTest, Texm3x3vspecTakesTheEyeVectorFromQ) {
  EXPECT_EQ(RunPixel("ps.1.1\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\n"
                     "texm3x3vspec t3, t0\nmov r0, t3\n",
                     "float", SpecInputs())
                .rgba8,
            (Rgba8{160, 120, 180, 255}));
}

TEST(TextureOpsTest, Texdp3AndTexdp3tex) {
  // TC(1).t0 = 0.5*0.5 + 0.25*1 + 1*0.25 = 0.75
  Inputs in;
  in.stages[0].texture = Solid({0.5f, 1, 0.25f, 1});
  in.texcoords[1].value = {0.5f, 0.25f, 1, 1};
  ExpectColor(RunPixel("ps.1.2\ntex t0\ntexdp3 t1, t0\nmov r0, t1\n", "float", in),
              {0.75f, 0.75f, 0.75f, 0.75f});
  // A 1d texture with R codes 0, 64, 128, 192: 0.75 * 4 = 3 -> texel 3.
  in.stages[1].texture = std::make_shared<const Texture>(
      *MakeTexture(TextureType::k1d, 4, 1, 1, TexelFormat::kRgba8,
                   {0, 0, 0, 255, 64, 0, 0, 255, 128, 0, 0, 255, 192, 0, 0, 255}));
  EXPECT_EQ(RunPixel("ps.1.2\ntex t0\ntexdp3tex t1, t0\nmov r0, t1\n", "float", in).rgba8,
            (Rgba8{192, 0, 0, 255}));
}

TEST(TextureOpsTest, TexcrdDwAndZeroDenominator) {
  Inputs in;
  // (0.5, 0.25) / 2 = (0.25, 0.125); blue and alpha of r0 stay 0.
  in.texcoords[0].value = {0.5f, 0.25f, 7, 2};
  ExpectColor(RunPixel("ps.1.4\ntexcrd r0.rg, t0_dw.xyw\n", "float", in), {0.25f, 0.125f, 0, 0});
  // w = 0: both become 1.
  in.texcoords[0].value = {0.5f, 0.25f, 7, 0};
  ExpectColor(RunPixel("ps.1.4\ntexcrd r0.rg, t0_dw.xyw\n", "float", in), {1, 1, 0, 0});
  // texcrd does not clamp.
  in.texcoords[0].value = {1.5f, -2, 0.25f, 1};
  ExpectColor(RunPixel("ps.1.4\ntexcrd r0.rgb, t0\n", "float", in), {1.5f, -2, 0.25f, 0});
}

TEST(TextureOpsTest, TexldDzAndDw) {
  Inputs in;
  in.stages[2].texture = Grid(4);
  // r1 = (0.125, 0.0625, 0.25); _dz: (0.5, 0.25) -> texel (2, 1).
  in.texcoords[1].value = {0.125f, 0.0625f, 0.25f, 1};
  const char* dz = "ps.1.4\ntexcrd r1.rgb, t1\nphase\ntexld r2, r1_dz\nmov r0, r2\n";
  EXPECT_EQ(RunPixel(dz, "float", in).rgba8, (Rgba8{128, 64, 0, 255}));
  // z = 0: (1, 1) -> floor(4) wraps to texel (0, 0).
  in.texcoords[1].value = {0.125f, 0.0625f, 0, 1};
  EXPECT_EQ(RunPixel(dz, "float", in).rgba8, (Rgba8{0, 0, 0, 255}));
  // texld with _dw from a t# : (1.25, 0.25) / 2 = (0.625, 0.125) -> texel (2, 0).
  in.texcoords[0].value = {1.25f, 0.25f, 0, 2};
  EXPECT_EQ(RunPixel("ps.1.4\ntexld r2, t0_dw.xyw\nmov r0, r2\n", "float", in).rgba8,
            (Rgba8{128, 0, 0, 255}));
}

TEST(TextureOpsTest, Texdepth) {
  const char* text = "ps.1.4\ntexcrd r5.rgb, t0\nphase\ntexdepth r5\nmov r0, c0\n";
  auto depth = [&](Float4 tc) {
    Inputs in;
    in.texcoords[0].value = tc;
    Trace t = RunPixel(text, "float", in);
    EXPECT_TRUE(t.depth_written);
    return t.depth;
  };
  EXPECT_EQ(depth({0.25f, 0.5f, 0, 1}), 0.5f);   // 0.25 / 0.5
  EXPECT_EQ(depth({0.25f, 0, 0, 1}), 1.0f);      // g = 0
  EXPECT_EQ(depth({-0.25f, 0.5f, 0, 1}), 0.0f);  // -0.5 -> 0
  EXPECT_EQ(depth({1, 0.5f, 0, 1}), 1.0f);       // 2 -> 1
}

TEST(TextureOpsTest, ShadersWithoutDepthDoNotWriteIt) {
  EXPECT_FALSE(RunPixel("ps.1.1\nmov r0, c0\n").depth_written);
}

}  // namespace
}  // namespace ps1x::interp
