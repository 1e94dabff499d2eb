// JSON, text and HTML output of cross-check results, and the report folder's files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/compare/report.h"
#include "runtime/scene/image_io.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

// A 2x1 check whose GPU frame is off by 3 in R at pixel (1, 0).
CheckResult FailedCheck() {
  CheckResult r;
  r.scene = "testdata/scenes/some scene.json";
  r.precision = "fixed8";
  r.device = "llvmpipe <test>";
  r.shader = "(inline)";
  r.width = 2;
  r.height = 1;
  r.reference.width = r.gpu.width = 2;
  r.reference.height = r.gpu.height = 1;
  r.reference.rgba8 = {{{10, 20, 30, 255}}, {{40, 50, 60, 255}}};
  r.reference.color = {{10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1}, {40 / 255.0f, 0, 0, 1}};
  r.reference.discarded = {0, 0};
  r.gpu = r.reference;
  r.gpu.rgba8[1][0] = 43;
  r.diff = *DiffFrames(r.reference, r.gpu, {});
  r.kinds.assign(2, MismatchKind::kArithmetic);
  r.arithmetic = 1;
  FirstMismatch fm;
  fm.pixel = *r.diff.first_mismatch;
  fm.divergence = "unknown";
  fm.reference_trace.push_back({0, 2, "mov r0, v0", "r0", {40 / 255.0f, 0, 0, 1}});
  r.first_mismatch = fm;
  return r;
}

TEST(CheckJsonTest, HasTheContractFieldsAndTheFirstMismatch) {
  nlohmann::ordered_json j = CheckToJson(FailedCheck());
  EXPECT_EQ(j["scene"], "testdata/scenes/some scene.json");
  EXPECT_EQ(j["pixels"], 2);
  EXPECT_EQ(j["mismatched"], 1);
  EXPECT_EQ(j["max_abs_diff_8bit"], 3);
  EXPECT_EQ(j["precision"], "fixed8");
  EXPECT_EQ(j["device"], "llvmpipe <test>");
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["classification"]["arithmetic"], 1);
  EXPECT_EQ(j["classification"]["filtering"], 0);
  // 8 channel values: 7 equal, 1 off by 3.
  EXPECT_EQ(j["histogram"]["0"], 7);
  EXPECT_EQ(j["histogram"]["3"], 1);
  EXPECT_EQ(j["first_mismatch"]["pixel"], nlohmann::ordered_json({1, 0}));
  EXPECT_EQ(j["first_mismatch"]["reference"], nlohmann::ordered_json({40, 50, 60, 255}));
  EXPECT_EQ(j["first_mismatch"]["gpu"], nlohmann::ordered_json({43, 50, 60, 255}));
  EXPECT_EQ(j["first_mismatch"]["kind"], "arithmetic");
  EXPECT_EQ(j["first_mismatch"]["reference_trace"][0]["instruction"], "mov r0, v0");
  EXPECT_EQ(j["first_mismatch"]["reference_trace"][0]["dst"], "r0");
}

TEST(CheckJsonTest, APassingCheckHasANullFirstMismatch) {
  CheckResult r = FailedCheck();
  r.gpu = r.reference;
  r.diff = *DiffFrames(r.reference, r.gpu, {});
  r.first_mismatch.reset();
  nlohmann::ordered_json j = CheckToJson(r);
  EXPECT_EQ(j["mismatched"], 0);
  EXPECT_EQ(j["passed"], true);
  EXPECT_TRUE(j["first_mismatch"].is_null());
}

TEST(CheckTextTest, FailureTextNamesThePixelAndBothValues) {
  std::string text = FailureText(FailedCheck());
  EXPECT_NE(text.find("pixel (1, 0) differs"), std::string::npos) << text;
  EXPECT_NE(text.find("reference rgba8 (40, 50, 60, 255)"), std::string::npos) << text;
  EXPECT_NE(text.find("gpu rgba8 (43, 50, 60, 255)"), std::string::npos) << text;
  EXPECT_NE(text.find("(inline):2: mov r0, v0"), std::string::npos) << text;
  EXPECT_NE(SummaryLine(FailedCheck()).find("1 mismatched"), std::string::npos);
}

TEST(ReportTest, HtmlShowsEachCheckWithEscapedText) {
  std::vector<CheckResult> results = {FailedCheck()};
  std::string html = ReportHtml(results);
  ReportImages im = ReportImageNames(results[0], 0);
  EXPECT_EQ(im.reference, "0-some_scene-fixed8-reference.png");
  EXPECT_NE(html.find("src=\"" + im.reference + "\""), std::string::npos);
  EXPECT_NE(html.find("src=\"" + im.gpu + "\""), std::string::npos);
  EXPECT_NE(html.find("src=\"" + im.diff + "\""), std::string::npos);
  EXPECT_NE(html.find("FAILED"), std::string::npos);
  EXPECT_NE(html.find("llvmpipe &lt;test&gt;"), std::string::npos);
  EXPECT_EQ(html.find("llvmpipe <test>"), std::string::npos);
}

TEST(ReportTest, WritesTheImagesAndTheIndex) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("ps1x_compare_report_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::vector<CheckResult> results = {FailedCheck()};
  ASSERT_EQ(test::ErrorOf(WriteReport((dir / "nested").string(), results)), "");
  ReportImages im = ReportImageNames(results[0], 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "nested" / "index.html"));
  Result<scene::Image> ref = scene::ReadImage((dir / "nested" / im.reference).string());
  Result<scene::Image> gpu = scene::ReadImage((dir / "nested" / im.gpu).string());
  Result<scene::Image> diff = scene::ReadImage((dir / "nested" / im.diff).string());
  ASSERT_EQ(test::ErrorOf(ref), "");
  ASSERT_EQ(test::ErrorOf(gpu), "");
  ASSERT_EQ(test::ErrorOf(diff), "");
  EXPECT_EQ(ref->width, 2);
  EXPECT_EQ(ref->rgba8[4], 40);
  EXPECT_EQ(gpu->rgba8[4], 43);
  // Pixel 0 equal: black. Pixel 1 off by 3 (tolerance 0): (255, 255 - 96, 0).
  EXPECT_EQ(diff->rgba8[0], 0);
  EXPECT_EQ(diff->rgba8[4], 255);
  EXPECT_EQ(diff->rgba8[5], 159);
  EXPECT_EQ(diff->rgba8[6], 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ps1x::compare
