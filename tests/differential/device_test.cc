// `ps1x fuzz` against the Vulkan device (skipped without one): a short campaign agrees with the
// reference, and a writer bug injected into the generated GLSL is found and reduced to a
// program of a few instructions.
#include <gtest/gtest.h>

#include <string>

#include "runtime/compare/vulkan_runner.h"
#include "runtime/fuzz/campaign.h"
#include "runtime/fuzz/generator.h"
#include "runtime/fuzz/reduce.h"
#include "runtime/vulkan/scene_draw.h"
#include "tests/support/status.h"

namespace ps1x::fuzz {
namespace {

using Json = nlohmann::ordered_json;

bool HaveDevice() {
  return vulkan::ProcessContext().ok();
}

TEST(DeviceFuzzTest, ShortCampaignAgrees) {
  if (!HaveDevice()) GTEST_SKIP() << "no Vulkan device";
  CampaignOptions o;
  o.count = 12;
  o.seed = 4;
  o.variants = 1;
  int rc = -1;
  const Json summary = RunCampaign(o, compare::VulkanRunner(), &rc);
  EXPECT_EQ(rc, 0) << summary.dump(2);
  EXPECT_EQ(summary["programs"], 12);
  EXPECT_EQ(summary["generator_bugs"], 0);
  EXPECT_FALSE(summary["device"].get<std::string>().empty());
  for (const char* p : {"fixed8", "fixed12", "clamp", "float"}) {
    EXPECT_EQ(summary["profiles"][p]["checked"], 12) << p;
    EXPECT_EQ(summary["profiles"][p]["mismatched_programs"], 0) << p;
  }
  EXPECT_LE(summary["profiles"]["float"]["max_diff_8bit"].get<int>(), 1);
}

// The injected bug: lrp's (1 - f) becomes (0.98 - f) in the generated GLSL.
std::string BreakLrp(const std::string& glsl) {
  std::string out = glsl;
  const std::string from = "+ ((1.0 - ", to = "+ ((0.98 - ";
  for (size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size()))
    out.replace(at, from.size(), to);
  return out;
}

TEST(DeviceFuzzTest, InjectedWriterBugReducesToAFewInstructions) {
  if (!HaveDevice()) GTEST_SKIP() << "no Vulkan device";
  vulkan::SetGlslPatchForTesting(&BreakLrp);
  const compare::GpuRunner gpu = compare::VulkanRunner();
  // The first generated case with an lrp that the bug changes.
  std::optional<Case> failing;
  for (uint64_t i = 0; i < 60 && !failing; ++i) {
    Case c = GenerateCase(17, i);
    if (!c.program || c.shader.find("lrp") == std::string::npos) continue;
    compare::CheckResult r;
    if (VerdictOf(CheckSceneText("bug.json", c.scene, "fixed8", gpu, &r)) == Verdict::kFail)
      failing = std::move(c);
  }
  ASSERT_TRUE(failing.has_value()) << "no generated case exposes the injected bug";
  FailPredicate fails = [&](const std::string&, const Json& s) {
    compare::CheckResult r;
    return VerdictOf(CheckSceneText("bug.json", s, "fixed8", gpu, &r)) == Verdict::kFail;
  };
  const Reduction red = Reduce(failing->shader, failing->scene, fails, 300);
  vulkan::SetGlslPatchForTesting({});
  EXPECT_LE(red.instructions, 3) << red.shader;
  EXPECT_NE(red.shader.find("lrp"), std::string::npos) << red.shader;
  EXPECT_TRUE(CompileShader(red.shader).ok());
  // Without the bug the reduced case passes: the failure was the injected one.
  compare::CheckResult r;
  Result<Verdict> checked = CheckSceneText("bug.json", red.scene, "fixed8", gpu, &r);
  ASSERT_EQ(test::ErrorOf(checked), "");
  EXPECT_EQ(*checked, Verdict::kPass);
}

}  // namespace
}  // namespace ps1x::fuzz
