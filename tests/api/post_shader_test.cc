// The alpha test and fog after the shader (CompileOptions::alpha_func, fog; docs/post-shader.md)
// through the public API: the reflection's offsets, the errors, the reference's values derived
// by hand, and the Vulkan draw against the reference (skipped where no Vulkan device exists).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ps1x/ps1x.h"

namespace {

constexpr const char* kMovV0 = "ps.1.1\nmov r0, v0\n";

ps1x::CompileResult CompileWith(const char* source, ps1x::AlphaFunc alpha, ps1x::FogMode fog,
                                ps1x::ResourceLayout layout = {}) {
  ps1x::CompileOptions o;
  o.alpha_func = alpha;
  o.fog = fog;
  o.layout = layout;
  return ps1x::Compile(source, "post.psh", o);
}

// v0 = (0.2, 0.4, 0.6, a) with a = (96 + 128 u) / 255: the RGBA8 codes (51, 102, 153, A) with
// A = 112, 144, 176, 208 at x = 0..3 of a 4 x 1 target; the fog input d = 0, 1, 2, 3.
ps1x::DrawInputs Inputs() {
  ps1x::DrawInputs in;
  in.width = 4;
  in.height = 1;
  in.colors[0] =
      ps1x::Varying::Gradient({0.2f, 0.4f, 0.6f, 96.0f / 255}, {0.2f, 0.4f, 0.6f, 224.0f / 255},
                              {0.2f, 0.4f, 0.6f, 96.0f / 255});
  in.fog = ps1x::Varying::Gradient({-0.5f, 0, 0, 1}, {3.5f, 0, 0, 1}, {-0.5f, 0, 0, 1});
  in.fog_color = {255, 128, 0};
  in.clear = {1, 0, 1, 1};
  return in;
}

TEST(PostShaderApi, OffChangesNothing) {
  ps1x::CompileResult plain = ps1x::Compile(kMovV0, "post.psh");
  ps1x::CompileResult off = CompileWith(kMovV0, ps1x::AlphaFunc::kOff, ps1x::FogMode::kOff);
  ASSERT_TRUE(plain.ok() && off.ok()) << off.diagnostics;
  EXPECT_EQ(plain.glsl, off.glsl);
  EXPECT_EQ(plain.reflection_json, off.reflection_json);
  EXPECT_EQ(off.glsl.find("alpharef"), std::string::npos);
  EXPECT_EQ(off.reflection_json.find("fog"), std::string::npos);
}

TEST(PostShaderApi, ValuesFollowTheUniformBlock) {
  // No constant: the block holds only the post-shader values, from offset 0.
  ps1x::CompileResult a = CompileWith(kMovV0, ps1x::AlphaFunc::kGreater, ps1x::FogMode::kLinear);
  ASSERT_TRUE(a.ok()) << a.diagnostics;
  EXPECT_TRUE(a.reflection.has_uniform_block);
  EXPECT_EQ(a.reflection.uniform_size, 48u);
  EXPECT_EQ(a.reflection.alpha_ref_offset, 0u);
  EXPECT_EQ(a.reflection.fog_color_offset, 16u);
  EXPECT_EQ(a.reflection.fog_params_offset, 32u);
  EXPECT_EQ(a.reflection.fog_location, 8u);
  EXPECT_TRUE(a.reflection.discards);
  // After c0..c7 (128 bytes); exp reads the density, never reads no reference.
  ps1x::CompileResult b =
      CompileWith("ps.1.1\nmul r0, v0, c2\n", ps1x::AlphaFunc::kNever, ps1x::FogMode::kExp);
  ASSERT_TRUE(b.ok()) << b.diagnostics;
  EXPECT_EQ(b.reflection.uniform_size, 160u);
  EXPECT_EQ(b.reflection.fog_color_offset, 128u);
  EXPECT_EQ(b.reflection.fog_params_offset, 144u);
  // Constants in push constants and no bump data: the block holds only the values; the
  // push-constant range keeps its 128 bytes.
  ps1x::ResourceLayout push;
  push.push_constants = true;
  push.input_location_base = 3;
  ps1x::CompileResult c = CompileWith("ps.1.1\nmul r0, v0, c2\n", ps1x::AlphaFunc::kEqual,
                                      ps1x::FogMode::kFactor, push);
  ASSERT_TRUE(c.ok()) << c.diagnostics;
  EXPECT_EQ(c.reflection.push_constant_size, 128u);
  EXPECT_EQ(c.reflection.uniform_size, 32u);
  EXPECT_EQ(c.reflection.alpha_ref_offset, 0u);
  EXPECT_EQ(c.reflection.fog_color_offset, 16u);
  EXPECT_EQ(c.reflection.fog_location, 11u);
  // always: nothing to read, nothing discarded.
  ps1x::CompileResult d = CompileWith(kMovV0, ps1x::AlphaFunc::kAlways, ps1x::FogMode::kOff);
  ASSERT_TRUE(d.ok()) << d.diagnostics;
  EXPECT_FALSE(d.reflection.has_uniform_block);
  EXPECT_FALSE(d.reflection.discards);
}

TEST(PostShaderApi, CombinationsThatCannotWorkAreE5009) {
  ps1x::ResourceLayout saturate;
  saturate.output = ps1x::OutputConversion::kSaturate;
  ps1x::ResourceLayout base8;
  base8.input_location_base = 8;
  struct Case {
    ps1x::AlphaFunc alpha;
    ps1x::FogMode fog;
    ps1x::ResourceLayout layout;
  };
  for (const Case& c : {Case{ps1x::AlphaFunc::kOff, ps1x::FogMode::kExp, saturate},
                        Case{ps1x::AlphaFunc::kOff, ps1x::FogMode::kLinear, base8},
                        Case{ps1x::AlphaFunc(9), ps1x::FogMode::kOff, {}},
                        Case{ps1x::AlphaFunc::kOff, ps1x::FogMode(5), {}}}) {
    ps1x::CompileResult r = CompileWith(kMovV0, c.alpha, c.fog, c.layout);
    EXPECT_FALSE(r.ok());
    ASSERT_EQ(r.messages.size(), 1u) << r.diagnostics;
    EXPECT_EQ(r.messages[0].code, "E5009");
  }
  // The alpha test works with every output conversion; base 8 is fine without fog.
  EXPECT_TRUE(CompileWith(kMovV0, ps1x::AlphaFunc::kLess, ps1x::FogMode::kOff, saturate).ok());
  EXPECT_TRUE(CompileWith(kMovV0, ps1x::AlphaFunc::kLess, ps1x::FogMode::kOff, base8).ok());
}

TEST(PostShaderApi, ReferenceAlphaTestAgainstTheReference) {
  ps1x::CompileResult r = CompileWith(kMovV0, ps1x::AlphaFunc::kGreaterEqual, ps1x::FogMode::kOff);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  ps1x::DrawInputs in = Inputs();
  // One compiled shader, two references: A >= 144 keeps x = 1..3, A >= 177 keeps x = 3.
  const std::vector<std::vector<bool>> kept = {{false, true, true, true},
                                               {false, false, false, true}};
  const int refs[] = {144, 177};
  for (size_t k = 0; k < 2; ++k) {
    in.alpha_ref = refs[k];
    ps1x::RunResult run = ps1x::RunReference(*r.shader, in);
    ASSERT_TRUE(run.ok()) << run.error;
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(run.frame.DiscardedAt(x, 0), !kept[k][size_t(x)])
          << "ref " << refs[k] << " x " << x;
      const auto px = run.frame.Rgba8At(x, 0);
      if (kept[k][size_t(x)])
        EXPECT_EQ(px[3], 112 + 32 * x);
      else
        EXPECT_EQ(px, (std::array<uint8_t, 4>{255, 0, 255, 255}));
    }
  }
  in.alpha_ref = 256;
  ps1x::RunResult bad = ps1x::RunReference(*r.shader, in);
  EXPECT_EQ(bad.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(bad.error.find("alpha reference 256"), std::string::npos) << bad.error;
}

TEST(PostShaderApi, ReferenceFogByHand) {
  // Exp2 with density 0.5 at d = 0, 1, 2, 3: f = 1, 0.7788, 0.3679, 0.1054, F = 255, 199,
  // 94, 27; each channel (C F + G (255 - F) + 127) / 255 with C = (51, 102, 153) and
  // G = (255, 128, 0); alpha 204 untouched.
  ps1x::CompileResult r = CompileWith(kMovV0, ps1x::AlphaFunc::kOff, ps1x::FogMode::kExp2);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  ps1x::DrawInputs in = Inputs();
  in.colors[0] = ps1x::Varying::Constant({0.2f, 0.4f, 0.6f, 0.8f});
  in.fog_density = 0.5f;
  ps1x::RunResult run = ps1x::RunReference(*r.shader, in);
  ASSERT_TRUE(run.ok()) << run.error;
  const std::array<uint8_t, 4> expected[] = {
      {51, 102, 153, 204}, {96, 108, 119, 204}, {180, 118, 56, 204}, {233, 125, 16, 204}};
  for (int x = 0; x < 4; ++x) EXPECT_EQ(run.frame.Rgba8At(x, 0), expected[x]) << x;
  // A fogged shader needs the fog input; linear fog a start other than its end.
  in.fog.reset();
  EXPECT_EQ(ps1x::RunReference(*r.shader, in).status, ps1x::RunStatus::kInvalidInput);
  ps1x::CompileResult lin = CompileWith(kMovV0, ps1x::AlphaFunc::kOff, ps1x::FogMode::kLinear);
  ASSERT_TRUE(lin.ok());
  in = Inputs();
  in.fog_start = in.fog_end = 2;
  EXPECT_EQ(ps1x::RunReference(*lin.shader, in).status, ps1x::RunStatus::kInvalidInput);
}

class PostShaderVulkan : public ::testing::Test {
 protected:
  void SetUp() override {
    created_ = ps1x::CreateDevice();
    if (!created_.device) GTEST_SKIP() << "no Vulkan device: " << created_.error;
  }
  // Pixels where the device and the reference differ in code or discard flag; -1 when the
  // device lacks what the draw needs.
  int Differences(const ps1x::CompileResult& r, const ps1x::DrawInputs& in) {
    ps1x::RunResult ref = ps1x::RunReference(*r.shader, in);
    ps1x::RunResult gpu = ps1x::RunVulkan(*created_.device, *r.shader, in);
    EXPECT_TRUE(ref.ok()) << ref.error;
    if (gpu.status == ps1x::RunStatus::kDeviceError) return -1;
    EXPECT_TRUE(gpu.ok()) << gpu.error;
    if (!ref.ok() || !gpu.ok()) return 1000;
    int differ = 0;
    for (int y = 0; y < in.height; ++y)
      for (int x = 0; x < in.width; ++x)
        differ += ref.frame.DiscardedAt(x, y) != gpu.frame.DiscardedAt(x, y) ||
                  ref.frame.Rgba8At(x, y) != gpu.frame.Rgba8At(x, y);
    return differ;
  }
  ps1x::DeviceResult created_;
};

TEST_F(PostShaderVulkan, EveryFunctionAndModeAgreesWithTheReference) {
  ps1x::DrawInputs in = Inputs();
  in.alpha_ref = 144;
  in.fog_start = 0.5f;
  in.fog_end = 2.5f;
  in.fog_density = 0.5f;
  for (const char* precision : {"fixed8", "fixed12", "clamp"}) {
    for (int f = 0; f <= 8; ++f) {
      for (int m = 0; m <= 4; ++m) {
        ps1x::CompileOptions o;
        o.precision = precision;
        o.alpha_func = ps1x::AlphaFunc(f);
        o.fog = ps1x::FogMode(m);
        // The constant makes the draw read c0, so the values follow it in the block.
        ps1x::CompileResult r = ps1x::Compile("ps.1.1\nmul r0, v0, c0\n", "post.psh", o);
        ASSERT_TRUE(r.ok()) << r.diagnostics;
        in.constants[0] = {1, 1, 1, 1};
        EXPECT_EQ(Differences(r, in), 0) << precision << " alpha " << f << " fog " << m;
      }
    }
  }
}

TEST_F(PostShaderVulkan, PushConstantLayoutsKeepTheValuesInTheUniformBlock) {
  // c0..c7 pushed, the bump data (192 bytes) and then the values in the uniform block; and
  // everything but the values pushed (320 bytes, more than some devices allow), the values in
  // a uniform block of their own.
  ps1x::ResourceLayout bump_in_block;
  bump_in_block.push_constants = true;
  ps1x::ResourceLayout bump_pushed = bump_in_block;
  bump_pushed.bump_in_push_constants = true;
  bump_pushed.max_push_constant_size = 320;
  const uint32_t sizes[] = {192 + 48, 48};
  const ps1x::ResourceLayout layouts[] = {bump_in_block, bump_pushed};
  for (int k = 0; k < 2; ++k) {
    ps1x::CompileResult r = CompileWith("ps.1.1\ntex t0\ntexbem t1, t0\nmul r0, v0, c0\n",
                                        ps1x::AlphaFunc::kLess, ps1x::FogMode::kLinear, layouts[k]);
    ASSERT_TRUE(r.ok()) << r.diagnostics;
    EXPECT_EQ(r.reflection.uniform_size, sizes[k]);
    EXPECT_EQ(r.reflection.alpha_ref_offset, sizes[k] - 48);
    ps1x::DrawInputs in = Inputs();
    in.alpha_ref = 177;
    in.fog_start = 0.5f;
    in.fog_end = 2.5f;
    in.constants[0] = {1, 1, 1, 1};
    const int d = Differences(r, in);
    if (d == -1 && k == 1) GTEST_SKIP() << "the device lacks 320 bytes of push constants";
    EXPECT_EQ(d, 0) << k;
  }
}

}  // namespace
