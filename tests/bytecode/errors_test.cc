// testdata/errors-bytecode/: one malformed token stream per rule of the stream format, each
// NAME.pso (binary) or NAME.pso.hex (a hex token list) with its expected diagnostics in the
// sidecar NAME.expected. PS1X_UPDATE_GOLDENS=1 rewrites the sidecars for review.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <string>

#include "frontend/bytecode/codes.h"
#include "frontend/bytecode/input.h"
#include "frontend/bytecode/reader.h"
#include "tests/bytecode/test_corpus.h"
#include "tests/support/files.h"
#include "tests/support/golden.h"

namespace ps1x {
namespace {

namespace fs = std::filesystem;
namespace bc = ::ps1x::bytecode_codes;

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(BytecodeErrorsTest, EveryMalformedStreamHasItsDiagnostics) {
  std::set<int> codes;
  int count = 0;
  for (const auto& e : fs::directory_iterator(testing::TestdataRoot() / "errors-bytecode")) {
    const std::string name = e.path().filename().string();
    bytecode::InputFormat format;
    std::string stem;
    if (EndsWith(name, ".pso.hex")) {
      format = bytecode::InputFormat::kHex;
      stem = name.substr(0, name.size() - 8);
    } else if (EndsWith(name, ".pso")) {
      format = bytecode::InputFormat::kBytecode;
      stem = name.substr(0, name.size() - 4);
    } else {
      continue;
    }
    bytecode::CompiledInput in = bytecode::CompileInput(name, test::ReadFile(e.path()), format);
    EXPECT_FALSE(in.program) << name;
    const std::string got = in.Format();
    const fs::path expected = e.path().parent_path() / (stem + ".expected");
    EXPECT_TRUE(test::MatchesGolden(expected, got)) << name;
    for (const Diagnostic& d : in.diagnostics.list()) codes.insert(d.code);
    ++count;
  }
  EXPECT_GE(count, 20);
  // Every rule of the stream format has a case (the 64 MiB limit is tested below).
  for (int code : {bc::kShortStream,         bc::kPartialToken,        bc::kMissingEnd,
                   bc::kDataAfterEnd,        bc::kCommentPastEnd,      bc::kUnknownOpcode,
                   bc::kMissingParameterBit, bc::kReservedBits,        bc::kRegisterType,
                   bc::kRegisterNumber,      bc::kOperandsPastEnd,     bc::kNotPixelShader1x,
                   bc::kResultShift,         bc::kSourceModifier,      bc::kEmptyWriteMask,
                   bc::kInvalidDef,          bc::kMisplacedDef,        bc::kDuplicatePhase,
                   bc::kMisplacedCoissue,    bc::kInstructionExpected, bc::kHexSyntax})
    EXPECT_TRUE(codes.count(code)) << "no case for E" << code;
}

TEST(BytecodeErrorsTest, StreamLargerThan64MiB) {
  std::string bytes(size_t(64) << 20, '\0');
  bytes += std::string(4, '\0');
  bytecode::ReadResult r = bytecode::ReadBytes("big.pso", bytes);
  ASSERT_EQ(r.diagnostics.list().size(), 1u);
  EXPECT_EQ(r.diagnostics.list()[0].code, bc::kStreamTooLarge);
  EXPECT_FALSE(r.program);
}

TEST(BytecodeErrorsTest, DiagnosticPointsAtTheOffendingParameter) {
  // add r0, r0, r7 in ps.1.1: r7 exists in no ps.1.x version.
  const std::vector<uint32_t> t = {0xFFFF0101, 0x00000042, 0xB00F0000, 0x00000002,
                                   0x800F0000, 0x80E40000, 0x80E40007, 0x0000FFFF};
  bytecode::ReadResult r = bytecode::Read("s.pso", t);
  EXPECT_EQ(r.diagnostics.Format(*r.listing),
            "s.pso:+0x000c: error: register r7 does not exist in any ps.1.x version, which have "
            "r0 to r5 [E6010]\n"
            " +0x000c | add r0, r0, 0x80e40007\n"
            "         |             ^~~~~~~~~~\n");
}

TEST(BytecodeErrorsTest, ValidatorMessagesPointIntoTheListing) {
  // mov r0, r1 in ps.1.1 with r1 never written: the validator's rule, located by offset.
  const std::vector<uint32_t> t = {0xFFFF0101, 0x00000001, 0x800F0000, 0x80E40001, 0x0000FFFF};
  bytecode::ReadResult r = bytecode::Read("s.pso", t);
  ASSERT_FALSE(r.program);
  const std::string text = r.diagnostics.Format(*r.listing);
  EXPECT_NE(text.find("s.pso:+0x0004: error: "), std::string::npos) << text;
  EXPECT_NE(text.find(" +0x0004 | mov r0, r1\n"), std::string::npos) << text;
}

TEST(BytecodeErrorsTest, CommentsAreSkippedAndKept) {
  const std::vector<uint32_t> t = {0xFFFF0101, 0x0002FFFE, 0x42415443, 0x0000001C, 0x00000001,
                                   0x800F0000, 0x90E40000, 0x0000FFFE, 0x0000FFFF};
  bytecode::ReadResult r = bytecode::Read("s.pso", t);
  ASSERT_TRUE(r.program) << r.diagnostics.Format(*r.listing);
  ASSERT_EQ(r.comments.size(), 2u);
  EXPECT_EQ(r.comments[0].offset, 4u);
  EXPECT_EQ(r.comments[0].payload, (std::vector<uint32_t>{0x42415443, 0x0000001C}));
  EXPECT_EQ(r.comments[1].offset, 28u);
  EXPECT_TRUE(r.comments[1].payload.empty());
  EXPECT_EQ(r.program->instructions.size(), 1u);
}

TEST(BytecodeErrorsTest, InputFormsAreRecognisedByContent) {
  using bytecode::DetectInputFormat;
  using bytecode::InputFormat;
  EXPECT_EQ(DetectInputFormat(std::string("\x01\x01\xff\xff", 4)), InputFormat::kBytecode);
  EXPECT_EQ(DetectInputFormat(std::string("\x04\x01\xff\xff", 4)), InputFormat::kBytecode);
  EXPECT_EQ(DetectInputFormat(std::string("\x01\x01\xfe\xff", 4)), InputFormat::kBytecode);
  EXPECT_EQ(DetectInputFormat(std::string("\x00\x02\xff\xff", 4)), InputFormat::kBytecode);
  EXPECT_EQ(DetectInputFormat("ps.1.1\nmov r0, v0\n"), InputFormat::kText);
  EXPECT_EQ(DetectInputFormat("// x\nps.1.1\n"), InputFormat::kText);
  EXPECT_EQ(DetectInputFormat("  0xffff0101, 0x0000ffff"), InputFormat::kHex);
  EXPECT_EQ(DetectInputFormat("/* ps */ {0xffff0101, 0x0000ffff}"), InputFormat::kHex);
  EXPECT_EQ(DetectInputFormat("static const DWORD ps[] = {\n  0xffff0101, 0x0000ffff };"),
            InputFormat::kHex);
  EXPECT_EQ(DetectInputFormat("ps.1.1 // { 0x1 }\n"), InputFormat::kText);
  EXPECT_EQ(DetectInputFormat(""), InputFormat::kText);
}

TEST(BytecodeErrorsTest, HexListsAsPublished) {
  const std::string c_array =
      "static const DWORD shader[] =\n{\n    0xffff0101,                 /* ps_1_1 */\n"
      "    0x00000001, 0x800f0000, 0x90e40000u, // mov r0, v0\n    0x0000ffff\n};\n";
  bytecode::CompiledInput in = bytecode::CompileInput("a.h", c_array, bytecode::InputFormat::kHex);
  ASSERT_TRUE(in.program) << in.Format();
  EXPECT_EQ(in.program->instructions.size(), 1u);
}

}  // namespace
}  // namespace ps1x
