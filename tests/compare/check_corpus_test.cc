// The cross-check on the Vulkan device: every scene of testdata/scenes and tests/compare/scenes
// in every profile it lists must agree with the reference interpreter (no mismatched pixel in
// clamp, fixed8 and fixed12; no channel off by more than 1 in float). Skipped when no Vulkan
// device exists; lavapipe is selected when VK_DRIVER_FILES is unset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/compare/cross_check.h"
#include "runtime/compare/report.h"
#include "runtime/compare/vulkan_runner.h"
#include "runtime/scene/image_io.h"
#include "tests/compare/corpus_scenes.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

void UseLavapipeByDefault() {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
}

class CheckCorpusTest : public testing::TestWithParam<std::string> {};

TEST_P(CheckCorpusTest, GpuAgreesWithTheReference) {
  UseLavapipeByDefault();
  scene::LoadOptions load_options;
  load_options.read_image = &scene::ReadImage;
  scene::LoadResult loaded = scene::LoadScene(GetParam(), load_options);
  ASSERT_TRUE(loaded.scene) << loaded.messages;
  const scene::LoadedScene& ls = *loaded.scene;
  const GpuRunner gpu = VulkanRunner();
  for (const std::string& name : scene::ScenePrecisions(ls.scene)) {
    auto model = ResolveNumericModel(name, ls.program.version.code());
    ASSERT_TRUE(model) << model.error().message;
    CheckResult r;
    Status checked = CrossCheck(ls, *model, gpu, {}, &r);
    if (!checked && checked.error().kind == ErrorKind::kNoDevice)
      GTEST_SKIP() << checked.error().message;
    ASSERT_EQ(test::ErrorOf(checked), "");
    EXPECT_TRUE(r.inputs_captured || ls.program.instructions.empty() || r.inputs.empty());
    EXPECT_EQ(r.diff.mismatched, 0u) << FailureText(r);
    EXPECT_LE(r.diff.max_abs_diff_8bit, r.tolerance_8bit) << SummaryLine(r);
  }
}

std::string NameOf(const testing::TestParamInfo<std::string>& info) {
  std::filesystem::path p(info.param);
  std::string n = p.parent_path().filename().string() + "_" + p.stem().string();
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Scenes, CheckCorpusTest, testing::ValuesIn(ps1x::test::CorpusScenes()),
                         NameOf);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CheckCorpusTest);

}  // namespace
}  // namespace ps1x::compare
