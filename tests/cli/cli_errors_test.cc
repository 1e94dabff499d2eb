// `ps1x` as a user meets it with hostile files: each subcommand against each class of bad input
// and output. Expected: exit code 2 for usage and for a file that cannot be read or written, 1
// for invalid content (architecture.md), one message starting "ps1x: error:" that names the
// file and the reason, and no partial or temporary file left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;

using ps1x::test::ReadFile;
using ps1x::test::RunResult;

class CliErrorsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ps1x::test::DefaultToLavapipe();
    fs::create_directories(dir_ / "work");
    Write("a.psh", "ps.1.1\nmov r0, v0\n");
    Write("bad.psh", "ps.1.1\nmov r0, q0\n");
    // A 64 x 64 scene whose image is larger than a few blocks (for the file size limit).
    Write("shaders/grad.psh", "ps.1.1\nmov r0, v0\n");
    Write("scene.json",
          R"({"shader": "shaders/grad.psh", "size": [64, 64], "precision": "fixed8",
              "inputs": {"v0": {"top_left": [0, 0, 0, 1], "top_right": [1, 0, 0, 1],
                                "bottom_left": [0, 1, 0, 0.5]}}})");
    Write("badscene.json", R"({"shader": "shaders/grad.psh", "size": [16, 16], "size": [2, 2]})");
    Write("existing.txt", "earlier contents\n");
    for (const char* ext : {"png", "tga", "exr"})
      Write(std::string("existing.") + ext, "earlier contents\n");
    fs::create_directories(dir_ / "folder.png");
    ::mkfifo((dir_ / "fifo").c_str(), 0644);
    fs::create_symlink("loop", dir_ / "loop");
    // A sparse file beyond the input budget of 256 MiB.
    { std::ofstream(dir_ / "huge.psh"); }
    fs::resize_file(dir_ / "huge.psh", (size_t(256) << 20) + 1);
    before_ = Listing();
  }
  void Write(const std::string& name, const std::string& text) { temp_.Write(name, text); }

  // Every path under the folder, so a test can see what a failed command left.
  std::set<std::string> Listing() const {
    std::set<std::string> names;
    List(dir_, &names);
    return names;
  }
  void List(const fs::path& dir, std::set<std::string>* names) const {
    for (const auto& e : fs::directory_iterator(dir)) {
      names->insert(e.path().lexically_relative(dir_).string());
      if (fs::is_directory(fs::symlink_status(e.path()))) List(e.path(), names);
    }
  }

  // Runs `ps1x ARGS` in the folder (stdout and stderr captured unless redirected in `args`),
  // under `ulimit -f BLOCKS` when BLOCKS >= 0 (standard error then goes through a pipe, which
  // the limit does not cover), and never longer than 60 seconds.
  RunResult Ps1x(const std::string& args, int file_blocks = -1) {
    if (file_blocks < 0) return ps1x::test::RunPs1x(PS1X_BINARY, dir_, args);
    // The exit code comes last through the pipe, as "@rc=N".
    RunResult r = ps1x::test::RunShell(
        dir_, "(ulimit -f " + std::to_string(file_blocks) + "; timeout 60 '" PS1X_BINARY "' " +
                  args + " 2>&1 >/dev/null </dev/null; echo \"@rc=$?\") | cat >&2");
    if (size_t at = r.err.rfind("@rc="); at != std::string::npos) {
      r.exit_code = std::atoi(r.err.c_str() + at + 4);
      r.err.resize(at);
    }
    return r;
  }

 public:
  const fs::path& Dir() const { return dir_; }

 protected:
  ps1x::test::TempDir temp_{"ps1x_cli_errors"};
  const fs::path dir_ = temp_.path();
  std::set<std::string> before_;
};

struct Case {
  const char* what;
  const char* args;
  int rc;
  std::vector<const char*> message;  // substrings of the first line of stderr
  int file_blocks = -1;              // ulimit -f for the command (-1: none)
};

// Checks one case: exit code, the message, and that the folder holds exactly what it held
// before (no output, no temporary file; `existing.txt` unchanged).
void Expect(CliErrorsTest& t, const Case& c, const RunResult& r,
            const std::set<std::string>& before, const std::set<std::string>& after,
            const std::string& existing) {
  SCOPED_TRACE(std::string(c.what) + ": ps1x " + c.args);
  EXPECT_EQ(r.exit_code, c.rc) << r.err;
  EXPECT_EQ(r.err.rfind("ps1x: error: ", 0), 0u) << r.err;
  std::string first = r.err.substr(0, r.err.find('\n'));
  for (const char* m : c.message) EXPECT_NE(first.find(m), std::string::npos) << r.err;
  EXPECT_EQ(before, after) << "a failed command left or removed files";
  EXPECT_EQ(existing, "earlier contents\n");
  for (const char* ext : {"png", "tga", "exr"})
    EXPECT_EQ(ReadFile(t.Dir() / (std::string("existing.") + ext)), "earlier contents\n") << ext;
}

#define RUN_TABLE(cases)                                                      \
  for (const Case& c : cases) {                                               \
    RunResult r = Ps1x(c.args, c.file_blocks);                                \
    if (r.exit_code == 4) continue; /* check without a Vulkan device */       \
    Expect(*this, c, r, before_, Listing(), ReadFile(dir_ / "existing.txt")); \
  }

TEST_F(CliErrorsTest, UnreadableInputs) {
  const std::vector<Case> cases = {
      {"missing shader", "compile nope.psh", 2, {"'nope.psh'", "No such file or directory"}},
      {"directory as shader", "compile work", 2, {"'work'", "is a directory"}},
      {"FIFO as shader", "compile fifo", 2, {"'fifo'", "FIFO"}},
      {"device as shader", "compile /dev/zero", 2, {"'/dev/zero'", "device"}},
      {"symlink loop as shader", "compile loop", 2, {"'loop'", "loop of symbolic links"}},
      {"missing scene", "run nope.json", 2, {"'nope.json'", "No such file or directory"}},
      {"directory as scene", "run work", 2, {"'work'", "is a directory"}},
      {"FIFO as scene", "run fifo", 2, {"'fifo'", "FIFO"}},
      {"device as scene", "run /dev/zero", 2, {"'/dev/zero'", "device"}},
      {"symlink loop as scene", "run loop", 2, {"'loop'", "loop of symbolic links"}},
      {"missing scene for check", "check nope.json", 2, {"'nope.json'", "No such file"}},
      {"directory for check", "check work", 2, {"'work'", "is a directory"}},
      {"FIFO for check", "check fifo", 2, {"'fifo'", "FIFO"}},
      {"device for check", "check /dev/zero", 2, {"'/dev/zero'", "device"}},
      {"symlink loop for check", "check loop", 2, {"'loop'", "loop of symbolic links"}},
  };
  RUN_TABLE(cases);
}

TEST_F(CliErrorsTest, OversizedInputs) {
  const std::vector<Case> cases = {
      {"shader over the input budget",
       "compile huge.psh",
       2,
       {"'huge.psh'", "larger than 256 MiB"}},
      {"scene over the input budget", "run huge.psh", 2, {"'huge.psh'", "larger than 256 MiB"}},
      {"scene over the input budget for check", "check huge.psh", 2, {"larger than 256 MiB"}},
  };
  RUN_TABLE(cases);
}

TEST_F(CliErrorsTest, UnwritableOutputs) {
  const std::vector<Case> cases = {
      {"compile into a missing folder",
       "compile a.psh -o no/such/dir/out.txt",
       2,
       {"'no/such/dir/out.txt'", "No such file or directory"}},
      {"compile onto a folder", "compile a.psh -o work", 2, {"'work'", "is a directory"}},
      {"run image into a missing folder",
       "run scene.json -o no/such/out.png",
       2,
       {"'no/such/out.png'", "No such file or directory"}},
      {"run image onto a folder",
       "run scene.json -o folder.png",
       2,
       {"'folder.png'", "is a directory"}},
      {"run image of unknown format",
       "run scene.json -o out.unknownformat",
       2,
       {"'out.unknownformat'"}},
      {"pow emit into a missing folder",
       "pow emit --m 4 --version ps.1.1 --input t0 --n 12 -o no/such/out.psh",
       2,
       {"'no/such/out.psh'", "No such file or directory"}},
      {"check report onto a file",
       "check scene.json --report existing.txt",
       2,
       {"'existing.txt'", "a file of that name exists"}},
  };
  RUN_TABLE(cases);
}

TEST_F(CliErrorsTest, FullDisk) {
  // /dev/full fails every write with ENOSPC, as a full disk does.
  const std::vector<Case> cases = {
      {"compile -o /dev/full",
       "compile a.psh -o /dev/full",
       2,
       {"'/dev/full'", "No space left on device"}},
      {"compile to a full standard output",
       "compile a.psh >/dev/full",
       2,
       {"standard output", "No space left on device"}},
      {"compile --reflect /dev/full",
       "compile a.psh --emit glsl --reflect /dev/full >/dev/null",
       2,
       {"'/dev/full'", "No space left on device"}},
      {"run -o /dev/full.png via a link",
       "run scene.json -o full.png",
       2,
       {"'full.png'", "No space left on device"}},
      {"run --json to a full standard output",
       "run scene.json --json >/dev/full",
       2,
       {"standard output", "No space left on device"}},
      {"run summary to a full standard output",
       "run scene.json >/dev/full",
       2,
       {"standard output", "No space left on device"}},
      {"pow fit to a full standard output",
       "pow fit --n 12 --m 4 >/dev/full",
       2,
       {"standard output", "No space left on device"}},
      {"pow emit -o /dev/full",
       "pow emit --m 4 --version ps.1.1 --input t0 --n 12 -o /dev/full",
       2,
       {"'/dev/full'", "No space left on device"}},
      {"check --json to a full standard output",
       "check scene.json --json >/dev/full",
       2,
       {"standard output", "No space left on device"}},
  };
  fs::create_symlink("/dev/full", dir_ / "full.png");
  before_ = Listing();
  for (const Case& c : cases) {
    RunResult r = Ps1x(c.args, c.file_blocks);
    if (r.exit_code == 4) continue;
    Expect(*this, c, r, before_, Listing(), ReadFile(dir_ / "existing.txt"));
  }
}

TEST_F(CliErrorsTest, FileSizeLimitLeavesTheEarlierFile) {
  // Under `ulimit -f 0` every write to a file fails (EFBIG, as a full disk fails with ENOSPC):
  // the earlier file stays whole and no temporary file is left beside it.
  const std::vector<Case> cases = {
      {"compile over an earlier file",
       "compile a.psh -o existing.txt",
       2,
       {"'existing.txt'", "File too large"},
       0},
      {"compile glsl over an earlier file",
       "compile a.psh --emit glsl -o existing.txt",
       2,
       {"'existing.txt'", "File too large"},
       0},
      {"pow emit over an earlier file",
       "pow emit --m 4 --version ps.1.1 --input t0 --n 12 -o existing.txt",
       2,
       {"'existing.txt'", "File too large"},
       0},
      {"run .png over an earlier file",
       "run scene.json --alpha keep -o existing.png",
       2,
       {"'existing.png'", "File too large"},
       0},
      {"run .tga over an earlier file",
       "run scene.json -o existing.tga",
       2,
       {"'existing.tga'", "File too large"},
       0},
      {"run .exr over an earlier file",
       "run scene.json -o existing.exr",
       2,
       {"'existing.exr'", "File too large"},
       0},
      {"check report", "check scene.json --report report", 2, {"File too large"}, 0},
  };
  RUN_TABLE(cases);
}

TEST_F(CliErrorsTest, InvalidContentIsOne) {
  const std::vector<Case> cases = {
      {"shader with errors", "compile bad.psh", 1, {}},
      {"scene with a duplicate key", "run badscene.json", 1, {}},
      {"scene for check with a duplicate key", "check badscene.json", 1, {}},
  };
  for (const Case& c : cases) {
    RunResult r = Ps1x(c.args);
    if (r.exit_code == 4) continue;
    SCOPED_TRACE(c.what);
    EXPECT_EQ(r.exit_code, c.rc) << r.err;
    EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
    EXPECT_EQ(Listing(), before_);
  }
}

TEST_F(CliErrorsTest, UsageIsTwoWithOneMessageFormat) {
  const std::vector<Case> cases = {
      {"no subcommand", "", 2, {}},
      {"unknown subcommand", "frobnicate", 2, {}},
      {"unknown option", "compile a.psh --frobnicate", 2, {"--frobnicate"}},
      {"missing shader argument", "compile", 2, {"SHADER"}},
      {"bad --emit", "compile a.psh --emit nothing", 2, {"nothing"}},
      {"bad --precision for compile", "compile a.psh --precision bogus", 2, {"bogus"}},
      {"bad --precision for run", "run scene.json --precision bogus", 2, {"bogus"}},
      {"bad --repeat", "run scene.json --repeat 0", 2, {"--repeat"}},
      {"bad --alpha", "run scene.json -o x.png --alpha maybe", 2, {"--alpha"}},
      {"bad --precision for check", "check scene.json --precision bogus", 2, {"bogus"}},
      {"bad --precision for pow optimize",
       "pow optimize --n 12 --m 4 --precision bogus",
       2,
       {"bogus"}},
      {"--m 0 for pow range", "pow range --modifiers x4,x4,x4 --m 0", 2, {"power of two"}},
      {"wrong-length list for pow range",
       "pow range --modifiers x4,x4 --m 4",
       2,
       {"needs 3 multipliers"}},
      {"wrong-length list for pow emit",
       "pow emit --m 4 --version ps.1.1 --input t0 --n 12 --modifiers x4,x4",
       2,
       {"needs 3 multipliers"}},
      {"wrong-length list for pow optimize",
       "pow optimize --n 12 --m 4 --modifiers x4,x4",
       2,
       {"needs 3 multipliers"}},
      {"bad --m for pow emit",
       "pow emit --m 3 --version ps.1.1 --input t0 --n 12",
       2,
       {"power of two"}},
      {"bad --jobs for check", "check scene.json --jobs 0", 2, {"--jobs"}},
  };
  RUN_TABLE(cases);
}

}  // namespace

namespace {

// The files index.html refers to (src="...").
std::set<std::string> Referenced(const std::string& html) {
  std::set<std::string> names;
  for (size_t at = 0; (at = html.find("src=\"", at)) != std::string::npos;) {
    at += 5;
    names.insert(html.substr(at, html.find('"', at) - at));
  }
  return names;
}

// What a report folder holds, apart from index.html.
std::set<std::string> ReportFiles(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "index.html") names.insert(e.path().filename().string());
  return names;
}

TEST_F(CliErrorsTest, AReportFolderHoldsOneWholeReport) {
  RunResult first = Ps1x("check scene.json --report report");
  if (first.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string html = ReadFile(dir_ / "report" / "index.html");
  EXPECT_EQ(ReportFiles(dir_ / "report"), Referenced(html));

  // A second run does not mix its images into the first report...
  RunResult again = Ps1x("check scene.json --report report");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("holds an earlier report; pass --replace"), std::string::npos)
      << again.err;
  EXPECT_EQ(ReadFile(dir_ / "report" / "index.html"), html);

  // ...unless told to replace it, and a folder holding other files is never taken.
  Write("scene2.json", ReadFile(dir_ / "scene.json"));
  RunResult replaced = Ps1x("check scene2.json --report report --replace");
  EXPECT_EQ(replaced.exit_code, 0) << replaced.err;
  const std::string html2 = ReadFile(dir_ / "report" / "index.html");
  EXPECT_NE(html2.find("scene2.json"), std::string::npos);
  EXPECT_EQ(ReportFiles(dir_ / "report"), Referenced(html2));
  RunResult foreign = Ps1x("check scene.json --report shaders --replace");
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_NE(foreign.err.find("holds no ps1x report"), std::string::npos) << foreign.err;

  // Two runs at once into one new folder: one report wins whole, nothing is orphaned and no
  // temporary folder is left.
  std::string cmd = "cd '" + dir_.string() +
                    "' && ('" PS1X_BINARY
                    "' check scene.json --report both >/dev/null 2>&1 & '" PS1X_BINARY
                    "' check scene2.json --report both >/dev/null 2>&1; wait)";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string both = ReadFile(dir_ / "both" / "index.html");
  ASSERT_FALSE(both.empty());
  EXPECT_EQ(ReportFiles(dir_ / "both"), Referenced(both));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".both.tmp"), std::string::npos);
}

}  // namespace
