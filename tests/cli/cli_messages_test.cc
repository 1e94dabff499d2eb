// The small truths of ps1x's messages, run as a program: a UTF-8 byte order mark, the operand
// count of a runaway list, "did you mean", duplicate scene keys, `size` beside `solid`, NUL
// bytes and symbolic link loops in paths, decoder messages, and the shape of the output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "frontend/suggest.h"
#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;

using ps1x::test::ReadFile;
using ps1x::test::RunResult;

class CliMessagesTest : public ::testing::Test {
 protected:
  void Write(const std::string& name, const std::string& text) { dir_.Write(name, text); }
  RunResult Ps1x(const std::string& args) {
    return ps1x::test::RunPs1x(PS1X_BINARY, dir_.path(), args);
  }

  ps1x::test::TempDir dir_{"ps1x_cli_messages"};
};

TEST_F(CliMessagesTest, AcceptsAByteOrderMarkAtTheStart) {
  Write("a.psh", "\xEF\xBB\xBFps.1.1\nmov r0, v0\n");
  RunResult r = Ps1x("compile a.psh");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ps.1.1\nmov r0, v0\n");
}

TEST_F(CliMessagesTest, CountsEveryOperandGiven) {
  Write("a.psh", "ps.1.1\nmov r0, v0, v0, v0, v0, v0, v0, v0\n");
  RunResult r = Ps1x("compile a.psh");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'mov' takes 2 operands, but 8 were given"), std::string::npos) << r.err;
}

TEST_F(CliMessagesTest, SuggestsTheNearestMnemonicAndRegister) {
  Write("a.psh", "ps.1.1\nmvo r0, v0\n");
  RunResult r = Ps1x("compile a.psh");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown instruction 'mvo'; did you mean 'mov'?"), std::string::npos)
      << r.err;
  Write("b.psh", "ps.1.1\nmov r0, vo\n");
  r = Ps1x("compile b.psh");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown register 'vo'; did you mean 'v0'?"), std::string::npos) << r.err;
}

TEST(SuggestTest, SuggestsOnlyAClearlyNearestName) {
  EXPECT_EQ(ps1x::NearestMnemonic("mvo"), "mov");  // a swap of neighbours
  EXPECT_EQ(ps1x::NearestMnemonic("texkil"), "texkill");
  EXPECT_EQ(ps1x::NearestMnemonic("lrpp"), "lrp");
  EXPECT_EQ(ps1x::NearestMnemonic("mov"), std::nullopt);    // already valid
  EXPECT_EQ(ps1x::NearestMnemonic("xyzzy"), std::nullopt);  // nothing near
  EXPECT_EQ(ps1x::NearestRegister("ro"), "r0");             // 'o' for 0, though r1..r5 are as near
  EXPECT_EQ(ps1x::NearestRegister("vl"), "v1");
  EXPECT_EQ(ps1x::NearestRegister("rr0"), "r0");
  EXPECT_EQ(ps1x::NearestRegister("x1"), std::nullopt);  // r1, t1, c1, v1
  EXPECT_EQ(ps1x::NearestRegister("q0"), std::nullopt);  // r0, t0, c0 and v0 equally near
  EXPECT_EQ(ps1x::DidYouMean(std::string("mov")), "; did you mean 'mov'?");
  EXPECT_EQ(ps1x::DidYouMean(std::nullopt), "");
}

constexpr char kShader[] = "ps.1.1\ntex t0\nmov r0, t0\n";

TEST_F(CliMessagesTest, RefusesADuplicateSceneKey) {
  Write("a.psh", kShader);
  Write("s.json", "{\"shader\": \"a.psh\",\n \"size\": [2, 2],\n \"size\": [4, 4]}\n");
  RunResult r = Ps1x("run s.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("s.json:3:2: error: duplicate key 'size'"), std::string::npos) << r.err;
}

TEST_F(CliMessagesTest, WarnsAboutSizeBesideSolid) {
  Write("a.psh", kShader);
  Write("s.json", R"({"shader": "a.psh", "size": [2, 2],
    "inputs": {"t0": {"top_left": [0, 0], "top_right": [1, 0], "bottom_left": [0, 1]}},
    "textures": {"0": {"type": "2d", "solid": [1, 0, 0], "size": [8, 8]}}})");
  RunResult r = Ps1x("run s.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: textures.0.size: a solid texture is one texel"), std::string::npos)
      << r.err;
}

TEST_F(CliMessagesTest, ShowsANulInAPathWithoutCuttingTheMessage) {
  Write("s.json", R"({"shader": "a\u0000b.psh", "size": [2, 2]})");
  RunResult r = Ps1x("run s.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot read 'a\\0b.psh': the path contains a NUL byte"), std::string::npos)
      << r.err;
}

TEST_F(CliMessagesTest, NamesASymbolicLinkLoop) {
  fs::create_symlink("loop.psh", dir_ / "loop.psh");
  RunResult r = Ps1x("compile loop.psh");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "ps1x: error: cannot read 'loop.psh': a loop of symbolic links (too many levels of "
            "symbolic links)\n");
}

TEST_F(CliMessagesTest, KeepsTheDecoderQuietAndTheReasonOnOneLine) {
  // A PNG whose image data stops early: libpng reports it on standard error by itself.
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00,
      0x00, 0xfd, 0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x0a, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x44, 0x0c, 0x10, 0x2f, 0x31, 0x46, 0x1c, 0x00,
      0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  std::ofstream(dir_ / "short.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(png), sizeof png);
  Write("a.psh", kShader);
  Write("s.json", R"({"shader": "a.psh", "size": [2, 2],
    "inputs": {"t0": {"top_left": [0, 0], "top_right": [1, 0], "bottom_left": [0, 1]}},
    "textures": {"0": {"type": "2d", "image": "short.png"}}})");
  RunResult r = Ps1x("run s.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.find("libpng"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot decode image 'short.png'"), std::string::npos) << r.err;
  // One line for the message, then the source line and the caret line.
  size_t first = r.err.find('\n');
  EXPECT_EQ(r.err.substr(0, first).find("[E4020]") != std::string::npos, true) << r.err;
}

TEST_F(CliMessagesTest, EveryDiagnosticEndsItsCaretLine) {
  Write("a.psh", "ps.1.1\nmov r0, q0\nfoo r0, v0\nmov r0, v9");  // no final newline
  RunResult r = Ps1x("compile a.psh");
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.back(), '\n');
  // Each diagnostic starts a line of its own.
  size_t starts = 0;
  for (size_t at = 0; (at = r.err.find("a.psh:", at)) != std::string::npos; ++at) {
    EXPECT_TRUE(at == 0 || r.err[at - 1] == '\n') << r.err;
    ++starts;
  }
  EXPECT_GE(starts, 2u) << r.err;
}

TEST_F(CliMessagesTest, RepeatOutputEndsWithANewline) {
  Write("a.psh", "ps.1.1\nmov r0, v0\n");
  Write("s.json", R"({"shader": "a.psh", "size": [2, 2], "precisions": ["fixed8", "float"],
    "inputs": {"v0": [1, 0, 0, 1]}})");
  for (const char* args : {"run s.json --repeat 3", "run s.json --repeat 3 --json"}) {
    RunResult r = Ps1x(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.back(), '\n') << args;
  }
}

TEST_F(CliMessagesTest, CheckOutputDoesNotDependOnTheNumberOfJobs) {
  if (!std::getenv("VK_DRIVER_FILES") && !std::getenv("VK_ICD_FILENAMES"))
    setenv("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
  std::string scenes;
  int n = 0;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(PS1X_SOURCE_DIR) / "testdata/scenes"))
    if (e.path().extension() == ".json") names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    if (n++ == 8) break;
    scenes += " '" + name + "'";
  }
  RunResult one = Ps1x("check --jobs 1 --json" + scenes);
  if (one.exit_code == 4) GTEST_SKIP() << "no Vulkan device";
  RunResult many = Ps1x("check --jobs 6 --json" + scenes);
  EXPECT_EQ(one.exit_code, many.exit_code);
  EXPECT_EQ(one.out, many.out);
  EXPECT_EQ(one.err, many.err);
  RunResult lines1 = Ps1x("check --jobs 1" + scenes);
  RunResult lines6 = Ps1x("check --jobs 6" + scenes);
  EXPECT_EQ(lines1.out, lines6.out);
  EXPECT_FALSE(lines1.out.empty());
}

}  // namespace
