// Successful parses: every piece of syntax lands in the right IR field.
#include "frontend/parser.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "frontend/parser_codes.h"
#include "tests/frontend/test_util.h"

namespace ps1x {
namespace {

using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;
using testing::ParseText;
using testing::SpanText;

// Parses "ps.1.4\n" + `line` and returns its single instruction.
ir::Instruction One(const std::string& line, const std::string& version = "ps.1.4") {
  testing::Parsed p = ParseText(version + "\n" + line + "\n");
  EXPECT_FALSE(p.diags.HasErrors()) << p.formatted;
  EXPECT_EQ(p.program.instructions.size(), 1u) << line;
  return p.program.instructions.empty() ? ir::Instruction{} : p.program.instructions[0];
}

ir::SrcOperand Src(const std::string& text) {
  return One("mov r0, " + text).src[0];
}
ir::WriteMask Mask(const std::string& text) {
  return One("mov r0" + text + ", r1").dst.mask;
}
float DefValue(const std::string& text) {
  testing::Parsed p = ParseText("ps.1.1\ndef c0, " + text + ", 0, 0, 0\n");
  EXPECT_FALSE(p.diags.HasErrors()) << p.formatted;
  return p.program.defs.empty() ? -999.0f : p.program.defs[0].value[0];
}

TEST(ParserTest, Versions) {
  struct Case {
    const char* text;
    int minor;
  } cases[] = {{"ps.1.0", 0}, {"ps.1.1", 1}, {"ps.1.2", 2}, {"ps.1.3", 3}, {"ps.1.4", 4},
               {"ps_1_0", 0}, {"ps_1_4", 4}, {"PS.1.3", 3}, {"Ps_1_2", 2}};
  for (const Case& c : cases) {
    testing::Parsed p = ParseText(std::string(c.text) + "\n");
    EXPECT_FALSE(p.diags.HasErrors()) << c.text << "\n" << p.formatted;
    EXPECT_EQ(p.program.version.major, 1);
    EXPECT_EQ(p.program.version.minor, c.minor) << c.text;
    EXPECT_EQ(p.program.version_span.begin, 0u);
    EXPECT_EQ(p.program.version_span.end, 6u);
  }
}

TEST(ParserTest, OperandsFollowTheOpcodeTable) {
  ir::Instruction i = One("mad r0, r1, c0, v0", "ps.1.1");
  EXPECT_EQ(i.op, Opcode::kMad);
  EXPECT_TRUE(i.has_dst);
  EXPECT_EQ(i.num_src, 3);
  EXPECT_EQ(i.dst.reg, (ir::Register{RegFile::kTemp, 0}));
  EXPECT_EQ(i.src[0].reg, (ir::Register{RegFile::kTemp, 1}));
  EXPECT_EQ(i.src[1].reg, (ir::Register{RegFile::kConst, 0}));
  EXPECT_EQ(i.src[2].reg, (ir::Register{RegFile::kInput, 0}));

  ir::Instruction nop = One("nop");
  EXPECT_EQ(nop.op, Opcode::kNop);
  EXPECT_FALSE(nop.has_dst);
  EXPECT_EQ(nop.num_src, 0);

  ir::Instruction kill = One("texkill t2", "ps.1.1");
  EXPECT_EQ(kill.op, Opcode::kTexkill);
  EXPECT_TRUE(kill.has_dst);  // texkill's operand is encoded as a destination
  EXPECT_EQ(kill.dst.reg, (ir::Register{RegFile::kTexture, 2}));

  ir::Instruction spec = One("texm3x3spec t3, t0, c0", "ps.1.1");
  EXPECT_EQ(spec.num_src, 2);
  EXPECT_EQ(spec.src[1].reg.file, RegFile::kConst);
}

TEST(ParserTest, EveryMnemonicOfTheTable) {
  // One line per table row, operands from the row's counts; the parser knows no versions.
  for (size_t op = 0; op < ir::kOpcodeCount; ++op) {
    const ir::OpcodeInfo& info = ir::Info(static_cast<Opcode>(op));
    std::string line(info.mnemonic);
    int operands = (info.has_dst ? 1 : 0) + info.num_src;
    for (int k = 0; k < operands; ++k) line += (k ? ", r" : " r") + std::to_string(k);
    ir::Instruction i = One(line);
    EXPECT_EQ(i.op, info.op) << line;
    EXPECT_EQ(i.num_src, info.num_src) << line;
  }
}

TEST(ParserTest, InstructionModifiersInAnyOrder) {
  struct Case {
    const char* mnemonic;
    int shift;
    bool sat;
  } cases[] = {{"mov", 0, false},        {"mov_x2", 1, false},   {"mov_x4", 2, false},
               {"mov_x8", 3, false},     {"mov_d2", -1, false},  {"mov_d4", -2, false},
               {"mov_d8", -3, false},    {"mov_sat", 0, true},   {"mov_x2_sat", 1, true},
               {"mov_sat_d8", -3, true}, {"MOV_X4_SAT", 2, true}};
  for (const Case& c : cases) {
    ir::Instruction i = One(std::string(c.mnemonic) + " r0, r1");
    EXPECT_EQ(i.shift, c.shift) << c.mnemonic;
    EXPECT_EQ(i.saturate, c.sat) << c.mnemonic;
  }
}

TEST(ParserTest, SourceModifiers) {
  struct Case {
    const char* text;
    SrcMod mod;
  } cases[] = {
      {"r1", SrcMod::kNone},          {"-r1", SrcMod::kNeg},    {"r1_bias", SrcMod::kBias},
      {"-r1_bias", SrcMod::kBiasNeg}, {"r1_bx2", SrcMod::kBx2}, {"-r1_bx2", SrcMod::kBx2Neg},
      {"1 - r1", SrcMod::kComp},      {"1-r1", SrcMod::kComp},  {"r1_x2", SrcMod::kX2},
      {"-r1_x2", SrcMod::kX2Neg},     {"r1_dz", SrcMod::kDz},   {"r1_db", SrcMod::kDz},
      {"t1_dw", SrcMod::kDw},         {"t1_da", SrcMod::kDw},   {"R1_BX2", SrcMod::kBx2},
      {"- r1", SrcMod::kNeg}};
  for (const Case& c : cases) EXPECT_EQ(Src(c.text).mod, c.mod) << c.text;
}

TEST(ParserTest, ModifierBeforeSelector) {
  ir::SrcOperand a = Src("-r0_bx2.a");
  EXPECT_EQ(a.mod, SrcMod::kBx2Neg);
  EXPECT_EQ(a.swizzle, ir::kSwizzleA);
  ir::SrcOperand b = Src("t1_dw.xyw");
  EXPECT_EQ(b.mod, SrcMod::kDw);
  EXPECT_EQ(b.swizzle, ir::kSwizzleXyw);
  ir::SrcOperand c = Src("1 - v0.b");
  EXPECT_EQ(c.mod, SrcMod::kComp);
  EXPECT_EQ(c.swizzle, ir::kSwizzleB);
}

TEST(ParserTest, Selectors) {
  // Swizzle byte: 2 bits per output channel, x in bits 0-1; a short selector repeats its last
  // letter. .bgra = b,g,r,a = 2 | 1<<2 | 0<<4 | 3<<6 = 0xC6; .gr = g,r,r,r = 0x01.
  struct Case {
    const char* sel;
    ir::Swizzle swizzle;
  } cases[] = {{"", 0xE4},      {".r", 0x00},   {".g", 0x55},   {".b", 0xAA},    {".a", 0xFF},
               {".x", 0x00},    {".y", 0x55},   {".z", 0xAA},   {".w", 0xFF},    {".rgb", 0xA4},
               {".xyz", 0xA4},  {".xyw", 0xF4}, {".rga", 0xF4}, {".rgba", 0xE4}, {".xyzw", 0xE4},
               {".bgra", 0xC6}, {".gr", 0x01},  {".A", 0xFF},   {".XYW", 0xF4}};
  for (const Case& c : cases) EXPECT_EQ(Src(std::string("r1") + c.sel).swizzle, c.swizzle) << c.sel;
}

TEST(ParserTest, WriteMasks) {
  struct Case {
    const char* mask;
    ir::WriteMask bits;
  } cases[] = {{"", 0xF},    {".rgba", 0xF}, {".xyzw", 0xF}, {".rgb", 0x7}, {".xyz", 0x7},
               {".a", 0x8},  {".w", 0x8},    {".rg", 0x3},   {".r", 0x1},   {".x", 0x1},
               {".ba", 0xC}, {".yw", 0xA},   {".rba", 0xD},  {".G", 0x2},   {".XZ", 0x5}};
  for (const Case& c : cases) EXPECT_EQ(Mask(c.mask), c.bits) << c.mask;
}

TEST(ParserTest, DefLiteralForms) {
  EXPECT_EQ(DefValue("0."), 0.0f);
  EXPECT_EQ(DefValue(".5"), 0.5f);
  EXPECT_EQ(DefValue("1.0f"), 1.0f);
  EXPECT_EQ(DefValue("1.0F"), 1.0f);
  EXPECT_EQ(DefValue("-0.5"), -0.5f);
  EXPECT_EQ(DefValue("1024"), 1024.0f);
  EXPECT_EQ(DefValue("+1"), 1.0f);
  EXPECT_EQ(DefValue("1e-3"), 0.001f);
  EXPECT_EQ(DefValue("2.5E+2"), 250.0f);
  EXPECT_EQ(DefValue("- 0.25"), -0.25f);
  EXPECT_TRUE(std::signbit(DefValue("-0")));
  EXPECT_EQ(DefValue("1e-40"), 1e-40f);  // a denormal float is kept
  // 0.1 is not exact in binary: the nearest float, as the C library reads it.
  EXPECT_EQ(DefValue("0.1"), 0.1f);
}

TEST(ParserTest, DefFields) {
  testing::Parsed p = ParseText("ps.1.1\ndef c7, 1, -1, 0.5, .25\ndef c0.rgba, 0, 0, 0, 0\n");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  ASSERT_EQ(p.program.defs.size(), 2u);
  EXPECT_EQ(p.program.defs[0].index, 7);
  EXPECT_EQ(p.program.defs[0].value, (std::array<float, 4>{1, -1, 0.5f, 0.25f}));
  EXPECT_EQ(SpanText("ps.1.1\ndef c7, 1, -1, 0.5, .25\n", p.program.defs[0].span),
            "def c7, 1, -1, 0.5, .25");
}

TEST(ParserTest, CoissueAndPhase) {
  testing::Parsed p = ParseText(
      "ps.1.4\ntexld r0, t0\nmov r1.rgb, r0\n+mov r1.a, r0\nphase\ntexld r2, r1\nmov r0, r2\n");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  ASSERT_EQ(p.program.instructions.size(), 5u);
  EXPECT_FALSE(p.program.instructions[1].coissue);
  EXPECT_TRUE(p.program.instructions[2].coissue);
  EXPECT_EQ(p.program.phase_index, 3);
  // "ps.1.4\n" 7 + "texld r0, t0\n" 13 + "mov r1.rgb, r0\n" 15 + "+mov r1.a, r0\n" 14 = 49
  EXPECT_EQ(p.program.phase_span.begin, 49u);
  EXPECT_EQ(p.program.phase_span.end, 54u);
}

TEST(ParserTest, PhaseAsLastStatement) {
  testing::Parsed p = ParseText("ps.1.4\ntexld r0, t0\nphase\n");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  EXPECT_EQ(p.program.phase_index, 1);
}

TEST(ParserTest, Spans) {
  std::string full = "ps.1.4\nmov r0.rgb, r1\n  +mul_x2 r0.a , -r1_bx2.b, 1 - c0 ; comment\n";
  testing::Parsed p = ParseText(full);
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  const ir::Instruction& i = p.program.instructions[1];
  EXPECT_EQ(SpanText(full, i.span), "+mul_x2 r0.a , -r1_bx2.b, 1 - c0");
  EXPECT_EQ(SpanText(full, i.mnemonic_span), "mul_x2");
  EXPECT_EQ(SpanText(full, i.dst.span), "r0.a");
  EXPECT_EQ(SpanText(full, i.src[0].span), "-r1_bx2.b");
  EXPECT_EQ(SpanText(full, i.src[1].span), "1 - c0");
}

TEST(ParserTest, RegisterIndices) {
  EXPECT_EQ(Src("r255").reg.index, 255);
  EXPECT_EQ(Src("c007").reg.index, 7);  // leading zeros are only digits
  EXPECT_EQ(Src("T5").reg, (ir::Register{RegFile::kTexture, 5}));
  EXPECT_EQ(Src("V1").reg, (ir::Register{RegFile::kInput, 1}));
}

TEST(ParserTest, CrLfAndCommentsAndContinuation) {
  testing::Parsed p = ParseText(
      "// header\r\nps.1.1 ; version\r\n/* block\r\n comment */\r\ntex t0\r\nmad r0,\r\n  t0,\r\n"
      "  v0, // inline\r\n  c0\r\n");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  ASSERT_EQ(p.program.instructions.size(), 2u);
  EXPECT_EQ(p.program.instructions[1].src[2].reg, (ir::Register{RegFile::kConst, 0}));
}

TEST(ParserTest, LineBreaksAreBlanks) {
  // A whole shader on one line: statements end where their operand lists do.
  testing::Parsed one = ParseText("ps.1.1 def c0, 1, 0, 0, 1 tex t0 mul r0, t0, c0");
  ASSERT_FALSE(one.diags.HasErrors()) << one.formatted;
  EXPECT_EQ(one.program.version.minor, 1);
  EXPECT_EQ(one.program.defs.size(), 1u);
  ASSERT_EQ(one.program.instructions.size(), 2u);
  EXPECT_EQ(one.program.instructions[0].op, ir::Opcode::kTex);
  EXPECT_EQ(one.program.instructions[1].op, ir::Opcode::kMul);
  // A co-issue '+' at the end of a line belongs to the instruction on the next one.
  const char* text = "ps.1.1\nmul r0.rgb, v0, v1 +\n  mov r0.a, v0\nnop\n";
  testing::Parsed co = ParseText(text);
  ASSERT_FALSE(co.diags.HasErrors()) << co.formatted;
  ASSERT_EQ(co.program.instructions.size(), 3u);
  EXPECT_FALSE(co.program.instructions[0].coissue);
  EXPECT_TRUE(co.program.instructions[1].coissue);
  EXPECT_FALSE(co.program.instructions[2].coissue);
  // The pair's span starts at its '+' (line 2) and its mnemonic stays on line 3.
  SourceFile file("t.psh", text);
  EXPECT_EQ(file.Locate(co.program.instructions[1].span.begin).line, 2u);
  EXPECT_EQ(file.Locate(co.program.instructions[1].mnemonic_span.begin).line, 3u);
  // Operands may be spread over lines, with or without the ',' ending a line.
  testing::Parsed spread = ParseText("ps.1.1\nmad r0, v0\n , v1,\n v0\n");
  ASSERT_FALSE(spread.diags.HasErrors()) << spread.formatted;
  EXPECT_EQ(spread.program.instructions.size(), 1u);
}

TEST(ParserTest, DefWithoutCommaAfterTheRegister) {
  testing::Parsed p = ParseText("ps.1.1\ndef c1  0.5,0,0,1\nmov r0, c1\n");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  ASSERT_EQ(p.diags.warning_count(), 1u);
  EXPECT_EQ(p.diags.list()[0].code, parse_codes::kDefWithoutComma);
  ASSERT_EQ(p.program.defs.size(), 1u);
  EXPECT_EQ(p.program.defs[0].index, 1);
  EXPECT_EQ(p.program.defs[0].value[0], 0.5f);
  EXPECT_EQ(p.program.defs[0].value[3], 1.0f);
}

TEST(ParserTest, NoTrailingNewline) {
  testing::Parsed p = ParseText("ps.1.1\nmov r0, v0");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  EXPECT_EQ(p.program.instructions.size(), 1u);
}

}  // namespace
}  // namespace ps1x
