// `ps1x check` as a program: every scene of testdata/scenes and tests/compare/scenes in one
// run with --json and --report, the exit codes of usage errors, and a failing cross-check
// naming its first mismatching pixel. Skipped when the binary reports no Vulkan device (4).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/compare/corpus_scenes.h"
#include "tests/support/process.h"

namespace {

using ps1x::test::RunResult;

// Runs `ps1x ARGS` in the current folder.
RunResult RunPs1x(const std::string& args) {
  ps1x::test::DefaultToLavapipe();
  return ps1x::test::RunShell(std::filesystem::current_path(),
                              std::string("'") + PS1X_BINARY + "' " + args);
}

TEST(CheckCommandTest, EveryCorpusSceneAgreesInEveryProfile) {
  std::vector<std::string> scenes = ps1x::test::CorpusScenes();
  ASSERT_FALSE(scenes.empty());
  std::filesystem::path report = std::filesystem::temp_directory_path() /
                                 ("ps1x_check_cmd_report_" + std::to_string(::getpid()));
  std::filesystem::remove_all(report);
  std::string args = "check --json --report '" + report.string() + "'";
  for (const std::string& s : scenes) args += " '" + s + "'";
  RunResult r = RunPs1x(args);
  if (r.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  for (const auto& s : j["scenes"]) {
    EXPECT_FALSE(s.contains("error")) << s.dump();
    EXPECT_EQ(s.value("mismatched", -1), 0)
        << s["scene"] << " " << s["precision"] << ": " << s["first_mismatch"].dump(1);
    EXPECT_GT(s.value("pixels", 0), 0);
  }
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_GE(j["checks"].get<size_t>(), scenes.size());
  EXPECT_TRUE(std::filesystem::exists(report / "index.html"));
  // Five images per check: reference and GPU colour and alpha, and the difference.
  size_t pngs = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(report, ec))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 5 * j["checks"].get<size_t>());
  std::filesystem::remove_all(report);
}

TEST(CheckCommandTest, UsageErrors) {
  EXPECT_EQ(RunPs1x("check").exit_code, 2);  // no scene
  EXPECT_EQ(RunPs1x("check --precision bogus '" PS1X_SOURCE_DIR
                    "/tests/compare/scenes/gradient_fixed8.json'")
                .exit_code,
            2);
  EXPECT_EQ(RunPs1x("check '" PS1X_SOURCE_DIR "/tests/compare/no-such-scene.json'").exit_code, 2);
}

TEST(CheckCommandTest, AnInvalidSceneIsInvalidInput) {
  std::filesystem::path bad = std::filesystem::temp_directory_path() /
                              ("ps1x_check_bad_" + std::to_string(::getpid()) + ".json");
  {
    std::FILE* f = std::fopen(bad.string().c_str(), "wb");
    ASSERT_TRUE(f);
    std::fputs("{\"shader_source\": \"ps.1.1\\nmov r0, r5\\n\", \"size\": [2, 2]}", f);
    std::fclose(f);
  }
  RunResult r = RunPs1x("check '" + bad.string() + "'");
  std::filesystem::remove(bad);
  if (r.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  EXPECT_EQ(r.exit_code, 1);
}

// A scene path that is not UTF-8 (file names are bytes) still gives valid JSON: the bad
// byte becomes U+FFFD instead of aborting the program in the JSON writer.
TEST(CheckCommandTest, NonUtf8ScenePathGivesValidJson) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ps1x_check_cmd_utf8_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string name = (dir / "s\xff.json").string();
  std::filesystem::copy_file(
      std::filesystem::path(PS1X_SOURCE_DIR) / "testdata/scenes/1.0_add.json", name);
  RunResult r = RunPs1x("check --json '" + name + "'");
  if (r.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  EXPECT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  ASSERT_FALSE(j["scenes"].empty());
  EXPECT_NE(j["scenes"][0]["scene"].get<std::string>().find("s\xef\xbf\xbd.json"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
