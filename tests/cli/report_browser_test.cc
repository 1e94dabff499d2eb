// The HTML report opened in headless Chromium: the page must run without script errors or
// missing images, and its per-pixel inspector must show both executions' values and, at the
// first mismatch, the explanation. Skipped when Chromium is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "runtime/compare/report.h"
#include "tests/support/files.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

namespace fs = std::filesystem;

// A 2x1 check whose GPU frame is off by 3 in R at pixel (1, 0), alpha 128 at pixel 0.
CheckResult FailedCheck() {
  CheckResult r;
  r.scene = "scenes/<odd> & \"quoted\" </script>.json";
  r.precision = "fixed8";
  r.device = "llvmpipe (test)";
  r.shader = "(inline)";
  r.width = 2;
  r.height = 1;
  r.reference.width = r.gpu.width = 2;
  r.reference.height = r.gpu.height = 1;
  r.reference.rgba8 = {{{10, 20, 30, 128}}, {{40, 50, 60, 255}}};
  r.reference.color = {{10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 128 / 255.0f},
                       {40 / 255.0f, 50 / 255.0f, 60 / 255.0f, 1}};
  r.reference.discarded = {0, 0};
  r.gpu = r.reference;
  r.gpu.rgba8[1][0] = 43;
  r.diff = *DiffFrames(r.reference, r.gpu, {});
  r.kinds.assign(2, MismatchKind::kArithmetic);
  r.arithmetic = 1;
  FirstMismatch fm;
  fm.pixel = *r.diff.first_mismatch;
  fm.divergence = "the executions first differ at instruction 0";
  fm.reference_trace.push_back({0, 2, "mov r0, v0", "r0", {40 / 255.0f, 0, 0, 1}});
  r.first_mismatch = fm;
  return r;
}

TEST(ReportBrowserTest, RendersWithoutScriptErrorsAndInspectsPixels) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "chromium is not installed";
  const fs::path dir =
      fs::temp_directory_path() / ("ps1x_report_browser_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CheckResult passed = FailedCheck();
  passed.scene = "scenes/passing.json";
  passed.gpu = passed.reference;
  passed.diff = *DiffFrames(passed.reference, passed.gpu, {});
  passed.first_mismatch.reset();
  passed.arithmetic = 0;
  ASSERT_EQ(test::ErrorOf(WriteReport((dir / "report").string(), {FailedCheck(), passed})), "");

  const fs::path profile = dir / "profile";
  std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu "
      "--no-first-run --user-data-dir='" +
      profile.string() + "' --enable-logging=stderr --v=0 --dump-dom 'file://" +
      (dir / "report" / "index.html").string() + "' >'" + (dir / "dom.html").string() + "' 2>'" +
      (dir / "log.txt").string() + "'";
  int status = std::system(cmd.c_str());
  const std::string dom = test::ReadFile(dir / "dom.html");
  const std::string log = test::ReadFile(dir / "log.txt");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;

  // The page ran: the inspector script finished and nothing failed to load or threw.
  EXPECT_NE(dom.find("data-inspector=\"ready\""), std::string::npos) << dom;
  EXPECT_EQ(dom.find("data-script-errors=\""), std::string::npos) << dom;
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
  EXPECT_EQ(log.find("Failed to load resource"), std::string::npos) << log;
  // Summary table first, then the sections.
  size_t summary = dom.find("class=\"summary\""), section = dom.find("<section");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_LT(summary, section);
  // Alpha shown as its own image.
  EXPECT_NE(dom.find("reference alpha"), std::string::npos);
  // The inspector of the failed check starts at its first mismatch, pixel (1, 0).
  EXPECT_NE(dom.find("pixel (1, 0)"), std::string::npos) << dom;
  EXPECT_NE(dom.find("reference rgba8 (40, 50, 60, 255)"), std::string::npos) << dom;
  EXPECT_NE(dom.find("gpu       rgba8 (43, 50, 60, 255)"), std::string::npos) << dom;
  EXPECT_NE(dom.find("MISMATCH, arithmetic"), std::string::npos) << dom;
  EXPECT_NE(dom.find("the executions first differ at instruction 0"), std::string::npos) << dom;
  // The passing check's inspector shows pixel (0, 0) as equal.
  EXPECT_NE(dom.find("reference rgba8 (10, 20, 30, 128)"), std::string::npos) << dom;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ps1x::compare
