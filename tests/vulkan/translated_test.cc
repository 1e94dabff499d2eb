// Translated ps.1.x shaders drawn through MakeDrawRequest: the reflection's bindings (inputs,
// stages, uniform block offsets) reach the right Vulkan resources.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "frontend/frontend.h"
#include "runtime/vulkan/reflection_request.h"
#include "tests/vulkan/vulkan_test_env.h"

namespace ps1x::vulkan::testing {
namespace {

using TranslatedTest = VulkanTest;

struct Translated {
  std::vector<uint32_t> spirv;
  backend::Reflection reflection;
};

Translated Translate(const std::string& text) {
  SourceFile file("test.psh", text);
  FrontendResult fe = CompileText(file);
  EXPECT_TRUE(fe.program.has_value()) << fe.diagnostics.Format(file);
  if (!fe.program) return {};
  glsl::Options options;
  options.model = *ResolveNumericModel("fixed8", fe.program->version.code());
  Diagnostics diags;
  auto out = glsl::Generate(*fe.program, options, diags);
  EXPECT_TRUE(out.has_value()) << diags.Format(file);
  if (!out) return {};
  auto words = spirv::CompileFragment(out->glsl, {}, diags);
  EXPECT_TRUE(words.has_value()) << diags.Format(file);
  if (!words) return {};
  return {*words, out->reflection};
}

std::shared_ptr<tex::Texture> Solid(const Float4& c) {
  auto t = std::make_shared<tex::Texture>();
  t->texels = {c};
  return t;
}

// mul r0, c3, v0 with c3 = (51/255, 1, 0, 1) and v0 = (1, 102/255, 1, 204/255): every
// product is a k/255 value times 0 or 1, which fixed8 (step 1/255) keeps exactly, so the
// output codes are (51, 102, 0, 204).
TEST_F(TranslatedTest, ConstantsAndColourInputReachTheShader) {
  Translated t = Translate("ps.1.1\nmul r0, c3, v0\n");
  ASSERT_FALSE(t.spirv.empty());
  ShaderBindings b;
  b.constants[3] = {51 / 255.0f, 1, 0, 1};
  b.colors[0] = InputGradient{{1, 102 / 255.0f, 1, 204 / 255.0f},
                              {1, 102 / 255.0f, 1, 204 / 255.0f},
                              {1, 102 / 255.0f, 1, 204 / 255.0f}};
  auto req = MakeDrawRequest(t.reflection, t.spirv, b, 2, 2);
  ASSERT_TRUE(req.ok()) << req.error().message;
  EXPECT_TRUE(req->uniforms.has_value());
  EXPECT_TRUE(req->textures.empty());
  ASSERT_EQ(req->varyings.size(), 1u);
  DrawResult r = MustDraw(*req);
  for (size_t p = 0; p < 4; ++p) {
    EXPECT_EQ(r.rgba8[p * 4 + 0], 51);
    EXPECT_EQ(r.rgba8[p * 4 + 1], 102);
    EXPECT_EQ(r.rgba8[p * 4 + 2], 0);
    EXPECT_EQ(r.rgba8[p * 4 + 3], 204);
  }
}

// tex t2 samples stage 2 at binding 2; a missing texture or input is a request error.
TEST_F(TranslatedTest, SampledStageIsBoundAtItsBinding) {
  Translated t = Translate("ps.1.1\ntex t2\nmov r0, t2\n");
  ASSERT_FALSE(t.spirv.empty());
  ShaderBindings b;
  EXPECT_FALSE(MakeDrawRequest(t.reflection, t.spirv, b, 1, 1).ok());  // no t2 input
  b.texcoords[2] = InputGradient{{0.5f, 0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}, {0.5f, 0.5f, 0, 1}};
  EXPECT_FALSE(MakeDrawRequest(t.reflection, t.spirv, b, 1, 1).ok());  // no texture
  b.stages[2].texture = Solid({10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 40 / 255.0f});
  auto req = MakeDrawRequest(t.reflection, t.spirv, b, 1, 1);
  ASSERT_TRUE(req.ok()) << req.error().message;
  ASSERT_EQ(req->textures.size(), 1u);
  EXPECT_EQ(req->textures[0].binding, 2u);
  EXPECT_FALSE(req->uniforms.has_value());
  DrawResult r = MustDraw(*req);
  EXPECT_EQ(r.rgba8[0], 10);
  EXPECT_EQ(r.rgba8[1], 20);
  EXPECT_EQ(r.rgba8[2], 30);
  EXPECT_EQ(r.rgba8[3], 40);
}

// texbem t1, t0 reads bumpenv of stage 1 from the uniform block. With du = dv = 0.5 (the
// bx2-free signed texel (0.5, 0.5)) and M = [M00, M01, M10, M11] = [0.5, 0, 0, 0.5]:
// u' = 0.125 + 0.5*0.5 + 0*0.5 = 0.375, v' = 0.125 + 0*0.5 + 0.5*0.5 = 0.375, which lies in
// texel (1, 1) of a 4x4 texture at coordinates base (0.125, 0.125) = texel (0, 0).
TEST_F(TranslatedTest, BumpMatrixOfTheStageIsInTheUniformBlock) {
  Translated t = Translate("ps.1.1\ntex t0\ntexbem t1, t0\nmov r0, t1\n");
  ASSERT_FALSE(t.spirv.empty());
  ShaderBindings b;
  b.texcoords[0] = InputGradient{{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
  b.texcoords[1] =
      InputGradient{{0.125f, 0.125f, 0, 1}, {0.125f, 0.125f, 0, 1}, {0.125f, 0.125f, 0, 1}};
  b.stages[0].texture = Solid({0.5f, 0.5f, 1, 1});
  auto tex = std::make_shared<tex::Texture>();
  tex->width = 4;
  tex->height = 4;
  for (int i = 0; i < 16; ++i) tex->texels.push_back({i / 255.0f, 0, 0, 1});
  b.stages[1].texture = tex;
  b.stages[1].bumpenv = {0.5f, 0, 0, 0.5f};
  auto req = MakeDrawRequest(t.reflection, t.spirv, b, 1, 1);
  ASSERT_TRUE(req.ok()) << req.error().message;
  ASSERT_TRUE(req->uniforms.has_value());
  EXPECT_EQ(req->uniforms->data.size(), backend::kUniformSizeWithBump);
  DrawResult r = MustDraw(*req);
  EXPECT_EQ(r.rgba8[0], 1 * 4 + 1);  // texel (1, 1)
}

}  // namespace
}  // namespace ps1x::vulkan::testing
