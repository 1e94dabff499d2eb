// The embedding API as an application sees it: only <ps1x/ps1x.h> and <ps1x/ps1x_vulkan.h>.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_vulkan.h"

namespace {

// r0 = texld(stage 0, t0) * c1 + c0 with c1 defined in the shader and c0 from the API.
constexpr const char* kShader =
    "ps.1.4\n"
    "def c1, 0.75, 0, 1, 0.75\n"
    "texld r0, t0\n"
    "mad r0, r0, c1, c0\n";

// A 2x1 target over a 2x1 rgba8 texture, point sampled, t0 = (u, v) across the quad.
//
// Pixel centres: u = (x + 0.5) / 2 = 0.25 and 0.75, v = 0.5, so pixel 0 samples texel 0 and
// pixel 1 samples texel 1 (point filter: floor(u * 2)).
//   texel 0 = (255, 0, 0, 255) -> (1, 0, 0, 1);  texel 1 = (0, 0, 255, 0) -> (0, 0, 1, 0)
//   c1 = (0.75, 0, 1, 0.75), c0 = (0.25, 0.25, 0, 0.25)
//   pixel 0: (1*0.75 + 0.25, 0 + 0.25, 0 + 0, 1*0.75 + 0.25) = (1, 0.25, 0, 1)
//   pixel 1: (0 + 0.25, 0 + 0.25, 1*1 + 0, 0 + 0.25)         = (0.25, 0.25, 1, 0.25)
// Every value is a multiple of 1/4096 inside [-8, 8], so fixed12 changes nothing, and the
// UNORM8 output is roundEven(x * 255): 1 -> 255, 0.25 -> 63.75 -> 64, 0 -> 0.
constexpr std::array<uint8_t, 4> kPixel0{255, 64, 0, 255};
constexpr std::array<uint8_t, 4> kPixel1{64, 64, 255, 64};

ps1x::DrawInputs TwoPixelInputs() {
  ps1x::DrawInputs in;
  in.width = 2;
  in.height = 1;
  in.texcoords[0] = ps1x::Varying::Gradient({0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1});
  in.constants[0] = {0.25f, 0.25f, 0.0f, 0.25f};
  auto tex = std::make_shared<ps1x::TextureImage>();
  tex->type = ps1x::TextureType::k2d;
  tex->width = 2;
  tex->height = 1;
  tex->format = ps1x::TexelFormat::kRgba8;
  tex->codes = {255, 0, 0, 255, 0, 0, 255, 0};
  in.stages[0].texture = tex;
  return in;
}

TEST(ApiCompile, Ps14ShaderCompilesToGlslAndSpirv) {
  ps1x::CompileResult r = ps1x::Compile(kShader, "shader.psh");
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.errors, 0u);
  EXPECT_EQ(r.version_code, 14);
  EXPECT_EQ(r.numeric.name, "fixed12");  // "default" for ps.1.4 (architecture.md)
  EXPECT_NE(r.glsl.find("#version 450"), std::string::npos);
  ASSERT_GE(r.spirv.size(), 5u);
  EXPECT_EQ(r.spirv[0], 0x07230203u);  // the SPIR-V magic number
  EXPECT_NE(r.ir.find("texld r0, t0"), std::string::npos);
  std::string error;
  auto text = ps1x::DisassembleSpirv(r.spirv, &error);
  ASSERT_TRUE(text.has_value()) << error;
  EXPECT_NE(text->find("OpEntryPoint Fragment"), std::string::npos);
}

TEST(ApiCompile, ReflectionListsWhatTheShaderReads) {
  ps1x::CompileResult r = ps1x::Compile(kShader, "shader.psh");
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  const ps1x::Reflection& refl = r.reflection;
  EXPECT_EQ(refl.version_code, 14);
  // Stage 0 is sampled as a 2d texture at set 0, binding 0 (binding = stage).
  ASSERT_EQ(refl.stages.size(), 1u);
  const ps1x::StageInfo* s0 = refl.FindStage(0);
  ASSERT_NE(s0, nullptr);
  EXPECT_TRUE(s0->sampled);
  EXPECT_EQ(s0->set, 0u);
  EXPECT_EQ(s0->binding, 0u);
  EXPECT_EQ(s0->type, ps1x::TextureType::k2d);
  EXPECT_FALSE(s0->bump_matrix);
  // c0 comes from the API at offset 0; c1 is defined by `def` and folded into the code.
  ASSERT_EQ(refl.constants.size(), 1u);
  EXPECT_EQ(refl.constants[0].index, 0);
  EXPECT_EQ(refl.constants[0].offset, 0u);
  EXPECT_TRUE(refl.ReadsConstant(0));
  EXPECT_FALSE(refl.ReadsConstant(1));
  // One interpolated input: texture coordinate set 0 at location 2 + 0; no colour input.
  ASSERT_EQ(refl.inputs.size(), 1u);
  const ps1x::InputInfo* t0 = refl.FindInput("t0");
  ASSERT_NE(t0, nullptr);
  EXPECT_EQ(t0->kind, ps1x::InputInfo::Kind::kTexcoord);
  EXPECT_EQ(t0->location, 2u);
  EXPECT_EQ(refl.FindInput("v0"), nullptr);
  // The uniform block holds only c0..c7 (no bump data): 8 vec4 = 128 bytes at binding 8.
  EXPECT_TRUE(refl.has_uniform_block);
  EXPECT_EQ(refl.uniform_binding, 8u);
  EXPECT_EQ(refl.uniform_size, 128u);
  EXPECT_FALSE(refl.writes_depth);
  EXPECT_FALSE(refl.discards);
  EXPECT_NE(r.reflection_json.find("\"binding\": 8"), std::string::npos);
  EXPECT_NE(r.reflection_json.find("\"c0\""), std::string::npos);
}

TEST(ApiCompile, SamplerTypeAndBumpDataAreReflected) {
  // texbem t1, t0 reads stage 1's bump matrix; stage 0 is compiled for a cube map here.
  ps1x::CompileOptions options;
  options.texture_types[0] = ps1x::TextureType::kCube;
  ps1x::CompileResult r =
      ps1x::Compile("ps.1.1\ntex t0\ntexbem t1, t0\nmov r0, t1\n", "bem.psh", options);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.numeric.name, "fixed8");  // "default" for ps.1.1
  const ps1x::StageInfo* s0 = r.reflection.FindStage(0);
  ASSERT_NE(s0, nullptr);
  EXPECT_EQ(s0->type, ps1x::TextureType::kCube);
  EXPECT_FALSE(s0->bump_matrix);
  const ps1x::StageInfo* s1 = r.reflection.FindStage(1);
  ASSERT_NE(s1, nullptr);
  EXPECT_EQ(s1->type, ps1x::TextureType::k2d);
  EXPECT_TRUE(s1->bump_matrix);
  EXPECT_EQ(s1->bump_matrix_offset, 128u + 16u * 1u);  // bumpenv[1]
  EXPECT_EQ(r.reflection.uniform_size, 320u);          // constants and bump data
}

TEST(ApiCompile, BadShaderGivesLocatedDiagnostics) {
  ps1x::CompileResult r = ps1x::Compile("ps.1.4\nfrobnicate r0, r1\n", "bad.psh");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.shader, nullptr);
  EXPECT_GE(r.errors, 1u);
  EXPECT_TRUE(r.glsl.empty());
  EXPECT_TRUE(r.spirv.empty());
  ASSERT_FALSE(r.messages.empty());
  const ps1x::Message& m = r.messages[0];
  EXPECT_EQ(m.severity, ps1x::Message::Severity::kError);
  EXPECT_EQ(m.file, "bad.psh");
  EXPECT_EQ(m.line, 2u);  // the unknown mnemonic starts line 2
  EXPECT_EQ(m.column, 1u);
  ASSERT_FALSE(m.code.empty());
  EXPECT_EQ(m.code[0], 'E');
  EXPECT_EQ(m.begin, 7u);  // "ps.1.4\n" is 7 bytes
  EXPECT_EQ(r.diagnostics.rfind("bad.psh:2:1: error: ", 0), 0u) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("[" + m.code + "]"), std::string::npos);
}

TEST(ApiCompile, InvalidPrecisionIsADiagnostic) {
  ps1x::CompileOptions options;
  options.precision = "fixed99";
  ps1x::CompileResult r = ps1x::Compile(kShader, "shader.psh", options);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].code, "E5001");
  EXPECT_EQ(r.messages[0].line, 1u);  // located at the version line
  EXPECT_NE(r.messages[0].text.find("fixed99"), std::string::npos);
}

TEST(ApiCompile, ExplicitNumericModelIsUsed) {
  std::string error;
  auto clamp = ps1x::ResolvePrecision("clamp", 14, &error);
  ASSERT_TRUE(clamp.has_value()) << error;
  EXPECT_TRUE(clamp->clamp_range);
  EXPECT_EQ(clamp->range_max, 8.0f);  // ps.1.4 range (architecture.md)
  EXPECT_FALSE(ps1x::ResolvePrecision("nonsense", 14, &error).has_value());
  EXPECT_FALSE(error.empty());
  ps1x::CompileOptions options;
  options.numeric = clamp;
  options.precision = "not used";
  ps1x::CompileResult r = ps1x::Compile(kShader, "shader.psh", options);
  ASSERT_TRUE(r.ok()) << r.diagnostics;
  EXPECT_EQ(r.reflection.precision, "clamp");
}

TEST(ApiReference, HandDerivedPixels) {
  for (const char* precision : {"default", "float", "fixed12"}) {
    ps1x::CompileOptions options;
    options.precision = precision;
    options.emit_glsl = false;  // the reference needs only the front end
    ps1x::CompileResult c = ps1x::Compile(kShader, "shader.psh", options);
    ASSERT_TRUE(c.ok()) << c.diagnostics;
    EXPECT_TRUE(c.glsl.empty());
    ps1x::RunResult r = ps1x::RunReference(*c.shader, TwoPixelInputs());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.device, "reference");
    ASSERT_EQ(r.frame.width, 2);
    ASSERT_EQ(r.frame.height, 1);
    EXPECT_EQ(r.frame.Rgba8At(0, 0), kPixel0) << precision;
    EXPECT_EQ(r.frame.Rgba8At(1, 0), kPixel1) << precision;
    ASSERT_EQ(r.frame.color.size(), 2u);
    EXPECT_EQ(r.frame.color[1][2], 1.0f);
    EXPECT_FALSE(r.frame.DiscardedAt(0, 0));
  }
}

TEST(ApiReference, DefaultInputsAreDirect3Ds) {
  // No inputs given: v0 reads (1, 1, 1, 1) and v1 (0, 0, 0, 0).
  ps1x::CompileResult c = ps1x::Compile("ps.1.1\nadd r0, v0, v1\n", "v.psh");
  ASSERT_TRUE(c.ok()) << c.diagnostics;
  ps1x::RunResult r = ps1x::RunReference(*c.shader, {});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.frame.Rgba8At(0, 0), (std::array<uint8_t, 4>{255, 255, 255, 255}));
}

TEST(ApiReference, BadInputsAreErrorsNotCrashes) {
  ps1x::CompileResult c = ps1x::Compile(kShader, "shader.psh");
  ASSERT_TRUE(c.ok()) << c.diagnostics;
  ps1x::DrawInputs in = TwoPixelInputs();
  in.width = 0;
  ps1x::RunResult r = ps1x::RunReference(*c.shader, in);
  EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(r.error.find("size"), std::string::npos);

  in = TwoPixelInputs();
  auto tex = std::make_shared<ps1x::TextureImage>(*in.stages[0].texture);
  tex->codes[0] = 256;  // rgba8 codes are 0..255
  in.stages[0].texture = tex;
  r = ps1x::RunReference(*c.shader, in);
  EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(r.error.find("texture stage 0"), std::string::npos) << r.error;

  in = TwoPixelInputs();
  tex = std::make_shared<ps1x::TextureImage>(*in.stages[0].texture);
  tex->codes.pop_back();  // 7 codes for 2 texels of 4 components
  in.stages[0].texture = tex;
  r = ps1x::RunReference(*c.shader, in);
  EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);

  in = TwoPixelInputs();
  tex = std::make_shared<ps1x::TextureImage>(*in.stages[0].texture);
  tex->type = ps1x::TextureType::kCube;  // the shader was compiled for 2d at stage 0
  in.stages[0].texture = tex;
  r = ps1x::RunReference(*c.shader, in);
  EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(r.error.find("compiled for 2d"), std::string::npos) << r.error;
}

TEST(ApiScene, InlineSceneRunsAndChecksExpectations) {
  // The scene states the draw of TwoPixelInputs(); the expectations are kPixel0 and kPixel1.
  const std::string scene = R"({
    "shader_source": "ps.1.4\ndef c1, 0.75, 0, 1, 0.75\ntexld r0, t0\nmad r0, r0, c1, c0\n",
    "size": [2, 1],
    "constants": {"c0": [0.25, 0.25, 0, 0.25]},
    "inputs": {"t0": {"top_left": [0, 0, 0, 1], "top_right": [1, 0, 0, 1],
                      "bottom_left": [0, 1, 0, 1]}},
    "textures": {"0": {"type": "2d", "size": [2, 1], "format": "rgba8",
                       "texels": [[255, 0, 0, 255], [0, 0, 255, 0]]}},
    "expect": [{"pixel": [0, 0], "rgba8": [255, 64, 0, 255]},
               {"pixel": [1, 0], "rgba8": [64, 64, 255, 64]}]
  })";
  ps1x::SceneResult r = ps1x::RunSceneText("inline.json", scene);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.precision, "fixed12");
  EXPECT_EQ(r.passed, 2u);
  EXPECT_EQ(r.failed, 0u);
  ASSERT_EQ(r.probes.size(), 2u);
  EXPECT_EQ(r.probes[1].rgba8, kPixel1);

  // A wrong expectation fails the run.
  std::string wrong = scene;
  wrong.replace(wrong.find("[64, 64, 255, 64]"), 17, "[64, 64, 255, 99]");
  r = ps1x::RunSceneText("inline.json", wrong);
  EXPECT_EQ(r.status, ps1x::RunStatus::kFailed);
  EXPECT_EQ(r.failed, 1u);

  // A scene that is not JSON is an error with a located message.
  r = ps1x::RunSceneText("broken.json", "{\"size\": [2,");
  EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(r.error.find("broken.json:1:"), std::string::npos) << r.error;
}

// Vulkan: skipped where no device exists; the hand-derived pixels must come out of the GPU
// too (every value is exact in fixed12, so the draw agrees with the reference bit for bit).
class ApiVulkan : public ::testing::Test {
 protected:
  void SetUp() override {
    created_ = ps1x::CreateDevice();
    if (created_.status == ps1x::RunStatus::kNoDevice)
      GTEST_SKIP() << "no Vulkan device: " << created_.error;
    ASSERT_NE(created_.device, nullptr) << created_.error;
  }
  ps1x::DeviceResult created_;
};

TEST_F(ApiVulkan, DrawOnACreatedDevice) {
  ps1x::CompileResult c = ps1x::Compile(kShader, "shader.psh");
  ASSERT_TRUE(c.ok()) << c.diagnostics;
  ps1x::RunResult r = ps1x::RunVulkan(*created_.device, *c.shader, TwoPixelInputs());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_FALSE(r.device.empty());
  EXPECT_EQ(r.frame.Rgba8At(0, 0), kPixel0);
  EXPECT_EQ(r.frame.Rgba8At(1, 0), kPixel1);
  EXPECT_FALSE(ps1x::DescribeDevice(*created_.device).name.empty());
}

TEST_F(ApiVulkan, DrawOnTheApplicationsDevice) {
  // The application's handles (here: those of a device ps1x made) are wrapped, not owned.
  ps1x::VulkanHandles handles = ps1x::HandlesOf(*created_.device);
  ASSERT_NE(handles.device, VK_NULL_HANDLE);
  ps1x::DevicePtr wrapped = ps1x::WrapDevice(handles);
  ASSERT_NE(wrapped, nullptr);
  EXPECT_EQ(ps1x::HandlesOf(*wrapped).queue, handles.queue);
  ps1x::CompileResult c = ps1x::Compile(kShader, "shader.psh");
  ASSERT_TRUE(c.ok()) << c.diagnostics;
  ps1x::RunResult r = ps1x::RunVulkan(*wrapped, *c.shader, TwoPixelInputs());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.frame.Rgba8At(0, 0), kPixel0);
  EXPECT_EQ(r.frame.Rgba8At(1, 0), kPixel1);
  wrapped.reset();  // leaves the handles alone: the created device still draws
  r = ps1x::RunVulkan(*created_.device, *c.shader, TwoPixelInputs());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.frame.Rgba8At(1, 0), kPixel1);

  EXPECT_EQ(ps1x::WrapDevice({}), nullptr);
}

TEST_F(ApiVulkan, ShaderWithoutSpirvIsRejected) {
  ps1x::CompileOptions options;
  options.emit_spirv = false;
  ps1x::CompileResult c = ps1x::Compile(kShader, "shader.psh", options);
  ASSERT_TRUE(c.ok()) << c.diagnostics;
  ps1x::RunResult r = ps1x::RunVulkan(*created_.device, *c.shader, TwoPixelInputs());
  EXPECT_EQ(r.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(r.error.find("emit_spirv"), std::string::npos);
}

TEST_F(ApiVulkan, CheckSceneOnTheDevice) {
  std::vector<ps1x::CheckResult> results =
      ps1x::CheckScene(std::string(PS1X_SOURCE_DIR) + "/tests/compare/scenes/gradient_fixed8.json",
                       {}, created_.device.get());
  ASSERT_FALSE(results.empty());
  for (const ps1x::CheckResult& r : results) {
    EXPECT_TRUE(r.passed()) << r.error << r.diagnostics;
    EXPECT_GT(r.pixels, 0u);
    EXPECT_EQ(r.mismatched, 0u);
    EXPECT_NE(r.json.find("\"mismatched\""), std::string::npos);
  }
}

}  // namespace
