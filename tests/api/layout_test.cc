// CompileOptions::layout: the generated code and the reflection follow each option, and a
// layout that cannot work is rejected with E5007 and one sentence. Expected offsets and
// locations are derived from the layout rules in ps1x.h (ResourceLayout), not read from the
// code's output.
#include <gtest/gtest.h>

#include <string>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_cache.h"

namespace {

// Reads stage 0 (tex), stage 1 with its bump matrix and luminance (texbeml), v0 and c2.
// Inputs: t0 (tex t0), t1 (texbeml's base coordinate), v0.
constexpr const char* kBumpShader =
    "ps.1.1\n"
    "tex t0\n"
    "texbeml t1, t0\n"
    "mul r0, t1, v0\n"
    "add r0, r0, c2\n";

// Reads only c5 and v1 (no texture, no bump data).
constexpr const char* kConstantShader =
    "ps.1.1\n"
    "add r0, v1, c5\n";

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ps1x::CompileResult CompileWith(const char* source, const ps1x::ResourceLayout& layout) {
  ps1x::CompileOptions options;
  options.layout = layout;
  return ps1x::Compile(source, "layout.psh", options);
}

TEST(Layout, DefaultIsTheFixedConvention) {
  ps1x::CompileResult r = ps1x::Compile(kBumpShader, "layout.psh");
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  const ps1x::Reflection& refl = r.reflection;
  // ps1x.h: stage s at set 0 binding s; c# at 16 * #; bump matrix at 128 + 16 * s, luminance
  // at 224 + 16 * s; v0 at location 0, t# at 2 + #.
  ASSERT_NE(refl.FindStage(1), nullptr);
  EXPECT_EQ(refl.FindStage(1)->binding, 1u);
  EXPECT_EQ(refl.FindStage(1)->bump_matrix_offset, 128u + 16u);
  EXPECT_EQ(refl.FindStage(1)->bump_luminance_offset, 224u + 16u);
  EXPECT_EQ(refl.uniform_binding, 8u);
  EXPECT_EQ(refl.uniform_size, 320u);
  EXPECT_FALSE(refl.has_push_constants);
  EXPECT_EQ(refl.output, ps1x::OutputConversion::kUnorm8);
  ASSERT_NE(refl.FindInput("t1"), nullptr);
  EXPECT_EQ(refl.FindInput("t1")->location, 3u);
  EXPECT_FALSE(refl.FindInput("v0")->flat);
  // No key of the non-default layouts appears in the default reflection text.
  EXPECT_FALSE(Contains(r.reflection_json, "push_constants"));
  EXPECT_FALSE(Contains(r.reflection_json, "flat"));
  EXPECT_TRUE(Contains(r.glsl, "// Bindings: v0, v1 at locations 0, 1; t# at 2 + #;"));
}

TEST(Layout, DescriptorSlotsAndInputLocationsFollowTheOptions) {
  ps1x::ResourceLayout layout;
  layout.textures[0] = {1, 3};
  layout.textures[1] = {2, 0};
  layout.uniforms = {3, 5};
  layout.input_location_base = 4;
  ps1x::CompileResult r = CompileWith(kBumpShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  const ps1x::Reflection& refl = r.reflection;
  ASSERT_EQ(refl.stages.size(), 2u);
  EXPECT_EQ(refl.stages[0].set, 1u);
  EXPECT_EQ(refl.stages[0].binding, 3u);
  EXPECT_EQ(refl.stages[1].set, 2u);
  EXPECT_EQ(refl.stages[1].binding, 0u);
  EXPECT_TRUE(refl.has_uniform_block);
  EXPECT_EQ(refl.uniform_set, 3u);
  EXPECT_EQ(refl.uniform_binding, 5u);
  // The uniform block keeps its offsets: c2 at 32, stage 1's data at 144 and 240.
  ASSERT_EQ(refl.constants.size(), 1u);
  EXPECT_EQ(refl.constants[0].offset, 32u);
  EXPECT_EQ(refl.stages[1].bump_matrix_offset, 144u);
  EXPECT_EQ(refl.stages[1].bump_luminance_offset, 240u);
  // Base 4: v0 at 4, t0 at 4 + 2 + 0 = 6, t1 at 7.
  EXPECT_EQ(refl.FindInput("v0")->location, 4u);
  EXPECT_EQ(refl.FindInput("t0")->location, 6u);
  EXPECT_EQ(refl.FindInput("t1")->location, 7u);
  EXPECT_TRUE(Contains(r.glsl, "layout(set = 1, binding = 3) uniform sampler2D"));
  EXPECT_TRUE(Contains(r.glsl, "layout(set = 2, binding = 0) uniform sampler2D"));
  EXPECT_TRUE(Contains(r.glsl, "layout(std140, set = 3, binding = 5) uniform"));
  EXPECT_TRUE(Contains(r.glsl, "layout(location = 6) in vec4 ps1x_tc0;"));
  EXPECT_TRUE(Contains(r.reflection_json, "\"binding\": 5"));
  EXPECT_TRUE(Contains(r.glsl, "// stages 0-5 at (set, binding) (1, 3) (2, 0) (0, 2)"));
  EXPECT_FALSE(r.spirv.empty());
}

TEST(Layout, PushConstantsHoldTheConstantsAndTheUniformBlockOnlyTheBumpData) {
  ps1x::ResourceLayout layout;
  layout.push_constants = true;
  ps1x::CompileResult r = CompileWith(kBumpShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  const ps1x::Reflection& refl = r.reflection;
  EXPECT_TRUE(refl.has_push_constants);
  EXPECT_TRUE(refl.constants_in_push_constants);
  EXPECT_FALSE(refl.bump_in_push_constants);
  EXPECT_EQ(refl.push_constant_offset, 0u);
  EXPECT_EQ(refl.push_constant_size, 128u);  // c0..c7
  EXPECT_EQ(refl.constants[0].offset, 32u);  // c2
  // The bump-only block: matrix of stage s at 16 * s, luminance at 96 + 16 * s.
  EXPECT_TRUE(refl.has_uniform_block);
  EXPECT_EQ(refl.uniform_size, 192u);
  EXPECT_EQ(refl.stages[1].bump_matrix_offset, 16u);
  EXPECT_EQ(refl.stages[1].bump_luminance_offset, 112u);
  EXPECT_TRUE(Contains(r.glsl, "layout(push_constant, std430) uniform"));
  EXPECT_TRUE(Contains(r.reflection_json, "\"push_constants\""));
  EXPECT_FALSE(r.spirv.empty());

  // An offset moves every constant: c5 at 64 + 80 = 144, the range [64, 192).
  layout.push_constant_offset = 64;
  layout.max_push_constant_size = 256;
  r = CompileWith(kConstantShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.reflection.push_constant_offset, 64u);
  EXPECT_EQ(r.reflection.push_constant_size, 128u);
  ASSERT_EQ(r.reflection.constants.size(), 1u);
  EXPECT_EQ(r.reflection.constants[0].offset, 144u);
  EXPECT_FALSE(r.reflection.has_uniform_block);
  EXPECT_EQ(r.reflection.uniform_size, 0u);
  EXPECT_TRUE(Contains(r.glsl, "layout(offset = 64) vec4 c[8];"));
}

TEST(Layout, BumpDataInPushConstantsNeedsThreeHundredAndTwentyBytes) {
  ps1x::ResourceLayout layout;
  layout.push_constants = true;
  layout.bump_in_push_constants = true;
  layout.max_push_constant_size = 320;
  // The uniform block's slot is unused, so a stage may take it.
  layout.textures[0] = {0, 8};
  ps1x::CompileResult r = CompileWith(kBumpShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  const ps1x::Reflection& refl = r.reflection;
  EXPECT_TRUE(refl.bump_in_push_constants);
  EXPECT_EQ(refl.push_constant_size, 320u);
  EXPECT_FALSE(refl.has_uniform_block);
  EXPECT_EQ(refl.stages[1].bump_matrix_offset, 128u + 16u);
  EXPECT_EQ(refl.stages[1].bump_luminance_offset, 224u + 16u);
  EXPECT_EQ(refl.stages[0].binding, 8u);
  EXPECT_FALSE(r.spirv.empty());

  // A shader that reads no bump data declares only c0..c7 (128 bytes).
  r = CompileWith(kConstantShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.reflection.push_constant_size, 128u);
  EXPECT_EQ(r.reflection.constants[0].offset, 80u);  // c5
  EXPECT_FALSE(r.reflection.has_uniform_block);
  EXPECT_FALSE(r.spirv.empty());
}

TEST(Layout, FlatColorsAndOutputConversion) {
  ps1x::ResourceLayout layout;
  layout.flat_colors = true;
  layout.output = ps1x::OutputConversion::kSaturate;
  ps1x::CompileResult r = CompileWith(kBumpShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_TRUE(r.reflection.FindInput("v0")->flat);
  EXPECT_FALSE(r.reflection.FindInput("t0")->flat);  // D3DSHADE_FLAT leaves coordinates alone
  EXPECT_TRUE(Contains(r.glsl, "layout(location = 0) flat in vec4 ps1x_v0;"));
  EXPECT_FALSE(Contains(r.glsl, "roundEven(o * 255.0)"));
  EXPECT_EQ(r.reflection.output, ps1x::OutputConversion::kSaturate);
  EXPECT_TRUE(Contains(r.reflection_json, "\"format\": \"saturate\""));
  EXPECT_FALSE(r.spirv.empty());

  layout.output = ps1x::OutputConversion::kNone;
  r = CompileWith(kBumpShader, layout);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_TRUE(Contains(r.glsl, "ps1x_out = R0;"));
  EXPECT_TRUE(Contains(r.reflection_json, "\"format\": \"float\""));
}

struct BadLayout {
  const char* what;
  ps1x::ResourceLayout layout;
  const char* message;
};

TEST(Layout, InvalidLayoutsAreRejectedWithOneSentence) {
  std::vector<BadLayout> cases;
  {
    BadLayout c{"stage on the uniform block", {}, nullptr};
    c.layout.textures[2] = {0, 8};
    c.message = "texture stage 2 and the uniform block both use set 0 binding 8";
    cases.push_back(c);
  }
  {
    BadLayout c{"two stages", {}, nullptr};
    c.layout.textures[4] = {0, 1};
    c.message = "texture stage 1 and texture stage 4 both use set 0 binding 1";
    cases.push_back(c);
  }
  {
    BadLayout c{"bump without push", {}, nullptr};
    c.layout.bump_in_push_constants = true;
    c.message = "bump_in_push_constants needs push_constants";
    cases.push_back(c);
  }
  {
    BadLayout c{"misaligned offset", {}, nullptr};
    c.layout.push_constants = true;
    c.layout.push_constant_offset = 8;
    c.message = "push_constant_offset 8 is not a multiple of 16, the alignment of a vec4";
    cases.push_back(c);
  }
  {
    // 16 + 128 = 144 > 128.
    BadLayout c{"offset past the limit", {}, nullptr};
    c.layout.push_constants = true;
    c.layout.push_constant_offset = 16;
    c.message =
        "the push-constant block needs bytes 16 to 144 (c0-c7), more than the 128 of "
        "max_push_constant_size; lower push_constant_offset or raise max_push_constant_size "
        "to the device's maxPushConstantsSize";
    cases.push_back(c);
  }
  {
    // c0..c7 (128) + 6 matrices (96) + 6 luminance pairs (96) = 320 > 128.
    BadLayout c{"bump data past the limit", {}, nullptr};
    c.layout.push_constants = true;
    c.layout.bump_in_push_constants = true;
    c.message =
        "the push-constant block needs bytes 0 to 320 (c0-c7 and the bump-environment data), "
        "more than the 128 of max_push_constant_size; keep the bump data in the uniform block "
        "or raise max_push_constant_size to the device's maxPushConstantsSize";
    cases.push_back(c);
  }
  {
    BadLayout c{"input base", {}, nullptr};
    c.layout.input_location_base = 9;  // t5 at 9 + 7 = 16
    c.message =
        "input_location_base 9 puts t5 at location 16, beyond the 16 locations (0 to 15) "
        "Vulkan guarantees";
    cases.push_back(c);
  }
  {
    BadLayout c{"output value", {}, nullptr};
    c.layout.output = static_cast<ps1x::OutputConversion>(7);
    c.message = "output is not an OutputConversion value";
    cases.push_back(c);
  }
  for (const BadLayout& c : cases) {
    // A layout is checked whatever the shader uses: kConstantShader reads no stage at all.
    ps1x::CompileResult r = CompileWith(kConstantShader, c.layout);
    EXPECT_FALSE(r.ok()) << c.what;
    ASSERT_EQ(r.messages.size(), 1u) << c.what;
    EXPECT_EQ(r.messages[0].code, "E5007") << c.what;
    EXPECT_EQ(r.messages[0].line, 1u) << c.what;  // located at the version line
    EXPECT_EQ(r.messages[0].text, std::string("invalid CompileOptions::layout: ") + c.message)
        << c.what;
    EXPECT_TRUE(Contains(r.diagnostics, "[E5007]")) << c.what;
  }
}

TEST(Layout, ShaderKeysTellLayoutsApart) {
  ps1x::CompileOptions a, b;
  EXPECT_EQ(ps1x::ShaderKey::Of(a), ps1x::ShaderKey::Of(b));
  EXPECT_EQ(ps1x::ShaderKey::Of(a).text().find("layout"), std::string::npos);
  b.layout.input_location_base = 1;
  EXPECT_NE(ps1x::ShaderKey::Of(a), ps1x::ShaderKey::Of(b));
  ps1x::CompileOptions c;
  c.layout.flat_colors = true;
  EXPECT_NE(ps1x::ShaderKey::Of(b), ps1x::ShaderKey::Of(c));
}

TEST(Layout, LayoutsCompareAsValues) {
  ps1x::ResourceLayout a, b;
  EXPECT_EQ(a, b);
  b.textures[3].binding = 9;
  EXPECT_NE(a, b);
  b = a;
  b.output = ps1x::OutputConversion::kNone;
  EXPECT_NE(a, b);
}

}  // namespace
