// CompileOptions::known_colors, known_texcoords, known_stages: inputs and texture stages known
// when compiling are compiled in or bound the value analysis (docs/value-analysis.md, "Facts
// of a draw"), key the ShaderKey, survive SaveCompiled, and a draw must state the same; the
// Vulkan draw agrees with the reference (skipped where no Vulkan device exists).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_cache.h"
#include "tests/api/shader_checks.h"

namespace {

// fixed12 (ps.1.4's default): v0 = (-0.5, 2, 0.25, 0.75) loads as (0, 1, 0.25, 0.75); texcrd
// of t0 = (9.5, -9, 0.25, 1) is clamped to (8 - 1/4096, -8, 0.25); r0 = r1 + v0 =
// (8 - 1/4096, -7, 0.5), times the texel of stage 2 at t1. At pixel (1, 1) of a 2x2 draw,
// (0.75, 0.75) is the centre of texel (1, 1), white, which linear filtering returns as it is:
// (255, 0, 128) after the output's saturation, and alpha 0.75 * 255 = 191.25 -> 191.
constexpr const char* kShader =
    "ps.1.4\ntexcrd r1.rgb, t0\ntexld r2, t1\nadd r0.rgb, r1, v0\nmul r0.rgb, r0, r2\n"
    "+mov r0.a, v0\n";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ps1x::KnownStage LinearRgba8() {
  ps1x::KnownStage k;
  k.format = ps1x::TexelFormat::kRgba8;
  k.filter = ps1x::Filter::kLinear;
  return k;
}

ps1x::CompileOptions Known() {
  ps1x::CompileOptions o;
  o.known_colors[0] = ps1x::Float4{-0.5f, 2.0f, 0.25f, 0.75f};
  o.known_texcoords[0] = ps1x::Float4{9.5f, -9.0f, 0.25f, 1.0f};
  o.known_stages[2] = LinearRgba8();
  return o;
}

ps1x::DrawInputs Inputs(int size = 2) {
  ps1x::DrawInputs in;
  in.width = in.height = size;
  in.colors[0] = ps1x::Varying::Constant({-0.5f, 2.0f, 0.25f, 0.75f});
  in.texcoords[0] = ps1x::Varying::Constant({9.5f, -9.0f, 0.25f, 1.0f});
  in.texcoords[1] = ps1x::Varying::Gradient({0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1});
  auto image = std::make_shared<ps1x::TextureImage>();
  image->width = image->height = 2;
  image->codes = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  in.stages[2].texture = image;
  in.stages[2].filter = ps1x::Filter::kLinear;
  return in;
}

TEST(KnownInputsApi, AreCompiledInAndAreNoShaderInputs) {
  ps1x::CompileResult plain = ps1x::Compile(kShader, "k.psh", {});
  ps1x::CompileResult known = ps1x::Compile(kShader, "k.psh", Known());
  ASSERT_TRUE(plain.ok() && known.ok()) << known.diagnostics;
  EXPECT_TRUE(Has(known.glsl, "ps1x_tc0 = vec4(9.5, -9.0, 0.25, 1.0);  // known when compiled"))
      << known.glsl;
  EXPECT_TRUE(Has(known.glsl, "V0 = vec4(0.0, 1.0, 0.25, 0.75);  // known when compiled, loaded"))
      << known.glsl;
  EXPECT_NE(plain.reflection.FindInput("v0"), nullptr);
  EXPECT_NE(plain.reflection.FindInput("t0"), nullptr);
  EXPECT_EQ(known.reflection.FindInput("v0"), nullptr);
  EXPECT_EQ(known.reflection.FindInput("t0"), nullptr);
  EXPECT_NE(known.reflection.FindInput("t1"), nullptr);
  // The fetch from the known stage is a grid value in [0, 1], or NaN (a linear filter at an
  // infinite coordinate): it needs no quantization, only the clamp that makes NaN -8.
  const size_t texld = known.glsl.find("// texld r2, t1");
  ASSERT_NE(texld, std::string::npos);
  const std::string fetch = known.glsl.substr(texld, known.glsl.find("// add") - texld);
  EXPECT_TRUE(Has(fetch, "// no quantization: on the grid")) << known.glsl;
  EXPECT_EQ(known.ir, plain.ir);

  const ps1x::ShaderKey key = ps1x::ShaderKey::Of(Known());
  EXPECT_FALSE(key == ps1x::ShaderKey::Of(ps1x::CompileOptions{}));
  EXPECT_TRUE(key == ps1x::ShaderKey::Of(Known()));
  ps1x::CompileOptions other = Known();
  other.known_stages[2]->filter = ps1x::Filter::kPoint;
  EXPECT_FALSE(key == ps1x::ShaderKey::Of(other));
  other = Known();
  (*other.known_texcoords[0])[1] = -8.0f;
  EXPECT_FALSE(key == ps1x::ShaderKey::Of(other));
  other = Known();
  other.known_colors[1] = ps1x::Float4{0, 0, 0, 0};
  EXPECT_FALSE(key == ps1x::ShaderKey::Of(other));
}

TEST(KnownInputsApi, SurviveSaveAndLoad) {
  ps1x::CompileResult known = ps1x::Compile(kShader, "k.psh", Known());
  ASSERT_TRUE(known.ok());
  const ps1x::CompileResult back = ps1x::test::SavedAndLoaded(known);
  ASSERT_TRUE(back.ok());
  // The loaded shader still refuses a draw that states another value.
  ps1x::DrawInputs in = Inputs();
  in.texcoords[0] = ps1x::Varying::Constant({9.5f, -9.0f, 0.5f, 1.0f});
  EXPECT_EQ(ps1x::RunReference(*back.shader, in).status, ps1x::RunStatus::kInvalidInput);
}

TEST(KnownInputsApi, ADrawMustStateTheSame) {
  ps1x::CompileResult known = ps1x::Compile(kShader, "k.psh", Known());
  ASSERT_TRUE(known.ok());
  ps1x::RunResult run = ps1x::RunReference(*known.shader, Inputs());
  ASSERT_TRUE(run.ok()) << run.error;
  EXPECT_EQ(run.frame.Rgba8At(1, 1), (std::array<uint8_t, 4>{255, 0, 128, 191}));
  EXPECT_EQ(run.frame.Rgba8At(0, 0), (std::array<uint8_t, 4>{255, 0, 0, 191}));
  // -1 and 3 load as 0 and 1, as -0.5 and 2 do: the same colour.
  ps1x::DrawInputs in = Inputs();
  in.colors[0] = ps1x::Varying::Constant({-1.0f, 3.0f, 0.25f, 0.75f});
  EXPECT_TRUE(ps1x::RunReference(*known.shader, in).ok());

  auto refused = [&](const ps1x::DrawInputs& draw, const std::string& names) {
    ps1x::RunResult r = ps1x::RunReference(*known.shader, draw);
    EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput) << names;
    EXPECT_TRUE(Has(r.error, names)) << r.error;
  };
  in = Inputs();
  in.colors[0] =
      ps1x::Varying::Gradient({0, 1, 0.25f, 0.75f}, {1, 1, 0.25f, 0.75f}, {0, 1, 0.25f, 0.75f});
  refused(in, "DrawInputs::colors[0]");
  in = Inputs();
  in.texcoords[0].reset();  // Direct3D's default (0, 0, 0, 1)
  refused(in, "DrawInputs::texcoords[0]");
  in = Inputs();
  in.stages[2].filter = ps1x::Filter::kPoint;
  refused(in, "DrawInputs::stages[2]");
  in = Inputs();
  in.stages[2].texture.reset();
  refused(in, "DrawInputs::stages[2] (no texture)");
}

TEST(KnownInputsApi, AnInputThatIsNotFiniteIsAnError) {
  ps1x::CompileOptions o = Known();
  o.known_colors[1] = ps1x::Float4{std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
  ps1x::CompileResult r = ps1x::Compile(kShader, "k.psh", o);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.messages.size(), 1u) << r.diagnostics;
  EXPECT_EQ(r.messages[0].code, "E5010");
  EXPECT_TRUE(Has(r.messages[0].text, "known_colors[1].x")) << r.diagnostics;
}

TEST(KnownInputsApi, TheDeviceAgreesWithTheReference) {
  if (!ps1x::test::ExpectTheDeviceAgrees(kShader, Known(), Inputs(16),
                                         {"fixed12", "clamp", "float"}))
    GTEST_SKIP() << "no Vulkan device";
}

}  // namespace
