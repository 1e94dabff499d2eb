#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::scene {
namespace {

// Loads `json`, renders it in the float profile and returns the output.
interp::Output Render(const std::string& json) {
  LoadResult r = LoadSceneText("scene.json", json);
  EXPECT_TRUE(r.scene) << r.messages;
  interp::Output out;
  if (!r.scene) return out;
  auto model = ResolveNumericModel("float", r.scene->program.version.code());
  EXPECT_TRUE(model) << model.error().message;
  EXPECT_EQ(test::ErrorOf(RenderReference(*r.scene, *model, &out)), "");
  return out;
}

std::array<uint8_t, 4> Px(const interp::Output& out, int x, int y) {
  return out.rgba8.at(size_t(y) * out.width + x);
}

TEST(TexelConventionTest, Row0IsTheTopRow) {
  // A 2 x 2 target with t0 = (u, v) at pixel centres: (0.25, 0.25), (0.75, 0.25), ...
  // Point sampling reads texel (floor(2u), floor(2v)); texels are listed row 0 first, so
  // pixel (x, y) shows texel number y * 2 + x.
  interp::Output out = Render(R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n",
    "size": [2, 2],
    "inputs": {"t0": {"top_left": [0, 0], "top_right": [1, 0], "bottom_left": [0, 1]}},
    "textures": {"0": {"type": "2d", "size": [2, 2], "format": "rgba8", "filter": "point",
      "texels": [[10, 0, 0, 255], [20, 0, 0, 255], [30, 0, 0, 255], [40, 0, 0, 255]]}}})");
  ASSERT_EQ(out.rgba8.size(), 4u);
  EXPECT_EQ(Px(out, 0, 0)[0], 10);
  EXPECT_EQ(Px(out, 1, 0)[0], 20);
  EXPECT_EQ(Px(out, 0, 1)[0], 30);
  EXPECT_EQ(Px(out, 1, 1)[0], 40);
}

TEST(TexelConventionTest, VolumeSlicesFollowRows) {
  // 1 x 1 x 2 volume: slice z = 0 is listed first. w = 0.25 reads slice 0, w = 0.75 slice 1.
  for (auto [w, want] : {std::pair{0.25, 11}, std::pair{0.75, 22}}) {
    interp::Output out = Render(R"({"shader_source": "ps.1.4\ntexld r0, t0\n", "size": [1, 1],
      "inputs": {"t0": [0.5, 0.5, )" +
                                std::to_string(w) + R"(]},
      "textures": {"0": {"type": "3d", "size": [1, 1, 2], "format": "rgba8",
        "texels": [[11, 0, 0, 255], [22, 0, 0, 255]]}}})");
    ASSERT_EQ(out.rgba8.size(), 1u);
    EXPECT_EQ(Px(out, 0, 0)[0], want) << "w = " << w;
  }
}

TEST(TexelConventionTest, CubeFacesInVulkanOrder) {
  // Faces are listed +X, -X, +Y, -Y, +Z, -Z; the direction along each axis picks its face.
  const char* dirs[6] = {"[1, 0, 0]",  "[-1, 0, 0]", "[0, 1, 0]",
                         "[0, -1, 0]", "[0, 0, 1]",  "[0, 0, -1]"};
  for (int face = 0; face < 6; ++face) {
    interp::Output out = Render(std::string(R"({"shader_source": "ps.1.4\ntexld r0, t0\n",
      "size": [1, 1], "inputs": {"t0": )") +
                                dirs[face] + R"(},
      "textures": {"0": {"type": "cube", "size": 1, "format": "rgba8",
        "texels": [[10, 0, 0, 255], [20, 0, 0, 255], [30, 0, 0, 255], [40, 0, 0, 255],
                   [50, 0, 0, 255], [60, 0, 0, 255]]}}})");
    ASSERT_EQ(out.rgba8.size(), 1u);
    EXPECT_EQ(Px(out, 0, 0)[0], 10 * (face + 1)) << "face " << face;
  }
}

TEST(TexelConventionTest, SignedCodesDecodeAsD3D) {
  // v8u8 [-128, 127]: U = -1 (most negative code), V = +1; missing B and A read 1.
  // r0 = t0_bx2 would need unsigned data; instead add 1 and halve: (x + 1) / 2 in
  // float is 0 for U, 1 for V, 1 for B and A -> rgba8 (0, 255, 255, 255).
  interp::Output out =
      Render(R"({"shader_source": "ps.1.1\ndef c0, 1, 1, 1, 1\ntex t0\nadd_d2 r0, t0, c0\n",
    "size": [1, 1], "inputs": {"t0": [0.5, 0.5]},
    "textures": {"0": {"type": "2d", "size": [1, 1], "format": "v8u8", "texels": [[-128, 127]]}}})");
  ASSERT_EQ(out.rgba8.size(), 1u);
  EXPECT_EQ(Px(out, 0, 0), (std::array<uint8_t, 4>{0, 255, 255, 255}));
}

TEST(GeneratorTest, NormalizeCubeFaceCentres) {
  // Size 1: each face's only texel points along its axis. +X = (1, 0, 0) encodes as
  // round(255 * (n * 0.5 + 0.5)) = (255, 128, 128) (127.5 rounds half away from zero).
  tex::Texture t = GenerateNormalizeCube(1, TexelFormat::kRgba8);
  ASSERT_EQ(t.faces, 6);
  ASSERT_EQ(t.codes.size(), 24u);
  const double want[6][3] = {{255, 128, 128}, {0, 128, 128},   {128, 255, 128},
                             {128, 0, 128},   {128, 128, 255}, {128, 128, 0}};
  for (int f = 0; f < 6; ++f)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(t.codes[f * 4 + c], want[f][c]) << f << " " << c;
  EXPECT_EQ(t.codes[3], 255);
}

TEST(GeneratorTest, NormalizeCubeCornerTexel) {
  // Size 2, face +X, texel (0, 0): sc = tc = -0.5, direction (1, -tc, -sc) = (1, 0.5, 0.5),
  // length sqrt(1.5) = 1.224745; n = (0.816497, 0.408248, 0.408248);
  // codes round(255 * (n / 2 + 0.5)) = round(231.603) = 232, round(179.552) = 180.
  tex::Texture t = GenerateNormalizeCube(2, TexelFormat::kRgba8);
  EXPECT_EQ(t.codes[0], 232);
  EXPECT_EQ(t.codes[1], 180);
  EXPECT_EQ(t.codes[2], 180);
  // Signed: round(127 * n) = round(103.695) = 104, round(51.847) = 52.
  tex::Texture s = GenerateNormalizeCube(2, TexelFormat::kQ8w8v8u8);
  EXPECT_EQ(s.format, TexelFormat::kQ8w8v8u8);
  EXPECT_EQ(s.codes[0], 104);
  EXPECT_EQ(s.codes[1], 52);
  EXPECT_EQ(s.codes[2], 52);
  EXPECT_EQ(s.codes[3], 127);
}

TEST(GeneratorTest, PowTable) {
  // size 4, exponent 2: y_i = ((i + 0.5) / 4)^2 = 0.015625, 0.140625, 0.390625, 0.765625;
  // 8 bits: round(255 y) = round(3.98) = 4, round(35.86) = 36, round(99.61) = 100,
  // round(195.23) = 195; 16 bits: round(65535 y) = 1024 (1023.98), 9216 (9215.86),
  // 25600 (25599.6), 50175 (50175.23).
  Texture t;
  t.type = TextureType::k1d;
  t.size = {4, 1, 1};
  t.exponent = 2;
  t.bits = 8;
  tex::Texture p8 = GeneratePow(t);
  ASSERT_EQ(p8.codes.size(), 16u);
  EXPECT_EQ(p8.codes[0], 4);
  EXPECT_EQ(p8.codes[4], 36);
  EXPECT_EQ(p8.codes[8], 100);
  EXPECT_EQ(p8.codes[12], 195);
  EXPECT_EQ(p8.codes[13], 195);
  EXPECT_EQ(p8.codes[15], 255);
  t.bits = 16;
  tex::Texture p16 = GeneratePow(t);
  ASSERT_EQ(p16.codes.size(), 4u);
  EXPECT_EQ(p16.format, TexelFormat::kL16);
  EXPECT_EQ(p16.codes[0], 1024);
  EXPECT_EQ(p16.codes[1], 9216);
  EXPECT_EQ(p16.codes[2], 25600);
  EXPECT_EQ(p16.codes[3], 50175);
}

TEST(GeneratorTest, Checker) {
  // 4 x 2 with cells of 2 x 1: (0,0) A, (2,0) B, (0,1) B, (2,1) A.
  Texture t;
  t.size = {4, 2, 1};
  t.cell = {2, 1};
  t.colors = {{{1, 2, 3, 4}, {5, 6, 7, 8}}};
  tex::Texture c = GenerateChecker(t);
  ASSERT_EQ(c.codes.size(), 32u);
  auto first = [&](int x, int y) { return c.codes[(size_t(y) * 4 + x) * 4]; };
  EXPECT_EQ(first(0, 0), 1);
  EXPECT_EQ(first(1, 0), 1);
  EXPECT_EQ(first(2, 0), 5);
  EXPECT_EQ(first(0, 1), 5);
  EXPECT_EQ(first(2, 1), 1);
}

TEST(SolidTextureTest, SolidIsAFloatTexel) {
  // solid 0.25 is sampled as 0.25f exactly (not an 8-bit code): the float output is
  // round_even(0.25 * 255 = 63.75) = 64, and 0.75 gives round_even(191.25) = 191.
  interp::Output out = Render(R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n",
    "size": [1, 1], "inputs": {"t0": [0.5, 0.5]},
    "textures": {"0": {"type": "2d", "solid": [0.25, 0.75, 0, 1]}}})");
  ASSERT_EQ(out.rgba8.size(), 1u);
  EXPECT_EQ(Px(out, 0, 0), (std::array<uint8_t, 4>{64, 191, 0, 255}));
}

}  // namespace
}  // namespace ps1x::scene
