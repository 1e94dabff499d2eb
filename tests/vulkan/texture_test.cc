// Texture upload and sampling: decoded float texels come back bit-exact through point
// sampling, for 1d, 2d, 3d and cube images, and the sampler's address modes and border
// colour reach Vulkan.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "runtime/vulkan/draw.h"
#include "tests/vulkan/vulkan_test_env.h"

namespace ps1x::vulkan::testing {
namespace {

using TextureTest = VulkanTest;

std::shared_ptr<tex::Texture> MakeTexture(TextureType type, int w, int h, int d,
                                          std::vector<Float4> texels) {
  auto t = std::make_shared<tex::Texture>();
  t->type = type;
  t->width = w;
  t->height = h;
  t->depth = d;
  t->faces = type == TextureType::kCube ? 6 : 1;
  t->format = tex::TexelFormat::kRgba32f;
  t->texels = std::move(texels);
  return t;
}

// The GLSL literal of exactly this float (by its bit pattern).
std::string Exact(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  char buf[40];
  std::snprintf(buf, sizeof buf, "uintBitsToFloat(0x%08xu)", bits);
  return buf;
}

// Codes k / 255 (stored as k, toolchain.md) that differ per texel and channel.
Float4 Code(int r, int g, int b, int a) {
  return {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
}

void ExpectCodes(const DrawResult& r, size_t pixel, const int (&codes)[4]) {
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(int(r.rgba8[pixel * 4 + c]), codes[c]) << "pixel " << pixel << " channel " << c;
}

// A 4x3 texture of arbitrary floats, sampled at each texel centre (the framebuffer has the
// texture's size, so gl_FragCoord.xy / size is the centre): the shader compares the sample
// with the exact uploaded value and writes white only on bit equality.
TEST_F(TextureTest, PointSamplingReturnsTheExactTexel) {
  std::vector<Float4> texels;
  for (int i = 0; i < 12; ++i)
    texels.push_back({0.1f * float(i) + 0.0123f, -1.0f / float(i + 3), 1e-6f * float(i), 7.25f});
  DrawRequest req;
  req.width = 4;
  req.height = 3;
  req.textures = {
      TextureBinding{0, 0, MakeTexture(TextureType::k2d, 4, 3, 1, texels), tex::SamplerState{}}};
  std::string table = "  vec4 expected[12] = vec4[12](";
  for (int i = 0; i < 12; ++i) {
    table += i ? ",\n  " : "\n  ";
    table += "vec4(" + Exact(texels[i][0]) + ", " + Exact(texels[i][1]) + ", " +
             Exact(texels[i][2]) + ", " + Exact(texels[i][3]) + ")";
  }
  table += ");\n";
  req.fragment_spirv = Fragment(
      "#version 450\n"
      "layout(set = 0, binding = 0) uniform sampler2D s0;\n"
      "layout(location = 0) out vec4 o;\n"
      "void main() {\n" +
      table +
      "  ivec2 p = ivec2(gl_FragCoord.xy);\n"
      "  vec4 t = texture(s0, gl_FragCoord.xy / vec2(4.0, 3.0));\n"
      "  bvec4 same = equal(t, expected[p.y * 4 + p.x]);\n"
      "  o = vec4(same);\n"
      "}\n");
  DrawResult r = MustDraw(req);
  for (size_t p = 0; p < 12; ++p) ExpectCodes(r, p, {255, 255, 255, 255});
}

// Row 0 of the texel array is the top row (v in [0, 1/h)) and x varies fastest.
TEST_F(TextureTest, TwoDimensionalLayoutIsRowMajorTopFirst) {
  std::vector<Float4> texels;
  for (int i = 0; i < 6; ++i) texels.push_back(Code(10 * i, 100 + i, 200 - i, 255));
  DrawRequest req;
  req.width = 3;
  req.height = 2;
  req.textures = {
      TextureBinding{0, 0, MakeTexture(TextureType::k2d, 3, 2, 1, texels), tex::SamplerState{}}};
  req.fragment_spirv = Fragment(R"(#version 450
layout(set = 0, binding = 0) uniform sampler2D s0;
layout(location = 0) out vec4 o;
void main() { o = texture(s0, gl_FragCoord.xy / vec2(3.0, 2.0)); })");
  DrawResult r = MustDraw(req);
  for (int i = 0; i < 6; ++i) ExpectCodes(r, i, {10 * i, 100 + i, 200 - i, 255});
}

TEST_F(TextureTest, OneDimensionalTexture) {
  DrawRequest req;
  req.width = 4;
  req.height = 1;
  req.textures = {TextureBinding{
      0, 3,
      MakeTexture(TextureType::k1d, 4, 1, 1,
                  {Code(1, 2, 3, 4), Code(5, 6, 7, 8), Code(9, 10, 11, 12), Code(13, 14, 15, 16)}),
      tex::SamplerState{}}};
  req.fragment_spirv = Fragment(R"(#version 450
layout(set = 0, binding = 3) uniform sampler1D s3;
layout(location = 0) out vec4 o;
void main() { o = texture(s3, gl_FragCoord.x / 4.0); })");
  DrawResult r = MustDraw(req);
  for (int i = 0; i < 4; ++i) ExpectCodes(r, i, {4 * i + 1, 4 * i + 2, 4 * i + 3, 4 * i + 4});
}

// 3d layout: x fastest, then y, then the slice z. Pixel (x, y) of the 4x2 target reads texel
// (x % 2, y, x / 2) at its centre.
TEST_F(TextureTest, VolumeTextureLayout) {
  std::vector<Float4> texels;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) texels.push_back(Code(x, y, z, 50 + x + 2 * y + 4 * z));
  DrawRequest req;
  req.width = 4;
  req.height = 2;
  req.textures = {
      TextureBinding{0, 1, MakeTexture(TextureType::k3d, 2, 2, 2, texels), tex::SamplerState{}}};
  req.fragment_spirv = Fragment(R"(#version 450
layout(set = 0, binding = 1) uniform sampler3D s1;
layout(location = 0) out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 uvw = (vec3(p.x % 2, p.y, p.x / 2) + 0.5) / 2.0;
  o = texture(s1, uvw);
})");
  DrawResult r = MustDraw(req);
  for (int y = 0; y < 2; ++y)
    for (int px = 0; px < 4; ++px) {
      const int x = px % 2, z = px / 2;
      ExpectCodes(r, y * 4 + px, {x, y, z, 50 + x + 2 * y + 4 * z});
    }
}

// Cube faces in Vulkan layer order +X, -X, +Y, -Y, +Z, -Z; pixel i looks along axis i.
TEST_F(TextureTest, CubeFacesAreInVulkanOrder) {
  std::vector<Float4> texels;
  for (int f = 0; f < 6; ++f) texels.push_back(Code(40 * f, 255 - f, f, 255));
  DrawRequest req;
  req.width = 6;
  req.height = 1;
  req.textures = {
      TextureBinding{0, 2, MakeTexture(TextureType::kCube, 1, 1, 1, texels), tex::SamplerState{}}};
  req.fragment_spirv = Fragment(R"(#version 450
layout(set = 0, binding = 2) uniform samplerCube s2;
layout(location = 0) out vec4 o;
const vec3 axes[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0),
                             vec3(0, 0, 1), vec3(0, 0, -1));
void main() { o = texture(s2, axes[int(gl_FragCoord.x)]); })");
  DrawResult r = MustDraw(req);
  for (int f = 0; f < 6; ++f) ExpectCodes(r, f, {40 * f, 255 - f, f, 255});
}

// Address modes: u = 1.375 wraps to 0.375 (texel 1 of 4) and clamps to the last texel;
// u = -0.5 with border reads the border colour.
TEST_F(TextureTest, AddressModesAndBorderColour) {
  auto tex =
      MakeTexture(TextureType::k2d, 4, 1, 1,
                  {Code(1, 0, 0, 255), Code(2, 0, 0, 255), Code(3, 0, 0, 255), Code(4, 0, 0, 255)});
  tex::SamplerState wrap, clamp, border;
  wrap.SetAddress(tex::AddressMode::kWrap);
  clamp.SetAddress(tex::AddressMode::kClamp);
  border.SetAddress(tex::AddressMode::kBorder);
  border.border = Code(51, 102, 153, 204);
  DrawRequest req;
  req.width = 3;
  req.height = 1;
  req.textures = {TextureBinding{0, 0, tex, wrap}, TextureBinding{0, 1, tex, clamp},
                  TextureBinding{0, 2, tex, border}};
  req.fragment_spirv = Fragment(R"(#version 450
layout(set = 0, binding = 0) uniform sampler2D s0;
layout(set = 0, binding = 1) uniform sampler2D s1;
layout(set = 0, binding = 2) uniform sampler2D s2;
layout(location = 0) out vec4 o;
void main() {
  int i = int(gl_FragCoord.x);
  if (i == 0) o = texture(s0, vec2(1.375, 0.5));
  else if (i == 1) o = texture(s1, vec2(1.375, 0.5));
  else o = texture(s2, vec2(-0.5, 0.5));
})");
  DrawResult r = MustDraw(req);
  ExpectCodes(r, 0, {2, 0, 0, 255});
  ExpectCodes(r, 1, {4, 0, 0, 255});
  if (ctx().info().custom_border_color) {
    ExpectCodes(r, 2, {51, 102, 153, 204});
    EXPECT_TRUE(r.notes.empty());
  } else {
    // Nearest standard colour of (0.2, 0.4, 0.6, 0.8) is opaque white (distance^2 0.8 vs
    // 0.84 to opaque black and 1.2 to transparent black).
    ExpectCodes(r, 2, {255, 255, 255, 255});
    EXPECT_EQ(r.notes.size(), 1u);
  }
}

// Linear filtering halfway between two texels averages them (0 and 1 -> 0.5 -> 128 or 127
// depending on the filter weight precision, so only the range is checked).
TEST_F(TextureTest, LinearFilterBlendsNeighbours) {
  tex::SamplerState linear;
  linear.filter = tex::Filter::kLinear;
  linear.SetAddress(tex::AddressMode::kClamp);
  DrawRequest req;
  req.width = 1;
  req.height = 1;
  req.textures = {TextureBinding{
      0, 0, MakeTexture(TextureType::k2d, 2, 1, 1, {Code(0, 0, 0, 0), Code(255, 255, 255, 255)}),
      linear}};
  req.fragment_spirv = Fragment(R"(#version 450
layout(set = 0, binding = 0) uniform sampler2D s0;
layout(location = 0) out vec4 o;
void main() { o = texture(s0, vec2(0.5, 0.5)); })");
  DrawResult r = MustDraw(req);
  for (int c = 0; c < 4; ++c) {
    EXPECT_GE(int(r.rgba8[c]), 127);
    EXPECT_LE(int(r.rgba8[c]), 128);
  }
}

}  // namespace
}  // namespace ps1x::vulkan::testing
