// Reflection of generated shaders (backend/reflection.h): only what a shader reads is listed
// and declared, at the fixed bindings, and the JSON form reads back.
#include "backend/reflection.h"

#include <gtest/gtest.h>

#include "backend/glsl/numeric_helpers.h"
#include "backend/glsl/writer.h"
#include "frontend/frontend.h"

namespace ps1x::backend {
namespace {

ir::Program ParseOk(const std::string& text) {
  SourceFile file("test.psh", text);
  FrontendResult r = CompileText(file);
  EXPECT_TRUE(r.program) << r.diagnostics.Format(file);
  return r.program.value_or(ir::Program{});
}

glsl::Output Translate(const std::string& text, const char* precision = "default",
                       SamplerVariant variant = {}) {
  ir::Program p = ParseOk(text);
  glsl::Options options;
  options.model = *ResolveNumericModel(precision, p.version.code());
  options.variant = variant;
  Diagnostics diags;
  auto out = glsl::Generate(p, options, diags);
  EXPECT_TRUE(out) << diags.Format(SourceFile("test.psh", text));
  return out.value_or(glsl::Output{});
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Reflection, ShaderReadingOnlyT1AndC3DeclaresOnlyThose) {
  glsl::Output out = Translate("ps.1.1\ntex t1\nmul r0, t1, c3\n");
  const Reflection& r = out.reflection;
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_EQ(r.inputs[0].Name(), "t1");
  EXPECT_EQ(r.inputs[0].location, 3u);    // t# at 2 + #
  EXPECT_EQ(r.inputs[0].read_mask, 0x3);  // a 2d fetch reads u, v
  ASSERT_EQ(r.stages.size(), 1u);
  EXPECT_EQ(r.stages[0].stage, 1);
  EXPECT_EQ(r.stages[0].binding, 1u);
  EXPECT_TRUE(r.stages[0].sampled);
  EXPECT_FALSE(r.stages[0].bump_matrix);
  ASSERT_EQ(r.constants.size(), 1u);
  EXPECT_EQ(r.constants[0].index, 3);
  EXPECT_EQ(r.constants[0].offset, 48u);  // 16 bytes per vec4
  EXPECT_TRUE(r.has_uniform_block);
  EXPECT_EQ(r.uniform_binding, 8u);
  EXPECT_EQ(r.uniform_size, 128u);
  EXPECT_FALSE(r.discards);
  EXPECT_FALSE(r.writes_depth);

  const std::string& g = out.glsl;
  EXPECT_TRUE(Has(g, "layout(location = 3) in vec4 ps1x_tc1;"));
  EXPECT_FALSE(Has(g, "ps1x_tc0"));
  EXPECT_FALSE(Has(g, "ps1x_v0"));
  EXPECT_TRUE(Has(g, "layout(set = 0, binding = 1) uniform sampler2D ps1x_s1;"));
  EXPECT_FALSE(Has(g, "ps1x_s0"));
  EXPECT_TRUE(Has(g, "ps1x_u.c[3]"));
  for (int i : {0, 1, 2, 4, 5, 6, 7}) EXPECT_FALSE(Has(g, "C" + std::to_string(i) + " ")) << i;
  EXPECT_FALSE(Has(g, "bumpenv"));
}

TEST(Reflection, DefConstantsAreFoldedNotBound) {
  glsl::Output out = Translate("ps.1.1\ndef c0, 0.5, 0.5, 0.5, 1\nmov r0, c0\n");
  EXPECT_TRUE(out.reflection.constants.empty());
  EXPECT_FALSE(out.reflection.has_uniform_block);
  EXPECT_EQ(out.reflection.uniform_size, 0u);
  EXPECT_FALSE(Has(out.glsl, "uniform Ps1xUniforms"));
  // fixed8 (the ps.1.1 default): 0.5 * 255 = 127.5 rounds to the even 128, 128/255.
  // A variable, not a GLSL constant: glslang would fold expressions of a const in double.
  EXPECT_TRUE(Has(out.glsl, "precise vec4 C0 = vec4(" + glsl::FloatLiteral(128.0f / 255.0f)));
  EXPECT_FALSE(Has(out.glsl, "const vec4"));
}

TEST(Reflection, TexbemlReadsTheBumpDataOfTheSampledStage) {
  glsl::Output out = Translate("ps.1.1\ntex t0\ntexbeml t2, t0\nmov r0, t2\n");
  const StageUse* s2 = out.reflection.FindStage(2);
  ASSERT_NE(s2, nullptr);
  EXPECT_TRUE(s2->sampled);
  EXPECT_TRUE(s2->bump_matrix);
  EXPECT_TRUE(s2->bump_luminance);
  EXPECT_EQ(s2->bump_matrix_offset, 128u + 32u);     // bumpenv[2]
  EXPECT_EQ(s2->bump_luminance_offset, 224u + 32u);  // bumplum[2]
  const StageUse* s0 = out.reflection.FindStage(0);
  ASSERT_NE(s0, nullptr);
  EXPECT_FALSE(s0->bump_matrix);
  EXPECT_EQ(out.reflection.uniform_size, 320u);
  EXPECT_TRUE(Has(out.glsl, "ps1x_u.bumpenv[2]"));
  EXPECT_TRUE(Has(out.glsl, "ps1x_u.bumplum[2]"));
}

TEST(Reflection, BemReadsBumpDataWithoutASampler) {
  glsl::Output out = Translate(
      "ps.1.4\ntexld r1, t1\ntexcrd r2.rgb, t0\nbem r2.rg, r2, r1\nphase\ntexld r0, r2\n");
  const StageUse* s2 = out.reflection.FindStage(2);
  ASSERT_NE(s2, nullptr);
  EXPECT_FALSE(s2->sampled);
  EXPECT_TRUE(s2->bump_matrix);
  EXPECT_FALSE(Has(out.glsl, "ps1x_s2"));
  // texld r0, r2 samples stage 0 (the destination's number), texld r1 stage 1.
  ASSERT_NE(out.reflection.FindStage(0), nullptr);
  EXPECT_TRUE(out.reflection.FindStage(0)->sampled);
  EXPECT_TRUE(out.reflection.FindStage(1)->sampled);
}

TEST(Reflection, TexkillDiscardsAndDepthInstructionsWriteDepth) {
  glsl::Output kill = Translate("ps.1.1\ntexkill t0\nmov r0, v0\n");
  EXPECT_TRUE(kill.reflection.discards);
  EXPECT_TRUE(kill.reflection.stages.empty());
  ASSERT_NE(kill.reflection.FindInput(InputUse::Kind::kTexcoord, 0), nullptr);
  EXPECT_EQ(kill.reflection.FindInput(InputUse::Kind::kTexcoord, 0)->read_mask, 0x7);
  EXPECT_TRUE(Has(kill.glsl, "discard;"));

  glsl::Output depth = Translate("ps.1.4\ntexcrd r5.rgb, t0\ntexdepth r5\nmov r0, v0\n");
  EXPECT_TRUE(depth.reflection.writes_depth);
  EXPECT_TRUE(Has(depth.glsl, "gl_FragDepth = z < "));
  EXPECT_FALSE(depth.reflection.discards);
}

TEST(Reflection, Ps14SelectorsDecideTheCoordinatesRead) {
  glsl::Output out = Translate(
      "ps.1.4\ntexld r0, t2.xyw\ntexcrd r1.rg, t3_dw.xyw\n"
      "mul r0.rgb, r0, r1.r\n+mov r0.a, r0.b\n");
  ASSERT_NE(out.reflection.FindInput(InputUse::Kind::kTexcoord, 2), nullptr);
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 2)->read_mask, 0xB);  // xyw
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 3)->read_mask, 0xB);
  // ps.1.4 texld r0 samples stage 0; texcrd samples nothing.
  ASSERT_EQ(out.reflection.stages.size(), 1u);
  EXPECT_EQ(out.reflection.stages[0].stage, 0);
}

TEST(Reflection, VspecReadsTheQOfAllThreeCoordinateSets) {
  glsl::Output out = Translate(
      "ps.1.1\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3vspec t3, t0\n"
      "mov r0, t3\n");
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 1)->read_mask, 0xF);
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 2)->read_mask, 0xF);
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 3)->read_mask, 0xF);
  // Only the terminator samples.
  ASSERT_EQ(out.reflection.stages.size(), 2u);
  EXPECT_EQ(out.reflection.stages[1].stage, 3);
}

TEST(Reflection, ColourReadMaskFollowsSwizzleAndDestinationMask) {
  // mul r0.rgb reads v0.rgb; +mov r0.a, v1.b reads v1.b only.
  glsl::Output out = Translate("ps.1.1\nmul r0.rgb, v0, v0\n+mov r0.a, v1.b\n");
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kColor, 0)->read_mask, 0x7);
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kColor, 1)->read_mask, 0x4);
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kColor, 1)->location, 1u);
}

TEST(SamplerVariant, SelectsTheSamplerTypeAndProjection) {
  SamplerVariant v;
  v.type[0] = TextureType::kCube;
  v.type[1] = TextureType::k3d;
  v.projected[0] = 4;  // ignored: cube maps are not projected
  v.projected[1] = 4;
  glsl::Output out = Translate("ps.1.1\ntex t0\ntex t1\nmul r0, t0, t1\n", "float", v);
  EXPECT_TRUE(Has(out.glsl, "uniform samplerCube ps1x_s0;"));
  EXPECT_TRUE(Has(out.glsl, "uniform sampler3D ps1x_s1;"));
  EXPECT_EQ(out.reflection.FindStage(0)->projected, 0);
  EXPECT_EQ(out.reflection.FindStage(1)->projected, 4);
  EXPECT_EQ(out.reflection.FindStage(0)->type, TextureType::kCube);
  // A projected 3d fetch reads u, v, w and the divisor q.
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 1)->read_mask, 0xF);
  EXPECT_EQ(out.reflection.FindInput(InputUse::Kind::kTexcoord, 0)->read_mask, 0x7);
  EXPECT_EQ(Translate("ps.1.1\ntex t0\nmov r0, t0\n", "float", v).reflection.variant, v);
}

TEST(SamplerVariant, Ps14IgnoresProjection) {
  SamplerVariant v;
  v.projected[0] = 4;
  glsl::Output out = Translate("ps.1.4\ntexld r0, t0\n", "float", v);
  EXPECT_EQ(out.reflection.FindStage(0)->projected, 0);
  EXPECT_FALSE(Has(out.glsl, "precise float q"));
}

TEST(TextureType, NamesReadBack) {
  for (TextureType t : {TextureType::k1d, TextureType::k2d, TextureType::k3d, TextureType::kCube})
    EXPECT_EQ(ParseTextureType(TextureTypeName(t)), t);
  EXPECT_EQ(ParseTextureType("volume"), TextureType::k3d);
  EXPECT_EQ(ParseTextureType("2D "), std::nullopt);
}

TEST(ReflectionJson, RoundTrips) {
  SamplerVariant v;
  v.type[3] = TextureType::kCube;
  v.projected[1] = 3;
  for (const char* text :
       {"ps.1.1\ntex t0\ntexbeml t1, t0\ntexcoord t2\nmul r0.rgb, t1, c3\n+mov r0.a, v1.b\n",
        "ps.1.1\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3spec t3, t0, c5\n"
        "mov r0, t3\n",
        "ps.1.4\ntexcrd r5.rgb, t0\ntexkill t1\ntexdepth r5\nmov r0, v0\n"}) {
    glsl::Output out = Translate(text, "default", v);
    auto back = ReflectionFromJson(ReflectionToJson(out.reflection));
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, out.reflection) << ReflectionToJson(out.reflection);
  }
}

TEST(ReflectionJson, HasTheDocumentedFields) {
  glsl::Output out = Translate("ps.1.1\ntex t1\nmul r0, t1, c3\n", "fixed8");
  const std::string j = ReflectionToJson(out.reflection);
  EXPECT_TRUE(Has(j, "\"version\": \"ps.1.1\"")) << j;
  EXPECT_TRUE(Has(j, "\"precision\": \"fixed8\"")) << j;
  EXPECT_TRUE(Has(j, "\"name\": \"c3\",\n        \"offset\": 48")) << j;
  EXPECT_TRUE(Has(j, "\"name\": \"t1\",\n      \"location\": 3")) << j;
  EXPECT_EQ(j.back(), '\n');
}

TEST(ReflectionJson, RejectsMalformedInputWithoutThrowing) {
  glsl::Output out = Translate("ps.1.1\ntex t1\nmul r0, t1, c3\n");
  const std::string good = ReflectionToJson(out.reflection);
  Result<Reflection> empty = ReflectionFromJson("");
  ASSERT_FALSE(empty);
  EXPECT_FALSE(empty.error().message.empty());
  EXPECT_FALSE(ReflectionFromJson("[1, 2]"));
  Result<Reflection> no_version = ReflectionFromJson("{\"version\": 3}");
  ASSERT_FALSE(no_version);
  EXPECT_TRUE(Has(no_version.error().message, "version")) << no_version.error().message;
  // Break one field at a time.
  for (auto [from, to] : std::initializer_list<std::pair<const char*, const char*>>{
           {"\"location\": 3", "\"location\": -3"},
           {"\"type\": \"2d\"", "\"type\": \"4d\""},
           {"\"name\": \"c3\"", "\"name\": \"c9\""},
           {"\"discards\": false", "\"discards\": 0"},
           {"\"read\": \"xy\"", "\"read\": \"xq\""}}) {
    std::string bad = good;
    auto pos = bad.find(from);
    ASSERT_NE(pos, std::string::npos) << from << "\n" << good;
    bad.replace(pos, std::string(from).size(), to);
    EXPECT_FALSE(ReflectionFromJson(bad)) << to;
  }
  Result<Reflection> parsed = ReflectionFromJson(good);
  EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error().message);
}

}  // namespace
}  // namespace ps1x::backend
