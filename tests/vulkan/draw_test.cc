// Draws with hand-written fragment shaders on the headless runtime: constant colour, captured
// gradients, depth, discard, uniforms, timing and request checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "runtime/vulkan/draw.h"
#include "tests/vulkan/vulkan_test_env.h"

namespace ps1x::vulkan::testing {
namespace {

using DrawTest = VulkanTest;

// Expected 8-bit code of a float written to R8G8B8A8_UNORM: the value clamped to [0, 1]
// (Vulkan's UNORM conversion), then round(v * 255) half to even (toolchain.md, "Writing to
// R8G8B8A8_UNORM rounds v*255 half to even").
int Unorm8(float v) {
  return int(std::nearbyint(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// The scene formula for an affine input at pixel (x, y), evaluated in double:
// u = (x + 0.5) / W, v = (y + 0.5) / H, value = TL + u (TR - TL) + v (BL - TL).
double Gradient(const Varying& g, int c, uint32_t x, uint32_t y, uint32_t w, uint32_t h) {
  const double u = (x + 0.5) / w;
  const double v = (y + 0.5) / h;
  return double(g.top_left[c]) + u * (double(g.top_right[c]) - g.top_left[c]) +
         v * (double(g.bottom_left[c]) - g.top_left[c]);
}

// Largest corner magnitude of component c (BR = TR + BL - TL included).
double CornerMagnitude(const Varying& g, int c) {
  const double br = double(g.top_right[c]) + g.bottom_left[c] - g.top_left[c];
  return std::max({std::abs(double(g.top_left[c])), std::abs(double(g.top_right[c])),
                   std::abs(double(g.bottom_left[c])), std::abs(br)});
}

Varying MakeGradient(std::string name, uint32_t location, Float4 tl, Float4 tr, Float4 bl) {
  Varying v;
  v.name = std::move(name);
  v.location = location;
  v.top_left = tl;
  v.top_right = tr;
  v.bottom_left = bl;
  return v;
}

TEST_F(DrawTest, ReportsTheDevice) {
  EXPECT_FALSE(ctx().info().name.empty());
  const char* files = std::getenv("VK_DRIVER_FILES");
  if (files != nullptr && std::string(files).find("lvp_icd") != std::string::npos) {
    EXPECT_NE(ctx().info().name.find("llvmpipe"), std::string::npos) << ctx().info().name;
  }
}

TEST_F(DrawTest, ConstantColourFillsEveryPixel) {
  DrawRequest req;
  req.width = 5;
  req.height = 3;
  // k / 255.0 stores as k for every k (toolchain.md); 0.25 * 255 = 63.75 rounds to 64.
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 0) out vec4 o;
void main() { o = vec4(0.25, 128.0 / 255.0, 191.0 / 255.0, 1.0); })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.rgba8.size(), 5u * 3u * 4u);
  for (size_t p = 0; p < 15; ++p) {
    EXPECT_EQ(r.rgba8[p * 4 + 0], 64) << p;
    EXPECT_EQ(r.rgba8[p * 4 + 1], 128) << p;
    EXPECT_EQ(r.rgba8[p * 4 + 2], 191) << p;
    EXPECT_EQ(r.rgba8[p * 4 + 3], 255) << p;
  }
  EXPECT_TRUE(r.depth.empty());
  EXPECT_TRUE(r.discarded.empty());
  EXPECT_TRUE(r.inputs.empty());
  EXPECT_FALSE(r.timing.has_value());
}

// The captured inputs match the scene formula within a few float ulps, and the main shader
// saw the same values (its UNORM output is the captured value rounded).
TEST_F(DrawTest, CapturesGradientsAsTheShaderSawThem) {
  DrawRequest req;
  req.width = 13;
  req.height = 7;
  req.varyings = {
      MakeGradient("v0", 0, {0, 1, 0.25f, 1}, {1, 0, 0.75f, 1}, {0, 0, 1, 0.5f}),
      MakeGradient("t0", 2, {-3, 2, 0.125f, 1}, {5, 2, -0.5f, 1}, {-3, -7, 0.125f, 1}),
      MakeGradient("t5", 7, {100, 0.001f, 0, 1}, {-100, 0.002f, 0, 1}, {100, 1000, 0, 1}),
  };
  req.capture_inputs = true;
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 0) in vec4 v0;
layout(location = 2) in vec4 t0;
layout(location = 7) in vec4 t5;
layout(location = 0) out vec4 o;
void main() { o = v0 + 0.0 * (t0 + t5); })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.inputs.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const Varying& g = req.varyings[i];
    const CapturedInput& in = r.inputs[i];
    EXPECT_EQ(in.name, g.name);
    EXPECT_EQ(in.location, g.location);
    ASSERT_EQ(in.values.size(), 13u * 7u);
    for (int c = 0; c < 4; ++c) {
      // Plane setup and evaluation are a handful of float32 operations (differences,
      // divisions by the extent, two multiply-adds), each rounding by at most half an ulp of a
      // value no larger than twice the largest corner: 8 ulps of that corner bound them.
      const double tol = 8 * UlpsAt(CornerMagnitude(g, c));
      for (uint32_t y = 0; y < 7; ++y)
        for (uint32_t x = 0; x < 13; ++x)
          EXPECT_NEAR(in.values[y * 13 + x][c], Gradient(g, c, x, y, 13, 7), tol)
              << g.name << "."
              << "xyzw"[c] << " at (" << x << ", " << y << ")";
    }
  }
  // The output is the captured v0 written to UNORM.
  for (size_t p = 0; p < 13u * 7u; ++p)
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(r.rgba8[p * 4 + c], Unorm8(r.inputs[0].values[p][c])) << p;
}

TEST_F(DrawTest, ConstantInputsAreCapturedExactly) {
  DrawRequest req;
  req.width = 4;
  req.height = 4;
  // A constant input has equal corners: every plane gradient is exactly 0.
  req.varyings = {Varying::Constant("v1", 1, {0.1f, -2.5f, 1e-7f, 3.0e6f})};
  req.capture_inputs = true;
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 1) in vec4 v1;
layout(location = 0) out vec4 o;
void main() { o = clamp(v1, 0.0, 1.0); })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.inputs.size(), 1u);
  for (const Float4& v : r.inputs[0].values) EXPECT_EQ(v, req.varyings[0].top_left);
}

// More inputs than attachments per pass: the capture splits into passes (3 + 3 + 2).
TEST_F(DrawTest, CaptureSplitsIntoSeveralPasses) {
  DrawRequest req;
  req.width = 3;
  req.height = 2;
  std::string decls, sum = "vec4(0.0)";
  for (uint32_t i = 0; i < 8; ++i) {
    const float f = float(i);
    req.varyings.push_back(Varying::Constant("in" + std::to_string(i), i, {f, f + 0.5f, -f, 1}));
    decls += "layout(location = " + std::to_string(i) + ") in vec4 i" + std::to_string(i) + ";\n";
    sum += " + i" + std::to_string(i);
  }
  req.capture_inputs = true;
  req.capture_attachments_per_pass = 3;
  req.fragment_spirv =
      Fragment("#version 450\n" + decls +
               "layout(location = 0) out vec4 o;\nvoid main() { o = " + sum + "; }\n");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.inputs.size(), 8u);
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(r.inputs[i].location, i);
    for (const Float4& v : r.inputs[i].values) EXPECT_EQ(v, req.varyings[i].top_left) << i;
  }
}

TEST_F(DrawTest, WritesDepthExactly) {
  DrawRequest req;
  req.width = 8;
  req.height = 4;
  // Corners 0.1, 0.7, 0.3 and BR = 0.9: every value lies in [0, 1].
  req.varyings = {MakeGradient("t0", 2, {0.1f, 0, 0, 1}, {0.7f, 0, 0, 1}, {0.3f, 0, 0, 1})};
  req.capture_inputs = true;
  req.writes_depth = true;
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 2) in vec4 t0;
layout(location = 0) out vec4 o;
void main() { o = vec4(1.0); gl_FragDepth = t0.x; })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.depth.size(), 32u);
  ASSERT_EQ(r.inputs.size(), 1u);
  // D32_SFLOAT stores the shader's float unchanged (all values lie in [0, 1]).
  for (size_t p = 0; p < 32; ++p) {
    EXPECT_EQ(r.depth[p], r.inputs[0].values[p][0]) << p;
    EXPECT_NEAR(r.depth[p], Gradient(req.varyings[0], 0, p % 8, p / 8, 8, 4), 8 * UlpsAt(1.1)) << p;
  }
  EXPECT_TRUE(r.discarded.empty());
}

// Without VK_EXT_depth_range_unrestricted the stored depth is clamped to the viewport's
// [0, 1] range (Vulkan "Depth Replacement"); the shader's value is not.
TEST_F(DrawTest, DepthIsClampedToTheUnitRange) {
  DrawRequest req;
  req.width = 2;
  req.height = 1;
  req.writes_depth = true;
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 0) out vec4 o;
void main() { o = vec4(1.0); gl_FragDepth = gl_FragCoord.x < 1.0 ? -0.5 : 1.5; })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.depth.size(), 2u);
  EXPECT_EQ(r.depth[0], 0.0f);
  EXPECT_EQ(r.depth[1], 1.0f);
}

TEST_F(DrawTest, DiscardKeepsTheClearColourAndIsReported) {
  DrawRequest req;
  req.width = 8;
  req.height = 2;
  // u at pixel centres is (x + 0.5) / 8: x < 4 gives u <= 0.4375 < 0.5, x >= 4 gives >= 0.5625.
  req.varyings = {MakeGradient("t0", 2, {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 0, 1})};
  req.discards = true;
  req.clear_color = {10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 40 / 255.0f};
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 2) in vec4 t0;
layout(location = 0) out vec4 o;
void main() { if (t0.x < 0.5) discard; o = vec4(1.0, 0.0, 1.0, 1.0); })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.discarded.size(), 16u);
  for (uint32_t y = 0; y < 2; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      const size_t p = y * 8 + x;
      const bool killed = x < 4;
      EXPECT_EQ(r.IsDiscarded(x, y), killed) << x << "," << y;
      const int expect[4] = {killed ? 10 : 255, killed ? 20 : 0, killed ? 30 : 255,
                             killed ? 40 : 255};
      for (int c = 0; c < 4; ++c) EXPECT_EQ(r.rgba8[p * 4 + c], expect[c]) << x << "," << y;
    }
  }
  EXPECT_TRUE(r.depth.empty());
}

TEST_F(DrawTest, DiscardedPixelsKeepTheClearDepth) {
  DrawRequest req;
  req.width = 4;
  req.height = 4;
  // u = (x + 0.5) / 4: x = 0, 1 are below 0.5 and discarded.
  req.varyings = {MakeGradient("t0", 2, {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 0, 0, 1})};
  req.discards = true;
  req.writes_depth = true;
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 2) in vec4 t0;
layout(location = 0) out vec4 o;
void main() { if (t0.x < 0.5) discard; o = vec4(1.0); gl_FragDepth = 0.25; })");
  DrawResult r = MustDraw(req);
  ASSERT_EQ(r.depth.size(), 16u);
  for (uint32_t p = 0; p < 16; ++p) {
    const bool killed = p % 4 < 2;
    EXPECT_EQ(r.IsDiscarded(p % 4, p / 4), killed) << p;
    EXPECT_EQ(r.depth[p], killed ? 1.0f : 0.25f) << p;
  }
}

TEST_F(DrawTest, ReadsTheUniformBlock) {
  DrawRequest req;
  req.width = 2;
  req.height = 2;
  UniformBuffer ub;
  ub.set = 0;
  ub.binding = 8;
  const float c[8] = {0, 0, 0, 0, 51 / 255.0f, 102 / 255.0f, 153 / 255.0f, 204 / 255.0f};
  ub.data.resize(sizeof(c));
  std::memcpy(ub.data.data(), c, sizeof(c));
  req.uniforms = ub;
  req.fragment_spirv = Fragment(R"(#version 450
layout(std140, set = 0, binding = 8) uniform Constants { vec4 c[2]; } u;
layout(location = 0) out vec4 o;
void main() { o = u.c[1]; })");
  DrawResult r = MustDraw(req);
  for (size_t p = 0; p < 4; ++p) {
    EXPECT_EQ(r.rgba8[p * 4 + 0], 51);
    EXPECT_EQ(r.rgba8[p * 4 + 1], 102);
    EXPECT_EQ(r.rgba8[p * 4 + 2], 153);
    EXPECT_EQ(r.rgba8[p * 4 + 3], 204);
  }
}

TEST_F(DrawTest, TimesRepeatedDraws) {
  DrawRequest req;
  req.width = 64;
  req.height = 64;
  req.repeat = 5;
  req.fragment_spirv = Fragment(R"(#version 450
layout(location = 0) out vec4 o;
void main() { o = vec4(gl_FragCoord.xy / 64.0, 0.0, 1.0); })");
  DrawResult r = MustDraw(req);
  ASSERT_TRUE(r.timing.has_value());
  EXPECT_EQ(r.timing->runs, 5u);
  EXPECT_GE(r.timing->min_ms, 0.0);
  EXPECT_LE(r.timing->min_ms, r.timing->median_ms);
  EXPECT_LE(r.timing->median_ms, r.timing->max_ms);
  EXPECT_TRUE(r.timing->source == "gpu_timestamps" || r.timing->source == "wall_clock");
}

TEST_F(DrawTest, RejectsInconsistentRequests) {
  const std::vector<uint32_t> fs = Fragment(R"(#version 450
layout(location = 0) out vec4 o;
void main() { o = vec4(1.0); })");
  auto kind_of = [&](const DrawRequest& req) {
    auto r = Draw(ctx(), req);
    return r.ok() ? std::string("ok") : std::to_string(int(r.error().kind));
  };
  const std::string invalid = std::to_string(int(ErrorKind::kInvalidRequest));
  DrawRequest good;
  good.fragment_spirv = fs;
  EXPECT_EQ(kind_of(good), "ok");

  DrawRequest zero = good;
  zero.width = 0;
  EXPECT_EQ(kind_of(zero), invalid);

  DrawRequest huge = good;
  huge.width = 16384;
  huge.height = 16384;
  huge.capture_inputs = true;
  huge.varyings = {Varying::Constant("v0", 0, {0, 0, 0, 0})};
  EXPECT_EQ(kind_of(huge), invalid);  // 256 Mi pixels x 20 bytes is above the 1 GiB cap

  DrawRequest not_spirv = good;
  not_spirv.fragment_spirv = {1, 2, 3, 4, 5, 6};
  EXPECT_EQ(kind_of(not_spirv), invalid);

  DrawRequest twice = good;
  twice.varyings = {Varying::Constant("v0", 0, {0, 0, 0, 0}),
                    Varying::Constant("t0", 0, {0, 0, 0, 0})};
  EXPECT_EQ(kind_of(twice), invalid);

  DrawRequest short_texels = good;
  auto tex = std::make_shared<tex::Texture>();
  tex->width = 2;
  tex->height = 2;
  tex->texels.resize(3);
  short_texels.textures = {TextureBinding{0, 0, tex, {}}};
  EXPECT_EQ(kind_of(short_texels), invalid);

  DrawRequest no_texture = good;
  no_texture.textures = {TextureBinding{0, 0, nullptr, {}}};
  EXPECT_EQ(kind_of(no_texture), invalid);

  DrawRequest same_binding = good;
  auto ok_tex = std::make_shared<tex::Texture>();
  ok_tex->texels.resize(1);
  same_binding.textures = {TextureBinding{0, 0, ok_tex, {}}};
  same_binding.uniforms = UniformBuffer{0, 0, std::vector<uint8_t>(16)};
  EXPECT_EQ(kind_of(same_binding), invalid);

  DrawRequest bad_cube = good;
  auto cube = std::make_shared<tex::Texture>();
  cube->type = TextureType::kCube;
  cube->width = 2;
  cube->height = 1;
  cube->faces = 6;
  cube->texels.resize(12);
  bad_cube.textures = {TextureBinding{0, 0, cube, {}}};
  EXPECT_EQ(kind_of(bad_cube), invalid);
}

// The messenger counts validation errors, so a test that triggers one would fail. Uses its
// own context so the shared one stays clean.
TEST_F(DrawTest, ValidationErrorsAreCounted) {
  if (!ctx().validation_enabled()) GTEST_SKIP() << "validation layer not installed";
  ContextOptions options;
  options.validation = true;
  auto own = Context::Create(options);
  ASSERT_TRUE(own.ok());
  Context& c = **own;
  ASSERT_EQ(c.validation_errors(), 0u);
  // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0; usage must not be 0.
  auto info = Info<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  info.size = 0;
  info.usage = 0;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(c.device(), &info, nullptr, &buffer) == VK_SUCCESS)
    vkDestroyBuffer(c.device(), buffer, nullptr);
  EXPECT_GT(c.validation_errors(), 0u);
}

}  // namespace
}  // namespace ps1x::vulkan::testing
