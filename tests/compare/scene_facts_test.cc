// The scene runner specializes the shader on what a scene states (glsl::Options::facts): an
// input that holds one value over the draw is compiled in and bound as no varying, and the
// stages' textures bound their fetches. Drawn on the Vulkan device (skipped without one), the
// pixels are those derived by hand and the cross-check finds no difference.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>

#include "runtime/compare/cross_check.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/vulkan/scene_draw.h"
#include "tests/compare/load_util.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

using test_util::Load;
using test_util::Model;

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The section of the shader from the comment of `instruction` to the next instruction's.
std::string Section(const std::string& glsl, const std::string& instruction) {
  const size_t at = glsl.find("// " + instruction + "\n");
  if (at == std::string::npos) return "";
  const size_t end = glsl.find("\n  // ", at + 1);
  return glsl.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// fixed12: v0 = (-0.5, 2, 0.25, 0.75) loads as (0, 1, 0.25, 0.75); t0 = (9.5, -9, 0.25), w = 1.
// r1 = t0 clamped to (8 - 1/4096, -8, 0.25); r0 = r1 + v0 = (8 - 1/4096, -7, 0.5), times the
// texel of stage 2 at t1: at pixel (1, 1), (0.75, 0.75) is the centre of texel (1, 1), white,
// which linear filtering returns as it is: (255, 0, 128) after the output's saturation, and
// alpha 0.75 * 255 = 191.25 -> 191. At pixel (0, 0) the texel is red: (255, 0, 0, 191).
const char* kScene = R"({
  "shader_source": "ps.1.4\ntexcrd r1.rgb, t0\ntexld r2, t1\nadd r0.rgb, r1, v0\nmul r0.rgb, r0, r2\n+mov r0.a, v0\n",
  "size": [2, 2],
  "inputs": {
    "t0": [9.5, -9, 0.25],
    "v0": V0,
    "t1": {"top_left": [0, 0], "top_right": [1, 0], "bottom_left": [0, 1]}
  },
  "textures": {"2": {"type": "2d", "size": [2, 2], "format": "rgba8", "filter": "linear",
                     "texels": [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                                [255, 255, 255, 255]]}}})";

std::string SceneWithV0(const std::string& v0) {
  std::string s = kScene;
  s.replace(s.find("V0"), 2, v0);
  return s;
}

struct Drawn {
  std::string glsl;
  vulkan::DrawnFrame frame;
};

// Draws the scene in fixed12 and keeps the GLSL it compiled; nullopt without a device.
std::optional<Drawn> Draw(const scene::LoadedScene& ls) {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  Result<vulkan::Context*> context = vulkan::ProcessContext();
  if (!context) return std::nullopt;
  Drawn d;
  vulkan::SetGlslPatchForTesting([&](const std::string& glsl) {
    d.glsl = glsl;
    return glsl;
  });
  Result<vulkan::SceneDrawn> drawn = vulkan::DrawScene(**context, ls, Model("fixed12", 14));
  vulkan::SetGlslPatchForTesting({});
  EXPECT_EQ(test::ErrorOf(drawn), "");
  if (drawn) d.frame = std::move(drawn->frame);
  return d;
}

std::array<uint8_t, 4> Pixel(const vulkan::DrawnFrame& f, uint32_t x, uint32_t y) {
  const size_t i = (size_t(y) * f.width + x) * 4;
  if (f.rgba8.size() < i + 4) return {};
  return {f.rgba8[i], f.rgba8[i + 1], f.rgba8[i + 2], f.rgba8[i + 3]};
}

TEST(SceneFactsTest, InputsOfOneValueAreCompiledIn) {
  const scene::LoadedScene ls = Load(SceneWithV0("[-0.5, 2, 0.25, 0.75]"));
  const std::optional<Drawn> d = Draw(ls);
  if (!d) GTEST_SKIP() << "no Vulkan device";
  const std::string& g = d->glsl;
  EXPECT_TRUE(Has(g, "precise vec4 ps1x_tc0 = vec4(9.5, -9.0, 0.25, 1.0);  // known when compiled"))
      << g;
  EXPECT_TRUE(
      Has(g, "precise vec4 V0 = vec4(0.0, 1.0, 0.25, 0.75);  // known when compiled, loaded"))
      << g;
  EXPECT_FALSE(Has(g, "in vec4 ps1x_tc0")) << g;
  EXPECT_FALSE(Has(g, "in vec4 ps1x_v0")) << g;
  EXPECT_TRUE(Has(g, "in vec4 ps1x_tc1")) << g;
  // texcrd's value is known beyond the range on x and y: it keeps its clamp. The fetch from
  // the rgba8 stage is a grid value in [0, 1] (fixed12 quantizes fetches), or NaN, as a linear
  // filter gives at an infinite coordinate: no quantization, and the clamp that makes NaN -8.
  EXPECT_FALSE(Has(Section(g, "texcrd r1.rgb, t0"), "stored as it is")) << g;
  EXPECT_TRUE(Has(Section(g, "texld r2, t1"), "// no quantization: on the grid")) << g;
  EXPECT_TRUE(Has(Section(g, "texld r2, t1"), "ps1x_range(r)")) << g;
  EXPECT_EQ(Pixel(d->frame, 1, 1), (std::array<uint8_t, 4>{255, 0, 128, 191}));
  EXPECT_EQ(Pixel(d->frame, 0, 0), (std::array<uint8_t, 4>{255, 0, 0, 191}));

  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed12", 14), VulkanRunner(), {}, &r)), "");
  EXPECT_EQ(r.diff.mismatched, 0u);
}

// A gradient is no known value, even with equal corners: v0 stays an input, and the same
// pixels come out.
TEST(SceneFactsTest, GradientsStayInputs) {
  const scene::LoadedScene ls = Load(SceneWithV0(
      R"({"top_left": [-0.5, 2, 0.25, 0.75], "top_right": [-0.5, 2, 0.25, 0.75],
          "bottom_left": [-0.5, 2, 0.25, 0.75]})"));
  const std::optional<Drawn> d = Draw(ls);
  if (!d) GTEST_SKIP() << "no Vulkan device";
  EXPECT_TRUE(Has(d->glsl, "in vec4 ps1x_v0")) << d->glsl;
  EXPECT_FALSE(Has(d->glsl, "in vec4 ps1x_tc0")) << d->glsl;
  EXPECT_EQ(Pixel(d->frame, 1, 1), (std::array<uint8_t, 4>{255, 0, 128, 191}));
  EXPECT_EQ(Pixel(d->frame, 0, 0), (std::array<uint8_t, 4>{255, 0, 0, 191}));
}

}  // namespace
}  // namespace ps1x::compare
