// `ps1x compile`, run as a child process.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;

using ps1x::test::ReadFile;
using ps1x::test::RunResult;

class CompileCmdTest : public ::testing::Test {
 protected:
  void Write(const std::string& name, const std::string& text) { dir_.Write(name, text); }
  // Runs `ps1x ARGS` in the temporary folder, with `input` on stdin.
  RunResult Ps1x(const std::string& args, const std::string& input = "") {
    Write("stdin.txt", input);
    return ps1x::test::RunPs1x(PS1X_EXE, dir_.path(), args, "stdin.txt");
  }

  ps1x::test::TempDir dir_{"ps1x_compile_cmd_test"};
};

constexpr char kShader[] = "PS.1.1\ntex t0\nMUL_X2 r0, t0, v0_BX2 ; comment\n";
constexpr char kCanonical[] = "ps.1.1\ntex t0\nmul_x2 r0, t0, v0_bx2\n";

TEST_F(CompileCmdTest, PrintsCanonicalIr) {
  Write("a.psh", kShader);
  RunResult r = Ps1x("compile a.psh");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kCanonical);
  EXPECT_EQ(r.err, "");
  RunResult explicit_ir = Ps1x("compile a.psh --emit ir");
  EXPECT_EQ(explicit_ir.exit_code, 0);
  EXPECT_EQ(explicit_ir.out, kCanonical);
}

TEST_F(CompileCmdTest, ReadsStandardInput) {
  RunResult r = Ps1x("compile -", kShader);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kCanonical);
}

TEST_F(CompileCmdTest, WritesOutputFile) {
  Write("a.psh", kShader);
  RunResult r = Ps1x("compile a.psh -o out.txt");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(ReadFile(dir_ / "out.txt"), kCanonical);
}

TEST_F(CompileCmdTest, ErrorsExitOneWithDiagnosticsOnStderr) {
  RunResult r = Ps1x("compile -", "ps.1.1\nfoo r0\nmov r0, r1_abs\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("<stdin>:2:1: error: unknown instruction 'foo' [E1007]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("<stdin>:3:11: error: unknown source modifier"), std::string::npos) << r.err;
}

TEST_F(CompileCmdTest, PreprocessorDefinesAndIncludeFolders) {
  fs::create_directories(dir_ / "inc");
  Write("inc/colours.inc", "#define LIGHT c2\nmov r1, r999\n");
  Write("a.psh",
        "ps.1.1\n#include \"colours.inc\"\n#if MODE == 2\nmov r0, LIGHT\n#else\nmov r0, "
        "v0\n#endif\n");
  // Without -I the include is not found; the message says where it looked.
  RunResult missing = Ps1x("compile a.psh");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("a.psh:2:1: error: cannot include 'colours.inc': not found in"),
            std::string::npos)
      << missing.err;
  // With it, the error in the included file names that file and the #include.
  RunResult r = Ps1x("compile a.psh -I inc -D MODE=2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("inc/colours.inc:2:9: error: register number '999' is out of range"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("a.psh:2:1: note: in the file included from here"), std::string::npos)
      << r.err;
  Write("inc/colours.inc", "#define LIGHT c2\n");
  RunResult ok = Ps1x("compile a.psh -Iinc -DMODE=2");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out, "ps.1.1\nmov r0, c2\n");
  RunResult other = Ps1x("compile a.psh --include-dir inc --define MODE");
  EXPECT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(other.out, "ps.1.1\nmov r0, v0\n");
  RunResult bad = Ps1x("compile a.psh -I inc -D 2X=1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "ps1x: error: invalid -D '2X=1': expected NAME or NAME=VALUE\n");
}

TEST_F(CompileCmdTest, UnreadableShaderIsUsageError) {
  RunResult r = Ps1x("compile missing.psh");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "ps1x: error: cannot read 'missing.psh': No such file or directory\n");
  fs::create_directory(dir_ / "folder");
  RunResult d = Ps1x("compile folder");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_EQ(d.err.rfind("ps1x: error: cannot read 'folder': ", 0), 0u) << d.err;
  // A device that never ends is refused at once, before anything is read.
  RunResult z = Ps1x("compile /dev/zero");
  EXPECT_EQ(z.exit_code, 2);
  EXPECT_EQ(z.err, "ps1x: error: cannot read '/dev/zero': it is a device, not a regular file\n");
}

TEST_F(CompileCmdTest, UnwritableOutputIsUsageError) {
  Write("a.psh", kShader);
  RunResult r = Ps1x("compile a.psh -o no/such/dir/out.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("ps1x: error: cannot write 'no/such/dir/out.txt': ", 0), 0u) << r.err;
}

// --alpha-test and --fog set CompileOptions::alpha_func and fog: the GLSL discards a pixel
// whose alpha code fails `code > ALPHAREF`, reads the fog input, and the reflection names both.
TEST_F(CompileCmdTest, AlphaTestAndFogOptions) {
  Write("a.psh", "ps.1.1\nmov r0, v0\n");
  RunResult plain = Ps1x("compile a.psh --emit glsl");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("discard"), std::string::npos);
  RunResult off = Ps1x("compile a.psh --emit glsl --alpha-test off --fog off");
  EXPECT_EQ(off.out, plain.out);
  RunResult r =
      Ps1x("compile a.psh --emit glsl --alpha-test greater --fog linear --reflect r.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("discard"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ps1x_fog"), std::string::npos) << r.out;
  const std::string reflection = ReadFile(dir_ / "r.json");
  EXPECT_NE(reflection.find("\"alpha_test\""), std::string::npos) << reflection;
  EXPECT_NE(reflection.find("\"fog\""), std::string::npos) << reflection;
  RunResult bad = Ps1x("compile a.psh --emit glsl --alpha-test bigger");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--alpha-test"), std::string::npos) << bad.err;
  EXPECT_EQ(Ps1x("compile a.psh --emit glsl --fog fast").exit_code, 2);
}

TEST_F(CompileCmdTest, BadOptionsAreUsageErrors) {
  Write("a.psh", kShader);
  EXPECT_EQ(Ps1x("compile a.psh --emit hlsl").exit_code, 2);
  EXPECT_EQ(Ps1x("compile").exit_code, 2);
  RunResult p = Ps1x("compile a.psh --precision nonsense");
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_NE(p.err.find("--precision"), std::string::npos) << p.err;
}

}  // namespace
