// `ps1x compile` with token streams, run as a child process: the input forms, --emit
// bytecode|bytecode-hex, --input-format, --skip-validation, and the exit codes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/files.h"
#include "tests/support/process.h"

namespace {

namespace fs = std::filesystem;

using ps1x::test::ReadFile;
using ps1x::test::RunResult;

class BytecodeCliTest : public ::testing::Test {
 protected:
  void Write(const std::string& name, const std::string& text) { dir_.Write(name, text); }
  RunResult Ps1x(const std::string& args, const std::string& stdin_path = "/dev/null") {
    return ps1x::test::RunPs1x(PS1X_EXE, dir_.path(), args, stdin_path);
  }

  ps1x::test::TempDir dir_{"ps1x_bytecode_cli_test"};
};

constexpr char kShader[] = "ps.1.1\ntex t0\nadd r0.rgb, t0, v0\n+mov r0.a, t0\n";
constexpr char kHex[] =
    "0xffff0101,\n0x00000042, 0xb00f0000,\n0x00000002, 0x80070000, 0xb0e40000, 0x90e40000,\n"
    "0x40000001, 0x80080000, 0xb0e40000,\n0x0000ffff\n";
// The same tokens, little-endian.
const std::string kBinary(
    "\x01\x01\xff\xff"
    "\x42\x00\x00\x00\x00\x00\x0f\xb0"
    "\x02\x00\x00\x00\x00\x00\x07\x80\x00\x00\xe4\xb0\x00\x00\xe4\x90"
    "\x01\x00\x00\x40\x00\x00\x08\x80\x00\x00\xe4\xb0"
    "\xff\xff\x00\x00",
    44);

TEST_F(BytecodeCliTest, EmitsBinaryAndHexTokens) {
  Write("s.psh", kShader);
  RunResult r = Ps1x("compile s.psh --emit bytecode -o s.pso");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir_ / "s.pso"), kBinary);
  r = Ps1x("compile s.psh --emit bytecode-hex");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kHex);
}

TEST_F(BytecodeCliTest, ReadsEveryInputFormByContent) {
  Write("s.pso", kBinary);
  Write("s.h", std::string("static const DWORD s[] = {\n") + kHex + "};\n");
  for (const char* name : {"s.pso", "s.h"}) {
    RunResult r = Ps1x(std::string("compile ") + name);
    ASSERT_EQ(r.exit_code, 0) << name << r.err;
    EXPECT_EQ(r.out, kShader) << name;
    EXPECT_EQ(r.err, "") << name;
  }
  // Standard input too.
  RunResult r = Ps1x("compile - --emit bytecode-hex", "s.pso");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kHex);
}

TEST_F(BytecodeCliTest, InputFormatOverridesDetection) {
  Write("s.pso", kBinary);
  RunResult r = Ps1x("compile --input-format text s.pso");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[E1001]"), std::string::npos) << r.err;
  Write("s.txt", kHex);
  r = Ps1x("compile --input-format hex s.txt --emit bytecode -o out.pso");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir_ / "out.pso"), kBinary);
  r = Ps1x("compile --input-format bytecode s.txt");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[E6002]"), std::string::npos) << r.err;  // 131 bytes of text
  r = Ps1x("compile --input-format spirv s.txt");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(BytecodeCliTest, MalformedStreamPointsAtTheToken) {
  // add r0.rgb, t0, v0 with the source v0 replaced by type 4 (RASTOUT).
  std::string bad = kBinary;
  bad[27] = '\xc0';
  Write("bad.pso", bad);
  RunResult r = Ps1x("compile bad.pso");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "bad.pso:+0x000c: error: register type 4 (RASTOUT) is no ps.1.x pixel shader "
            "register; they are r#, v#, c# and t# [E6009]\n"
            " +0x000c | add r0.rgb, t0, 0xc0e40000\n"
            "         |                 ^~~~~~~~~~\n");
}

TEST_F(BytecodeCliTest, OtherShaderKindsAreNamed) {
  Write("vs.pso", std::string("\x01\x01\xfe\xff\xff\xff\x00\x00", 8));
  RunResult r = Ps1x("compile vs.pso");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("vs.1.1 vertex shader"), std::string::npos) << r.err;
  Write("ps2.pso", std::string("\x00\x02\xff\xff\xff\xff\x00\x00", 8));
  r = Ps1x("compile ps2.pso");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is ps.2.0"), std::string::npos) << r.err;
}

TEST_F(BytecodeCliTest, SkipValidation) {
  // r1 is read before it is written: well formed, but not valid.
  Write("bad.psh", "ps.1.1\nmov r0, r1\n");
  RunResult r = Ps1x("compile bad.psh --emit bytecode-hex");
  EXPECT_EQ(r.exit_code, 1);
  r = Ps1x("compile bad.psh --skip-validation --emit bytecode-hex");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0xffff0101,\n0x00000001, 0x800f0000, 0x80e40001,\n0x0000ffff\n");
  Write("bad.h", r.out);
  r = Ps1x("compile bad.h --skip-validation");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ps.1.1\nmov r0, r1\n");
  r = Ps1x("compile bad.h");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.h:+0x0004: error:"), std::string::npos) << r.err;
  // Nothing unvalidated reaches the GLSL writer.
  for (const char* emit : {"glsl", "spirv", "spirv-asm"}) {
    r = Ps1x(std::string("compile bad.h --skip-validation --emit ") + emit);
    EXPECT_EQ(r.exit_code, 2) << emit;
    EXPECT_NE(r.err.find("--skip-validation"), std::string::npos) << r.err;
  }
  r = Ps1x("compile bad.h --skip-validation --reflect r.json");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(BytecodeCliTest, GlslFromTokensEqualsGlslFromText) {
  Write("s.psh", kShader);
  Write("s.pso", kBinary);
  RunResult text = Ps1x("compile s.psh --emit glsl");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  RunResult tokens = Ps1x("compile s.pso --emit glsl");
  ASSERT_EQ(tokens.exit_code, 0) << tokens.err;
  EXPECT_EQ(tokens.out, text.out);
}

}  // namespace
