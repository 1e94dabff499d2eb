// CompileOptions::constants: c# values known when compiling are compiled in
// (docs/value-analysis.md), key the ShaderKey, survive SaveCompiled, and a draw must set the same
// loaded values; the Vulkan draw agrees with the reference (skipped where no Vulkan device exists).
#include <gtest/gtest.h>

#include <string>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_cache.h"
#include "tests/api/shader_checks.h"

namespace {

constexpr const char* kShader = "ps.1.1\nmul r0, v0, c0\nadd r0, r0, c1\n";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ps1x::CompileOptions Known() {
  ps1x::CompileOptions o;
  o.precision = "fixed8";
  o.constants[0] = ps1x::Float4{0.5f, 0.25f, 1.0f, 2.0f};
  return o;
}

// v0 = (0.2, 0.4, 0.6, 0.8) everywhere, c0 as Known(), c1 = (0.1, 0, 0, 0) from the draw.
ps1x::DrawInputs Inputs() {
  ps1x::DrawInputs in;
  in.width = 4;
  in.height = 2;
  in.colors[0] = ps1x::Varying::Constant({0.2f, 0.4f, 0.6f, 0.8f});
  in.constants[0] = {0.5f, 0.25f, 1.0f, 2.0f};
  in.constants[1] = {0.1f, 0.0f, 0.0f, 0.0f};
  return in;
}

TEST(KnownConstantsApi, AreCompiledInAndLeaveTheUniformBlock) {
  ps1x::CompileResult plain = ps1x::Compile(kShader, "k.psh", [] {
    ps1x::CompileOptions o;
    o.precision = "fixed8";
    return o;
  }());
  ps1x::CompileResult known = ps1x::Compile(kShader, "k.psh", Known());
  ASSERT_TRUE(plain.ok() && known.ok()) << known.diagnostics;
  EXPECT_TRUE(Has(plain.glsl, "ps1x_u.c[0]"));
  EXPECT_FALSE(Has(known.glsl, "ps1x_u.c[0]")) << known.glsl;
  // c0 loaded: 0.5 is code round_even(127.5) = 128, 0.25 is 64 (63.75 rounds up), 2 clamps to 1.
  EXPECT_TRUE(Has(known.glsl, "C0 = vec4(0.5019608, 0.2509804, 1.0, 1.0);  // known when compiled"))
      << known.glsl;
  EXPECT_TRUE(Has(known.glsl, "ps1x_u.c[1]"));
  // The IR is the program's own: no def was added to it.
  EXPECT_EQ(known.ir, plain.ir);
  EXPECT_FALSE(ps1x::ShaderKey::Of(Known()) == ps1x::ShaderKey::Of(ps1x::CompileOptions{}));
  ps1x::CompileOptions other = Known();
  (*other.constants[0])[3] = 1.0f;
  EXPECT_FALSE(ps1x::ShaderKey::Of(Known()) == ps1x::ShaderKey::Of(other));
  EXPECT_TRUE(ps1x::ShaderKey::Of(Known()) == ps1x::ShaderKey::Of(Known()));
}

TEST(KnownConstantsApi, SurviveSaveAndLoad) {
  ps1x::CompileResult known = ps1x::Compile(kShader, "k.psh", Known());
  ASSERT_TRUE(known.ok());
  ps1x::test::SavedAndLoaded(known);
}

TEST(KnownConstantsApi, ADrawMustSetTheSameLoadedValues) {
  ps1x::CompileResult known = ps1x::Compile(kShader, "k.psh", Known());
  ASSERT_TRUE(known.ok());
  ps1x::DrawInputs in = Inputs();
  ps1x::RunResult run = ps1x::RunReference(*known.shader, in);
  ASSERT_TRUE(run.ok()) << run.error;
  // r0.r = q(q(0.2) * q(0.5)) + q(0.1): q(0.2) = 51/255, 51 * 128 / 255 = 25.6 -> 26, plus
  // round(25.5) = 26 (0.1 * 255 = 25.5, to even): 52.
  EXPECT_EQ(run.frame.Rgba8At(0, 0)[0], 52);
  // 2 and 3 both load as 1: the same value.
  in.constants[0][3] = 3.0f;
  EXPECT_TRUE(ps1x::RunReference(*known.shader, in).ok());
  in.constants[0][1] = 0.5f;
  ps1x::RunResult bad = ps1x::RunReference(*known.shader, in);
  EXPECT_EQ(bad.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_TRUE(Has(bad.error, "c0.y")) << bad.error;
}

TEST(KnownConstantsApi, TheDeviceAgreesWithTheReference) {
  ps1x::DrawInputs in = Inputs();
  in.colors[0] = ps1x::Varying::Gradient({0, 0, 0, 0}, {1, 0.5f, 1, 1}, {0, 1, 0.25f, 1});
  in.width = 32;
  in.height = 16;
  if (!ps1x::test::ExpectTheDeviceAgrees(kShader, Known(), in, {"fixed8", "fixed12", "float"}))
    GTEST_SKIP() << "no Vulkan device";
}

}  // namespace
