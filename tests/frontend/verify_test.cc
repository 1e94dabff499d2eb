#include "frontend/ir/verify.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/frontend/test_util.h"

namespace ps1x::ir {
namespace {

Program Valid() {
  testing::Parsed p =
      testing::ParseText("ps.1.4\ntexld r0, t0\nphase\nmov r0.rgb, r0\n+mov r0.a, r0\n");
  EXPECT_FALSE(p.diags.HasErrors()) << p.formatted;
  return p.program;
}

// True if some problem mentions `needle`.
bool Mentions(const std::vector<std::string>& problems, const std::string& needle) {
  for (const std::string& s : problems)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

TEST(VerifyTest, ParsedProgramIsWellFormed) {
  EXPECT_TRUE(Verify(Valid()).empty());
}

TEST(VerifyTest, Version) {
  Program p = Valid();
  p.version = {2, 0};
  EXPECT_TRUE(Mentions(Verify(p), "version 2.0"));
  p.version = {1, 5};
  EXPECT_TRUE(Mentions(Verify(p), "version 1.5"));
}

TEST(VerifyTest, OperandCountsFollowTheTable) {
  Program p = Valid();
  p.instructions[1].num_src = 2;
  EXPECT_TRUE(Mentions(Verify(p), "2 sources instead of 1"));
  p = Valid();
  p.instructions[1].has_dst = false;
  EXPECT_TRUE(Mentions(Verify(p), "has no destination"));
  p = Valid();
  Instruction nop;
  nop.has_dst = true;
  p.instructions.push_back(nop);
  EXPECT_TRUE(Mentions(Verify(p), "(nop): has a destination"));
}

TEST(VerifyTest, FieldRanges) {
  Program p = Valid();
  p.instructions[1].shift = 4;
  EXPECT_TRUE(Mentions(Verify(p), "result shift 4"));
  p = Valid();
  p.instructions[1].dst.mask = 0;
  EXPECT_TRUE(Mentions(Verify(p), "write mask 0"));
  p = Valid();
  p.instructions[1].dst.mask = 0x1F;
  EXPECT_TRUE(Mentions(Verify(p), "write mask 31"));
  p = Valid();
  p.instructions[1].src[0].mod = static_cast<SrcMod>(11);
  EXPECT_TRUE(Mentions(Verify(p), "modifier 11"));
  p = Valid();
  p.instructions[1].src[0].reg.file = static_cast<RegFile>(4);
  EXPECT_TRUE(Mentions(Verify(p), "source 0 register file"));
  p = Valid();
  p.instructions[1].dst.reg.file = static_cast<RegFile>(9);
  EXPECT_TRUE(Mentions(Verify(p), "destination register file"));
  p = Valid();
  p.instructions[0].op = static_cast<Opcode>(200);
  EXPECT_TRUE(Mentions(Verify(p), "not in the opcode table"));
}

TEST(VerifyTest, PhaseIndex) {
  Program p = Valid();
  p.phase_index = 5;
  EXPECT_TRUE(Mentions(Verify(p), "phase_index 5"));
  p.phase_index = -2;
  EXPECT_TRUE(Mentions(Verify(p), "phase_index -2"));
  p.phase_index = 3;  // == instructions.size(): a trailing marker
  EXPECT_TRUE(Verify(p).empty());
}

TEST(VerifyTest, Coissue) {
  Program p = Valid();
  p.instructions[0].coissue = true;
  EXPECT_TRUE(Mentions(Verify(p), "first instruction is co-issued"));
  p = Valid();
  p.instructions[1].coissue = true;  // the first instruction after `phase`
  EXPECT_TRUE(Mentions(Verify(p), "before the phase marker"));
}

// The executable level: what the interpreter and the GLSL writer assume (verify.h).
std::vector<std::string> Executable(const std::string& text) {
  testing::Parsed p = testing::ParseText(text);
  EXPECT_FALSE(p.diags.HasErrors()) << p.formatted;
  EXPECT_TRUE(Verify(p.program).empty()) << text;  // structurally sound
  return Verify(p.program, VerifyLevel::kExecutable);
}

TEST(VerifyExecutableTest, AValidatedProgramIsExecutable) {
  EXPECT_TRUE(Verify(Valid(), VerifyLevel::kExecutable).empty());
  EXPECT_TRUE(
      Executable("ps.1.1\ntex t0\ntexm3x2pad t1, t0\ntexm3x2tex t2, t0\nmov r0, t2\n").empty());
}

TEST(VerifyExecutableTest, InstructionsExistInTheirVersion) {
  EXPECT_TRUE(Mentions(Executable("ps.1.1\ntexld r0, t0\n"), "'texld' does not exist in ps.1.1"));
  EXPECT_TRUE(Mentions(Executable("ps.1.4\ntex t0\n"), "'tex' does not exist in ps.1.4"));
}

TEST(VerifyExecutableTest, RegistersExistAndReadOnlyOnesAreNotWritten) {
  EXPECT_TRUE(Mentions(Executable("ps.1.1\nmov r0, r6\n"), "register r6 does not exist"));
  EXPECT_TRUE(Mentions(Executable("ps.1.1\nmov r0, v2\n"), "register v2 does not exist"));
  EXPECT_TRUE(Mentions(Executable("ps.1.1\nmov c0, v0\n"), "register c0 cannot be written"));
  EXPECT_TRUE(Mentions(Executable("ps.1.4\nmov t0, v0\n"), "register t0 cannot be written"));
  EXPECT_TRUE(Mentions(Executable("ps.1.1\ntexkill v0\n"), "register v0 cannot be written"));
  EXPECT_TRUE(Executable("ps.1.4\ntexkill r0\nmov r0, v0\n").empty());
  EXPECT_TRUE(
      Mentions(Executable("ps.1.1\ndef c9, 0, 0, 0, 0\nmov r0, v0\n"), "def writes c9, beyond c7"));
}

TEST(VerifyExecutableTest, Ps14ArithmeticDoesNotReadTextureCoordinates) {
  EXPECT_TRUE(Mentions(Executable("ps.1.4\nmov r0, t0\n"), "arithmetic cannot read t0"));
}

TEST(VerifyExecutableTest, CoissuedPairsAreTwoArithmeticInstructions) {
  const std::string message = "a co-issued instruction must follow one arithmetic instruction";
  EXPECT_TRUE(Mentions(Executable("ps.1.1\ntex t0\n+mov r0.a, t0\n"), message));
  EXPECT_TRUE(Mentions(Executable("ps.1.1\nnop\n+mov r0.a, v0\n"), message));
  EXPECT_TRUE(
      Mentions(Executable("ps.1.1\nmov r0.rgb, v0\n+mov r0.a, v0\n+mov r1.a, v0\n"), message));
  EXPECT_TRUE(Executable("ps.1.1\nmov r0.rgb, v0\n+mov r0.a, v1\n").empty());
}

TEST(VerifyExecutableTest, TexmTerminatorsFollowTheirPads) {
  const std::string message = "must follow its pad instructions";
  EXPECT_TRUE(Mentions(Executable("ps.1.1\ntex t0\ntexm3x2tex t2, t0\n"), message));
  EXPECT_TRUE(
      Mentions(Executable("ps.1.1\ntex t0\ntexm3x3pad t1, t0\ntexm3x3tex t2, t0\n"), message));
  // The pads must be on the registers right below the terminator's.
  EXPECT_TRUE(
      Mentions(Executable("ps.1.1\ntex t0\ntexm3x2pad t1, t0\ntexm3x2tex t3, t0\n"), message));
  // nop executes nothing and may stand between them (the validator accepts it there).
  EXPECT_TRUE(Executable("ps.1.1\ntex t0\ntexm3x2pad t1, t0\nnop\nnop\ntexm3x2tex t2, t0\n"
                         "mov r0, t2\n")
                  .empty());
  EXPECT_TRUE(Executable("ps.1.1\ntex t0\ntexm3x3pad t1, t0\nnop\ntexm3x3pad t2, t0\nnop\n"
                         "texm3x3tex t3, t0\nmov r0, t3\n")
                  .empty());
  EXPECT_TRUE(Mentions(Executable("ps.1.1\ntex t0\nnop\ntexm3x2tex t1, t0\n"), message));
}

TEST(VerifyExecutableTest, ProblemsCarryTheSpanOfWhatIsWrong) {
  const std::string text = "ps.1.1\nmov r0, r7\n";
  testing::Parsed p = testing::ParseText(text);
  std::vector<Problem> problems = VerifyProgram(p.program, VerifyLevel::kExecutable);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(testing::SpanText(text, problems[0].span), "r7");
}

}  // namespace
}  // namespace ps1x::ir
