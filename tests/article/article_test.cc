// The chapter's shaders (testdata/article/): every scene runs on the reference interpreter in
// each profile it lists with all of its expectations met (the expected pixels are derived by
// hand in the scenes' comments), and every program stays within its derived allowance of the
// ideal function (bench/article/article_cases.cc) over all of the scene's pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/article/article_cases.h"
#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::article {
namespace {

std::string ScenePath(const std::string& name) {
  return (std::filesystem::path(PS1X_SOURCE_DIR) / "testdata" / "article" / (name + ".json"))
      .string();
}

class ArticleTest : public testing::TestWithParam<std::string> {};

TEST_P(ArticleTest, ExpectationsHoldInEveryProfile) {
  scene::LoadResult r = scene::LoadScene(ScenePath(GetParam()));
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_EQ(r.warnings, 0u) << r.messages;
  const scene::LoadedScene& s = *r.scene;
  // Both profiles the chapter's numbers are compared in.
  EXPECT_NE(std::find(s.scene.precisions.begin(), s.scene.precisions.end(), "fixed8"),
            s.scene.precisions.end());
  EXPECT_NE(std::find(s.scene.precisions.begin(), s.scene.precisions.end(), "float"),
            s.scene.precisions.end());
  for (const std::string& name : scene::ScenePrecisions(s.scene)) {
    auto model = ResolveNumericModel(name, s.program.version.code());
    ASSERT_TRUE(model) << model.error().message;
    interp::Output out;
    ASSERT_EQ(test::ErrorOf(scene::RenderReference(s, *model, &out)), "");
    int applied = 0;
    // Scenes with a mesh: probes on pixels it does not cover must say "covered": false.
    const std::vector<uint8_t>* covered = s.mesh ? &s.covered : nullptr;
    for (const scene::ProbeResult& p :
         scene::CheckExpectations(s.scene, out, Describe(*model), covered)) {
      if (!p.applies) continue;
      ++applied;
      for (const std::string& f : p.failures)
        ADD_FAILURE() << name << ": " << f << "\n  derivation: " << p.expect->comment;
    }
    EXPECT_GE(applied, 3) << name << ": too few probes apply";
  }
}

TEST_P(ArticleTest, WithinAllowanceOfTheIdealFunction) {
  const std::string& case_name = GetParam();
  scene::LoadResult r = scene::LoadScene(ScenePath(case_name));
  ASSERT_TRUE(r.scene) << r.messages;
  const scene::LoadedScene& s = *r.scene;
  auto ideal = IdealImage(case_name, s);
  ASSERT_TRUE(ideal);
  ASSERT_EQ(ideal->size(), size_t(s.scene.width) * s.scene.height);
  for (const char* name : {"fixed8", "float"}) {
    auto model = ResolveNumericModel(name, s.program.version.code());
    ASSERT_TRUE(model) << model.error().message;
    interp::Output out;
    ASSERT_EQ(test::ErrorOf(scene::RenderReference(s, *model, &out)), "");
    double worst = 0;
    size_t at = 0;
    for (size_t i = 0; i < ideal->size(); ++i)
      for (int c = 0; c < 3; ++c) {
        double e = std::abs(out.rgba8[i][c] / 255.0 - (*ideal)[i][c]);
        if (e > worst) worst = e, at = i;
      }
    auto allowance = Allowance(case_name, s, *model);
    ASSERT_TRUE(allowance);
    EXPECT_LE(worst, *allowance) << name << ": worst pixel [" << at % s.scene.width << ", "
                                 << at / s.scene.width << "]";
    // The program does compute the function: a shader that ignored its input (a constant
    // image) would miss the ideal by far more than the allowance somewhere.
    double lo = 1, hi = 0;
    for (const auto& p : *ideal) lo = std::min(lo, p[0]), hi = std::max(hi, p[0]);
    EXPECT_GT(hi - lo, 2 * *allowance) << name << ": the scene does not exercise the function";
  }
}

std::string NameOf(const testing::TestParamInfo<std::string>& param) {
  return param.param;
}

INSTANTIATE_TEST_SUITE_P(Article, ArticleTest, testing::ValuesIn(CaseNames()), NameOf);

// Every scene of testdata/article is a case (none is left out of the ideal comparison).
TEST(ArticleInventoryTest, EveryScenesHasAnIdeal) {
  std::vector<std::string> names = CaseNames();
  std::filesystem::path dir = std::filesystem::path(PS1X_SOURCE_DIR) / "testdata" / "article";
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    ++scenes;
    EXPECT_NE(std::find(names.begin(), names.end(), e.path().stem().string()), names.end())
        << e.path();
  }
  EXPECT_EQ(size_t(scenes), names.size());
}

// The scenes' c0 and c1 are the fit's A' = A / K^(1/4) and B' = B / K^(1/4) for the table
// _x4, _x4, _x4 (K^(1/4) = 11.3137), written with 7 digits.
TEST(ArticleConstantsTest, ScenesHoldTheFitsConstants) {
  struct Case {
    const char* scene;
    double n;
  };
  for (Case c :
       {Case{"pow_const", 16}, Case{"smooth_symmetric", 16}, Case{"smooth_select", 16},
        Case{"smooth_asymmetric", 12}, Case{"volume_light", 8}, Case{"volume_light_sphere", 8}}) {
    scene::LoadResult r = scene::LoadScene(ScenePath(c.scene));
    ASSERT_TRUE(r.scene) << r.messages;
    auto [a, b] = ChapterConstants(c.n);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(r.scene->scene.constants.at(0)[i], a, 5e-7) << c.scene;
      EXPECT_NEAR(r.scene->scene.constants.at(1)[i], b, 5e-7) << c.scene;
    }
  }
  // Known values (power-function.md): m = 4, n = 16 has A ~ 3.52 (A' = 0.3115).
  EXPECT_NEAR(ChapterConstants(16)[0] * 8 * std::sqrt(2.0), 3.5248, 1e-4);
  // pow_per_pixel: c0 = K^(-1/4) = 1 / (8 sqrt 2) = 0.0883883.
  scene::LoadResult r = scene::LoadScene(ScenePath("pow_per_pixel"));
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_NEAR(r.scene->scene.constants.at(0)[0], 1.0 / (8 * std::sqrt(2.0)), 5e-7);
}

}  // namespace
}  // namespace ps1x::article
