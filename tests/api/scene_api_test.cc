// The scene, device, image and file functions the command line is built on: LoadScene and
// RunScene/CheckScene on a loaded Scene, the load budgets, WriteFrameImage, ListDevices and
// DeviceSelectionError, calls from several threads on one Device, and <ps1x/ps1x_files.h>.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_files.h"

namespace {

// 4 x 2 pixels of c0 + v0: c0 = (0.5, 0.25, 1, 0), v0 = (0, 0.5, 0, 1) loaded as
// roundEven(x * 255) / 255 in fixed8: (128, 64, 255, 0) + (0, 128, 0, 255) = (128, 192, 255,
// 255); in float the sum is (0.5, 0.75, 1, 1), written as roundEven(x * 255) = (128, 191, 255,
// 255) (0.75 * 255 = 191.25).
const char* const kScene = R"({
  "shader_source": "ps.1.1\nadd r0, c0, v0\n",
  "size": [4, 2],
  "precisions": ["fixed8", "float"],
  "constants": {"c0": [0.5, 0.25, 1.0, 0.0]},
  "inputs": {"v0": [0.0, 0.5, 0.0, 1.0]},
  "expect": [
    {"pixel": [3, 1], "rgba8": [128, 192, 255, 255], "precision": "fixed8"},
    {"pixel": [0, 0], "rgba8": [128, 191, 255, 255], "precision": "float"}
  ]
})";

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("ps1x_scene_api_" + std::to_string(::getpid()) + "_" + name);
}

ps1x::DevicePtr LavapipeOrSkip(std::string* why) {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  ps1x::DeviceResult created = ps1x::CreateDevice();
  *why = created.error;
  return std::move(created.device);
}

TEST(SceneApiTest, LoadsOnceAndRunsEachProfile) {
  ps1x::SceneLoad load = ps1x::LoadSceneText("sum.json", kScene);
  ASSERT_TRUE(load.scene) << load.error;
  EXPECT_EQ(load.info.width, 4);
  EXPECT_EQ(load.info.height, 2);
  EXPECT_EQ(load.info.version_code, 11);
  EXPECT_EQ(load.info.precisions, (std::vector<std::string>{"fixed8", "float"}));
  EXPECT_FALSE(load.info.has_geometry);
  for (const char* precision : {"fixed8", "float"}) {
    ps1x::SceneOptions options;
    options.precision = precision;
    options.repeat = 3;
    ps1x::SceneResult r = ps1x::RunScene(*load.scene, options);
    ASSERT_TRUE(r.ok()) << precision << ": " << r.error;
    EXPECT_EQ(r.passed, 1u) << precision;
    EXPECT_EQ(r.failed, 0u) << precision;
    ASSERT_TRUE(r.timing);
    EXPECT_EQ(r.timing->runs, 3u);
    EXPECT_EQ(r.timing->samples_ms.size(), 3u);
    EXPECT_LE(r.timing->min_ms, r.timing->median_ms);
    EXPECT_TRUE(r.covered.empty());  // the full-screen quad covers every pixel
  }
  ps1x::SceneResult once = ps1x::RunScene(*load.scene);
  EXPECT_FALSE(once.timing);  // repeat 0: rendered once, not timed
  EXPECT_EQ(once.precision, "fixed8");
}

TEST(SceneApiTest, BudgetsAreCheckedBeforeAllocating) {
  ps1x::SceneLoadOptions small;
  small.max_frame_pixels = 7;  // the scene has 8
  ps1x::SceneLoad load = ps1x::LoadSceneText("sum.json", kScene, small);
  EXPECT_FALSE(load.scene);
  EXPECT_EQ(load.status, ps1x::RunStatus::kInvalidInput);
  EXPECT_NE(load.error.find("sum.json"), std::string::npos) << load.error;
  small.max_frame_pixels = 8;
  EXPECT_TRUE(ps1x::LoadSceneText("sum.json", kScene, small).scene);
}

TEST(SceneApiTest, WritesTheFrameWithAlphaApartOrKept) {
  ps1x::SceneResult r = ps1x::RunSceneText("sum.json", kScene);
  ASSERT_TRUE(r.ok()) << r.error;
  const std::filesystem::path png = TempPath("frame.png");
  const std::filesystem::path alpha = TempPath("frame.alpha.png");
  EXPECT_EQ(ps1x::WriteFrameImage(png.string(), r.frame), "");
  EXPECT_TRUE(std::filesystem::exists(png));
  EXPECT_TRUE(std::filesystem::exists(alpha));
  const std::filesystem::path kept = TempPath("kept.png");
  EXPECT_EQ(ps1x::WriteFrameImage(kept.string(), r.frame, ps1x::AlphaImage::kKeep), "");
  EXPECT_TRUE(std::filesystem::exists(kept));
  EXPECT_FALSE(std::filesystem::exists(TempPath("kept.alpha.png")));
  for (const auto& p : {png, alpha, kept}) std::filesystem::remove(p);
  const std::string missing = (TempPath("no_such_folder") / "x.png").string();
  const std::string error = ps1x::WriteFrameImage(missing, r.frame);
  EXPECT_NE(error.find("x.png"), std::string::npos) << error;
  ps1x::Frame wrong = r.frame;
  wrong.rgba8.pop_back();
  EXPECT_NE(ps1x::WriteFrameImage(png.string(), wrong), "");
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(SceneApiTest, DeviceSelections) {
  EXPECT_NE(ps1x::DeviceSelectionError(""), "");
  EXPECT_NE(ps1x::DeviceSelectionError("  "), "");
  EXPECT_NE(ps1x::DeviceSelectionError("1234567890"), "");  // more than nine digits
  EXPECT_EQ(ps1x::DeviceSelectionError("0"), "");
  EXPECT_EQ(ps1x::DeviceSelectionError("llvmpipe"), "");

  std::string why;
  ps1x::DevicePtr device = LavapipeOrSkip(&why);
  if (!device) GTEST_SKIP() << why;
  const ps1x::DeviceList list = ps1x::ListDevices();
  ASSERT_EQ(list.status, ps1x::RunStatus::kOk) << list.error;
  ASSERT_FALSE(list.devices.empty());
  EXPECT_TRUE(list.devices.front().usable);
  EXPECT_EQ(list.devices.front().index, 0u);
  const ps1x::DeviceDescription d = ps1x::DescribeDevice(*device);
  EXPECT_EQ(d.listing.name, d.name);
  EXPECT_EQ(d.summary.rfind(d.name + "; ", 0), 0u) << d.summary;

  // A name selects the device with that name; an unknown one is kNoDevice.
  ps1x::DeviceOptions by_name;
  by_name.selection = list.devices.front().name;
  ps1x::DeviceResult named = ps1x::CreateDevice(by_name);
  ASSERT_TRUE(named.device) << named.error;
  EXPECT_EQ(ps1x::DescribeDevice(*named.device).name, list.devices.front().name);
  ps1x::DeviceOptions unknown;
  unknown.selection = "no device has this name";
  EXPECT_EQ(ps1x::CreateDevice(unknown).status, ps1x::RunStatus::kNoDevice);
  ps1x::DeviceOptions blank;
  blank.selection = " ";
  EXPECT_EQ(ps1x::CreateDevice(blank).status, ps1x::RunStatus::kInvalidInput);
}

TEST(SceneApiTest, ThreadsShareOneDevice) {
  std::string why;
  ps1x::DevicePtr device = LavapipeOrSkip(&why);
  if (!device) GTEST_SKIP() << why;
  ps1x::SceneLoad load = ps1x::LoadSceneText("sum.json", kScene);
  ASSERT_TRUE(load.scene) << load.error;
  std::vector<std::vector<ps1x::CheckResult>> checks(4);
  std::vector<ps1x::SceneResult> runs(4);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      checks[t] = ps1x::CheckScene(*load.scene, {}, device.get());
      ps1x::SceneOptions options;
      options.backend = ps1x::Backend::kVulkan;
      runs[t] = ps1x::RunScene(*load.scene, options, device.get());
    });
  for (std::thread& t : threads) t.join();
  for (size_t t = 0; t < 4; ++t) {
    ASSERT_EQ(checks[t].size(), 2u);
    for (const ps1x::CheckResult& c : checks[t]) {
      EXPECT_TRUE(c.passed()) << c.precision << ": " << c.error;
      EXPECT_EQ(c.pixels, 8u);
      EXPECT_TRUE(c.details);
    }
    EXPECT_TRUE(runs[t].ok()) << runs[t].error;
    EXPECT_EQ(runs[t].frame.Rgba8At(3, 1), (std::array<uint8_t, 4>{128, 192, 255, 255}));
  }
  // The checks' report: five images per check and the index.
  const std::filesystem::path report = TempPath("report");
  std::filesystem::remove_all(report);
  EXPECT_EQ(ps1x::CheckReportFolder(report.string()), "");
  EXPECT_EQ(ps1x::WriteCheckReport(report.string(), checks[0]), "");
  EXPECT_TRUE(std::filesystem::exists(report / "index.html"));
  EXPECT_NE(ps1x::CheckReportFolder(report.string()), "");  // an earlier report, no replace
  ps1x::ReportOptions replace;
  replace.replace = true;
  EXPECT_EQ(ps1x::CheckReportFolder(report.string(), replace), "");
  std::filesystem::remove_all(report);
}

TEST(FilesApiTest, ReadsWithinTheBudgetAndWritesAtomically) {
  const std::filesystem::path dir = TempPath("files");
  std::filesystem::create_directories(dir);
  ps1x::files::ReadResult folder = ps1x::files::ReadInput(dir.string());
  EXPECT_FALSE(folder.ok);
  EXPECT_NE(folder.error, "");
  const std::string file = (dir / "out.txt").string();
  EXPECT_EQ(ps1x::files::WriteOutput(file, "abc"), "");
  ps1x::files::ReadResult read = ps1x::files::ReadInput(file);
  EXPECT_TRUE(read.ok) << read.error;
  EXPECT_EQ(read.text, "abc");
  const std::string error = ps1x::files::WriteOutput((dir / "none" / "x.txt").string(), "abc");
  EXPECT_EQ(error.rfind("cannot write '", 0), 0u) << error;
  EXPECT_EQ(ps1x::files::ShowPath(std::string("a\nb", 3)), "a\\nb");
  std::filesystem::remove_all(dir);
}

}  // namespace
