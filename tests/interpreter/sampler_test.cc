// The CPU sampler against Vulkan's formulas (sampler.h): point and linear filtering, every
// address mode, weight precision, volumes and cube face selection.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/texture/sampler.h"

namespace ps1x::tex {
namespace {

// A w x 1 rgba32f texture whose texel i holds (i, 0, 0, 1).
Texture Ramp(int w) {
  std::vector<Float4> texels;
  for (int i = 0; i < w; ++i) texels.push_back({float(i), 0, 0, 1});
  return *MakeFloatTexture(TextureType::k2d, w, 1, 1, texels);
}

float SampleR(const Texture& t, const SamplerState& s, float u, float v = 0.5f) {
  const float coord[4] = {u, v, 0, 1};
  return SampleTexture(t, s, coord)[0];
}

TEST(SamplerTest, PointPicksFloorOfUTimesWidth) {
  Texture t = Ramp(2);
  SamplerState s;
  EXPECT_EQ(SampleR(t, s, 0.49f), 0);  // floor(0.98) = 0
  EXPECT_EQ(SampleR(t, s, 0.5f), 1);   // floor(1.0) = 1
  EXPECT_EQ(SampleR(t, s, 0.999f), 1);
}

TEST(SamplerTest, PointAddressModes) {
  // Width 4. u = -0.125 -> x = -0.5 -> i = -1; u = 1.125 -> i = 4; u = 1.375 -> i = 5.
  Texture t = Ramp(4);
  SamplerState s;
  s.border = {9, 9, 9, 9};
  struct Case {
    AddressMode mode;
    float at_m1, at_4, at_5;
  };
  // wrap: i mod 4 -> 3, 0, 1. clamp: 0, 3, 3. mirror: t = i mod 8 -> 7, 4, 5 -> 2*4-1-t =
  // 0, 3, 2. border: the border colour outside [0, 3].
  const Case cases[] = {{AddressMode::kWrap, 3, 0, 1},
                        {AddressMode::kClamp, 0, 3, 3},
                        {AddressMode::kMirror, 0, 3, 2},
                        {AddressMode::kBorder, 9, 9, 9}};
  for (const Case& c : cases) {
    s.SetAddress(c.mode);
    EXPECT_EQ(SampleR(t, s, -0.125f), c.at_m1) << int(c.mode);
    EXPECT_EQ(SampleR(t, s, 1.125f), c.at_4) << int(c.mode);
    EXPECT_EQ(SampleR(t, s, 1.375f), c.at_5) << int(c.mode);
    EXPECT_EQ(SampleR(t, s, 0.375f), 1) << int(c.mode);  // inside: floor(1.5) = 1
  }
}

TEST(SamplerTest, PointWrapOfANonPowerOfTwoTakesTheFractionFirstOnLavapipe) {
  // Width 3, u = float(-4/3) = -1.33333337. Vulkan's formula: u*3 = -4.00000011 rounds to
  // -4.0, floor -4, -4 mod 3 = 2. llvmpipe: fract(u) = u + 2 = 0.666666627 (exact), times 3 =
  // 2 - 2^-23 (exact), truncated to 1. Mirror: h = u/2 = -0.666666687, h - roundeven(h) =
  // 0.333333313, m = 0.666666627, m*3 = 2 - 2^-23 -> 1; Vulkan's mirror of texel -4 is 2.
  Texture t = Ramp(3);
  SamplerState s;
  FilterModel plain;
  plain.math = FilterMath::kFloat;
  const float u = -4.0f / 3.0f;
  const float coord[4] = {u, 0.5f, 0, 1};
  for (AddressMode mode : {AddressMode::kWrap, AddressMode::kMirror}) {
    s.SetAddress(mode);
    EXPECT_EQ(SampleTexture(t, s, coord)[0], 1) << int(mode);
    EXPECT_EQ(SampleTexture(t, s, coord, plain)[0], 2) << int(mode);
  }
  // A power of two wraps after the floor: width 4, u*4 = -5.33333349 -> -6 & 3 = 2.
  Texture t4 = Ramp(4);
  s.SetAddress(AddressMode::kWrap);
  EXPECT_EQ(SampleTexture(t4, s, coord)[0], 2);
  // The fraction of a NaN, and of a value just below an integer that rounds to 1, is kept
  // below 1: the last texel.
  const float nan_coord[4] = {std::nanf(""), 0.5f, 0, 1};
  EXPECT_EQ(SampleTexture(t, s, nan_coord)[0], 2);
  const float tiny[4] = {-1e-10f, 0.5f, 0, 1};  // -1e-10 - floor = 1.0 after rounding
  EXPECT_EQ(SampleTexture(t, s, tiny)[0], 2);
}

TEST(SamplerTest, AddressModesPerAxis) {
  // 2x2 texture; u wraps, v clamps: (u, v) = (1.25, 1.25) -> x = floor(2.5) = 2 -> 0,
  // y = 2 -> 1. Texel (x, y) holds R = x + 2y, so R = 2.
  auto t = *MakeFloatTexture(TextureType::k2d, 2, 2, 1,
                             {{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}, {3, 0, 0, 1}});
  SamplerState s;
  s.address = {AddressMode::kWrap, AddressMode::kClamp, AddressMode::kWrap};
  EXPECT_EQ(SampleR(t, s, 1.25f, 1.25f), 2);
}

TEST(SamplerTest, Linear) {
  // Width 2, texels 0 and 1. x = u*2 - 0.5.
  Texture t = Ramp(2);
  SamplerState s;
  s.filter = Filter::kLinear;
  s.SetAddress(AddressMode::kClamp);
  EXPECT_EQ(SampleR(t, s, 0.5f), 0.5f);     // x = 0.5: half of each
  EXPECT_EQ(SampleR(t, s, 0.25f), 0.0f);    // x = 0: texel 0 only
  EXPECT_EQ(SampleR(t, s, 0.375f), 0.25f);  // x = 0.25
  EXPECT_EQ(SampleR(t, s, 0.0f), 0.0f);     // x = max(-0.5, 0) = 0: texel 0 only
  EXPECT_EQ(SampleR(t, s, 1.0f), 1.0f);     // x = min(2, 2) - 0.5 = 1.5: i0 = 1, i1 = min(2, 1)
  // wrap at the left edge: i0 = -1 -> 1: 0.5*1 + 0.5*0 = 0.5
  s.SetAddress(AddressMode::kWrap);
  EXPECT_EQ(SampleR(t, s, 0.0f), 0.5f);
  // border 4: 0.5*4 + 0.5*0 = 2
  s.SetAddress(AddressMode::kBorder);
  s.border = {4, 4, 4, 4};
  EXPECT_EQ(SampleR(t, s, 0.0f), 2.0f);
}

TEST(SamplerTest, BilinearWeights) {
  // 2x2, R = x + 2y; at (0.5, 0.375): a = 0.5, b = 0.25 (x' = 0.5, y' = 0.25).
  // w00 = 0.375, w10 = 0.375, w01 = 0.125, w11 = 0.125:
  // 0.375*0 + 0.375*1 + 0.125*2 + 0.125*3 = 1.0
  auto t = *MakeFloatTexture(TextureType::k2d, 2, 2, 1,
                             {{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}, {3, 0, 0, 1}});
  SamplerState s;
  s.filter = Filter::kLinear;
  s.SetAddress(AddressMode::kClamp);
  EXPECT_EQ(SampleR(t, s, 0.5f, 0.375f), 1.0f);
}

TEST(SamplerTest, FixedSubtexelWeights) {
  // u = 0.3: s*n = 0.6f; 8 bits: floor(0.6f * 256 = 153.6) = 153, minus 128 = 25:
  // i0 = 0, w = 25/256 (float weights: x - 0.5 = 0.100000024).
  Texture t = Ramp(2);
  SamplerState s;
  s.filter = Filter::kLinear;
  s.SetAddress(AddressMode::kClamp);
  FilterModel fixed;
  fixed.math = FilterMath::kFixed;
  const float u[4] = {0.3f, 0, 0, 1};
  EXPECT_EQ(SampleTexture(t, s, u, fixed)[0], 25.0f / 256.0f);
  // 4 bits: floor(0.6f * 16 = 9.6) = 9, minus 8 = 1: w = 1/16.
  fixed.subtexel_bits = 4;
  EXPECT_EQ(SampleTexture(t, s, u, fixed)[0], 0.0625f);
  // Left of the first texel centre: u = 0.1, floor(0.2f * 256 = 51.2) - 128 = -77:
  // i0 = floor(-77 / 256) = -1 (clamped to 0), w = (-77 mod 256) / 256 = 179/256; both taps
  // are texel 0 after the clamp: 0.
  fixed.subtexel_bits = 8;
  const float left[4] = {0.1f, 0, 0, 1};
  EXPECT_EQ(SampleTexture(t, s, left, fixed)[0], 0.0f);
  // Float weights: 0.6f - 0.5f.
  FilterModel plain;
  plain.math = FilterMath::kFloat;
  EXPECT_EQ(SampleTexture(t, s, u, plain)[0], 0.6f - 0.5f);
}

TEST(SamplerTest, LavapipeLerpIsFused) {
  // Texels 0.2f and 0.9f at u = 0.35: w = (0.35f * 2) - 0.5f, and the result is
  // fma(w, 0.9f - 0.2f, 0.2f): the exact w * d + 0.2f (exact in double) rounded once.
  auto t = *MakeFloatTexture(TextureType::k1d, 2, 1, 1, {{0.2f, 0, 0, 1}, {0.9f, 0, 0, 1}});
  SamplerState s;
  s.filter = Filter::kLinear;
  s.SetAddress(AddressMode::kClamp);
  const float w = (0.35f * 2.0f) - 0.5f;
  const float d = 0.9f - 0.2f;
  const float fused = float(double(w) * double(d) + double(0.2f));
  const float separate = (w * d) + 0.2f;
  ASSERT_NE(fused, separate);  // the case tells the two apart
  EXPECT_EQ(SampleR(t, s, 0.35f), fused);
}

TEST(SamplerTest, LavapipeWrapNonPowerOfTwo) {
  // Width 3, R = texel index. u = -0.1: fract(u) = 0.9f (rounded), x = 0.9f*3 - 0.5 = 2.2:
  // i0 = 2, i1 = 0, w = 2.2 - 2: 2 + w * (0 - 2).
  Texture t = Ramp(3);
  SamplerState s;
  s.filter = Filter::kLinear;
  const float f = -0.1f - std::floor(-0.1f);
  const float x = (f * 3.0f) - 0.5f;
  const float w = x - 2.0f;
  EXPECT_EQ(SampleR(t, s, -0.1f), std::fma(w, -2.0f, 2.0f));
  // u = 0.1: x = 0.3f*... = -0.2 < 0: i0 = 2 (the last texel), i1 = 0, w = 0.8.
  const float x2 = (0.1f * 3.0f) - 0.5f;
  const float w2 = x2 - std::floor(x2);
  EXPECT_EQ(SampleR(t, s, 0.1f), std::fma(w2, 0.0f - 2.0f, 2.0f));
}

TEST(SamplerTest, LavapipeMirror) {
  // Width 2, R = index. u = 1.25: h = 0.625, h - roundeven(h) = -0.375, |2 * that| = 0.75,
  // x = 1.5 - 0.5 = 1: i0 = 1, w = 0: texel 1. u = -0.25: m = 0.25 -> x = 0: texel 0.
  Texture t = Ramp(2);
  SamplerState s;
  s.filter = Filter::kLinear;
  s.SetAddress(AddressMode::kMirror);
  EXPECT_EQ(SampleR(t, s, 1.25f), 1.0f);
  EXPECT_EQ(SampleR(t, s, -0.25f), 0.0f);
  // u = 1.125: m = 0.875, x = 1.25: i0 = 1, i1 = min(2, 1) = 1: texel 1.
  EXPECT_EQ(SampleR(t, s, 1.125f), 1.0f);
  // u = 0.0: x = -0.5: i0 = max(-1, 0) = 0, i1 = 0: texel 0.
  EXPECT_EQ(SampleR(t, s, 0.0f), 0.0f);
}

TEST(SamplerTest, TrilinearVolume) {
  // 2x2x2, R = x + 2y + 4z; the centre weighs each texel 1/8: (0 + ... + 7) / 8 = 3.5.
  std::vector<Float4> texels;
  for (int i = 0; i < 8; ++i) texels.push_back({float(i), 0, 0, 1});
  auto t = *MakeFloatTexture(TextureType::k3d, 2, 2, 2, texels);
  SamplerState s;
  s.filter = Filter::kLinear;
  const float centre[4] = {0.5f, 0.5f, 0.5f, 1};
  EXPECT_EQ(SampleTexture(t, s, centre)[0], 3.5f);
  // Point: (0.75, 0.25, 0.75) -> (1, 0, 1) -> 1 + 4 = 5.
  s.filter = Filter::kPoint;
  const float p[4] = {0.75f, 0.25f, 0.75f, 1};
  EXPECT_EQ(SampleTexture(t, s, p)[0], 5.0f);
}

TEST(SamplerTest, OneDimensionalIgnoresV) {
  Texture t = *MakeFloatTexture(TextureType::k1d, 4, 1, 1,
                                {{0, 0, 0, 1}, {1, 0, 0, 1}, {2, 0, 0, 1}, {3, 0, 0, 1}});
  SamplerState s;
  EXPECT_EQ(SampleR(t, s, 0.6f, 123.0f), 2);  // floor(2.4)
}

TEST(SamplerTest, CubeFaceSelection) {
  // Major axis and sign pick the face, Vulkan order +X -X +Y -Y +Z -Z.
  EXPECT_EQ(SelectCubeFace(1, 0.5f, -0.5f).face, 0);
  EXPECT_EQ(SelectCubeFace(-1, 0.5f, -0.5f).face, 1);
  EXPECT_EQ(SelectCubeFace(0.5f, 1, -0.5f).face, 2);
  EXPECT_EQ(SelectCubeFace(0.5f, -1, -0.5f).face, 3);
  EXPECT_EQ(SelectCubeFace(0.5f, -0.5f, 1).face, 4);
  EXPECT_EQ(SelectCubeFace(0.5f, -0.5f, -1).face, 5);
  // Ties (Vulkan's rule, lavapipe): Z wins over Y and X, Y over X.
  EXPECT_EQ(SelectCubeFace(1, 1, 1).face, 4);
  EXPECT_EQ(SelectCubeFace(0, -1, 1).face, 4);
  EXPECT_EQ(SelectCubeFace(-1, -1, 0.5f).face, 3);
  EXPECT_EQ(SelectCubeFace(1, 0.5f, -1).face, 5);
  // The other rule: X, then Y.
  EXPECT_EQ(SelectCubeFace(1, 1, 1, CubeTieRule::kXYZ).face, 0);
  EXPECT_EQ(SelectCubeFace(0, -1, 1, CubeTieRule::kXYZ).face, 3);
  EXPECT_TRUE(OnCubeTie(1, 1, 1));
  EXPECT_TRUE(OnCubeTie(-0.5f, 0.5f, 0.25f));
  EXPECT_FALSE(OnCubeTie(1, 0.999f, 1.001f));
  EXPECT_FALSE(OnCubeTie(0, 0, 0));
  // The sign bit picks the face: -0 is negative.
  EXPECT_EQ(SelectCubeFace(0.5f, 0.25f, -0.0f, CubeTieRule::kZYX).face, 0);
  // Face coordinates: s = sc * (0.5 / |ma|) + 0.5: +X at (2, 1, -1): sc = 1, tc = -1:
  // s = 0.25 + 0.5, t = -0.25 + 0.5.
  CubeFaceCoord c = SelectCubeFace(2, 1, -1);
  EXPECT_EQ(c.face, 0);
  EXPECT_EQ(c.s, 0.75f);
  EXPECT_EQ(c.t, 0.25f);
}

TEST(SamplerTest, SeamlessCubeEdge) {
  // A 2x2 cube whose face f texel (x, y) reads 10f + 2y + x. On +Z (face 4), direction
  // (-1, 0.5, 1): s = -1 * 0.5 + 0.5 = 0, t = -0.5 * 0.5 + 0.5 = 0.25. x = 0*2 - 0.5 = -0.5:
  // x0 = -1 falls off the left edge (to -X, face 1: x = max = 1, y = t); w = 0.5.
  // y = 0.25*2 - 0.5 = 0: y0 = 0, wy = 0. Taps: (-X, 1, 0) = 11 and (+Z, 0, 0) = 40:
  // lerp(0.5, 11, 40) = 25.5.
  std::vector<Float4> texels;
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) texels.push_back({float(10 * f + 2 * y + x), 0, 0, 1});
  auto t = *MakeFloatTexture(TextureType::kCube, 2, 2, 1, texels);
  SamplerState s;
  s.filter = Filter::kLinear;
  const float dir[4] = {-1, 0.5f, 1, 1};
  EXPECT_EQ(SampleTexture(t, s, dir)[0], 25.5f);
  // Without seamless filtering (filter=float) the tap is clamped to the face: 40.
  FilterModel plain;
  plain.math = FilterMath::kFloat;
  EXPECT_EQ(SampleTexture(t, s, dir, plain)[0], 40.0f);
}

TEST(SamplerTest, CubeFaceCoordinates) {
  // Direction (x, y, z) = (0.5, -0.25, ...) scaled so |major| = 1; s = 0.5*sc + 0.5.
  struct Case {
    float x, y, z;
    int face;
    float s, t;
  };
  // +X: sc = -z, tc = -y     -X: sc = z, tc = -y     +Y: sc = x, tc = z
  // -Y: sc = x, tc = -z      +Z: sc = x, tc = -y     -Z: sc = -x, tc = -y
  const Case cases[] = {
      {1, -0.25f, 0.5f, 0, 0.25f, 0.625f},   // sc = -0.5, tc = 0.25
      {-1, -0.25f, 0.5f, 1, 0.75f, 0.625f},  // sc = 0.5, tc = 0.25
      {0.5f, 1, -0.25f, 2, 0.75f, 0.375f},   // sc = 0.5, tc = -0.25
      {0.5f, -1, -0.25f, 3, 0.75f, 0.625f},  // sc = 0.5, tc = 0.25
      {0.5f, -0.25f, 1, 4, 0.75f, 0.625f},   // sc = 0.5, tc = 0.25
      {0.5f, -0.25f, -1, 5, 0.25f, 0.625f},  // sc = -0.5, tc = 0.25
  };
  for (const Case& c : cases) {
    CubeFaceCoord fc = SelectCubeFace(c.x, c.y, c.z);
    EXPECT_EQ(fc.face, c.face);
    EXPECT_EQ(fc.s, c.s) << "face " << c.face;
    EXPECT_EQ(fc.t, c.t) << "face " << c.face;
  }
  // The magnitude of the direction does not matter: (4, -1, 2) = 4 * (1, -0.25, 0.5).
  CubeFaceCoord scaled = SelectCubeFace(4, -1, 2);
  EXPECT_EQ(scaled.s, 0.25f);
  EXPECT_EQ(scaled.t, 0.625f);
}

TEST(SamplerTest, CubeSamplesTheSelectedFace) {
  // Six 1x1 faces holding their face number.
  std::vector<Float4> texels;
  for (int f = 0; f < 6; ++f) texels.push_back({float(f), 0, 0, 1});
  auto t = *MakeFloatTexture(TextureType::kCube, 1, 1, 1, texels);
  SamplerState s;
  const float dirs[6][4] = {{2, 0, 0, 1},  {-2, 0, 0, 1}, {0, 2, 0, 1},
                            {0, -2, 0, 1}, {0, 0, 2, 1},  {0, 0, -2, 1}};
  for (int f = 0; f < 6; ++f) EXPECT_EQ(SampleTexture(t, s, dirs[f])[0], float(f));
}

TEST(SamplerTest, UnboundStageAndBadCoordinates) {
  StageState stage;
  const float c[4] = {0.5f, 0.5f, 0, 1};
  EXPECT_EQ(Sample(stage, c), (Float4{0, 0, 0, 1}));
  // NaN and infinite coordinates never crash. On lavapipe a NaN reads texel 0 (wrap of a
  // power of two: int(NaN) = INT32_MIN, & 3 = 0), and with clamp to edge s*n outside the
  // int32 range (infinity too) converts to INT32_MIN, which clamps to texel 0. Vulkan's
  // formula (kFloat) reads NaN as 0 and clamps infinity to the last texel.
  Texture t = Ramp(4);
  stage.texture = std::make_shared<const Texture>(t);
  FilterModel plain;
  plain.math = FilterMath::kFloat;
  const float nan_c[4] = {std::nanf(""), 0, 0, 1};
  EXPECT_EQ(Sample(stage, nan_c)[0], 0);
  EXPECT_EQ(Sample(stage, nan_c, plain)[0], 0);
  const float inf_c[4] = {INFINITY, -INFINITY, 0, 1};
  const float big_c[4] = {3e9f, 0.5f, 0, 1};  // 1.2e10 texels
  stage.sampler.SetAddress(AddressMode::kClamp);
  EXPECT_EQ(Sample(stage, inf_c)[0], 0);
  EXPECT_EQ(Sample(stage, big_c)[0], 0);
  EXPECT_EQ(Sample(stage, inf_c, plain)[0], 3);
  EXPECT_EQ(Sample(stage, big_c, plain)[0], 3);
}

}  // namespace
}  // namespace ps1x::tex
