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

}  // namespace
}  // namespace ps1x::ir
