// The shared test helpers: the golden line diff, golden comparison and update, temporary
// folders and running a command.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/files.h"
#include "tests/support/golden.h"
#include "tests/support/process.h"
#include "tests/support/status.h"

namespace ps1x::test {
namespace {

namespace fs = std::filesystem;

TEST(LineDiffTest, NamesChangedLinesWithTheirNumbers) {
  EXPECT_EQ(LineDiff("a\nb\nc\n", "a\nb\nc\n"), "");
  EXPECT_EQ(LineDiff("a\nb\nc\n", "a\nx\nc\n"), "-2: b\n+2: x\n");
  EXPECT_EQ(LineDiff("a\nc\n", "a\nb\nc\n"), "+2: b\n");
  EXPECT_EQ(LineDiff("a\nb\n", "a\n"), "-2: b\n");
  EXPECT_EQ(LineDiff("a\n", "a"), "(the texts differ only in line endings)\n");
}

TEST(LineDiffTest, StopsAfterTheLineLimit) {
  EXPECT_EQ(LineDiff("1\n2\n3\n", "", 2), "-1: 1\n-2: 2\n... 1 more lines\n");
}

TEST(GoldenTest, ComparesAndPrintsTheDiff) {
  if (UpdateGoldens()) GTEST_SKIP() << "PS1X_UPDATE_GOLDENS=1 rewrites instead of comparing";
  TempDir dir("ps1x_support_test");
  dir.Write("g.txt", "one\ntwo\n");
  EXPECT_TRUE(MatchesGolden(dir / "g.txt", "one\ntwo\n"));
  const ::testing::AssertionResult r = MatchesGolden(dir / "g.txt", "one\nthree\n");
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("-2: two\n+2: three\n"), std::string::npos)
      << r.message();
  EXPECT_FALSE(MatchesGolden(dir / "missing.txt", "text\n"));
}

TEST(GoldenTest, UpdateFlagIsPs1xUpdateGoldensEqualToOne) {
  const char* saved = std::getenv("PS1X_UPDATE_GOLDENS");
  const std::string before = saved ? saved : "";
  ::setenv("PS1X_UPDATE_GOLDENS", "1", 1);
  EXPECT_TRUE(UpdateGoldens());
  {
    TempDir dir("ps1x_support_test");
    EXPECT_TRUE(MatchesGolden(dir / "new.txt", "written\n"));
    EXPECT_EQ(ReadFile(dir / "new.txt"), "written\n");
  }
  ::setenv("PS1X_UPDATE_GOLDENS", "0", 1);
  EXPECT_FALSE(UpdateGoldens());
  if (saved)
    ::setenv("PS1X_UPDATE_GOLDENS", before.c_str(), 1);
  else
    ::unsetenv("PS1X_UPDATE_GOLDENS");
}

TEST(TempDirTest, IsEmptyAndGoesAway) {
  fs::path path;
  {
    TempDir dir("ps1x_support_test");
    path = dir.path();
    EXPECT_TRUE(fs::is_directory(path));
    EXPECT_TRUE(fs::is_empty(path));
    dir.Write("a/b.txt", "x");
    EXPECT_EQ(ReadFile(dir / "a/b.txt"), "x");
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(RunShellTest, CapturesOutputErrorAndExitCodeOutsideTheFolder) {
  TempDir dir("ps1x_support_test");
  dir.Write("in.txt", "input\n");
  RunResult r = RunShell(dir.path(), "cat; echo out; echo err >&2; exit 3", "in.txt");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "input\nout\n");
  EXPECT_EQ(r.err, "err\n");
  // Only the file written before the command is in the folder.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(ErrorOfTest, IsEmptyForASuccessAndTheMessageOtherwise) {
  EXPECT_EQ(ErrorOf(Status{}), "");
  EXPECT_EQ(ErrorOf(Status(Error{ErrorKind::kIo, "cannot read 'x'"})), "cannot read 'x'");
  EXPECT_EQ(ErrorOf(Result<int>(3)), "");
  EXPECT_EQ(ErrorOf(Result<int>(Error{ErrorKind::kLimit, "too many"})), "too many");
}

}  // namespace
}  // namespace ps1x::test
