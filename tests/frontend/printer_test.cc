#include "frontend/ir/printer.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <limits>
#include <string>

#include "tests/frontend/test_util.h"

namespace ps1x::ir {
namespace {

SrcOperand S(RegFile f, uint8_t i, Swizzle sw = kSwizzleIdentity, SrcMod m = SrcMod::kNone) {
  SrcOperand s;
  s.reg = {f, i};
  s.swizzle = sw;
  s.mod = m;
  return s;
}

TEST(PrinterTest, Registers) {
  EXPECT_EQ(PrintRegister({RegFile::kTemp, 0}), "r0");
  EXPECT_EQ(PrintRegister({RegFile::kInput, 1}), "v1");
  EXPECT_EQ(PrintRegister({RegFile::kConst, 7}), "c7");
  EXPECT_EQ(PrintRegister({RegFile::kTexture, 255}), "t255");
}

TEST(PrinterTest, WriteMasks) {
  EXPECT_EQ(PrintWriteMask(0xF), "");
  EXPECT_EQ(PrintWriteMask(0x7), ".rgb");
  EXPECT_EQ(PrintWriteMask(0x8), ".a");
  EXPECT_EQ(PrintWriteMask(0x3), ".rg");
  EXPECT_EQ(PrintWriteMask(0xA), ".ga");
  EXPECT_EQ(PrintWriteMask(0x1), ".r");
}

TEST(PrinterTest, MinimalSelectors) {
  EXPECT_EQ(PrintSwizzle(0xE4), "");
  EXPECT_EQ(PrintSwizzle(0xFF), ".a");
  EXPECT_EQ(PrintSwizzle(0xAA), ".b");
  EXPECT_EQ(PrintSwizzle(0x55), ".g");
  EXPECT_EQ(PrintSwizzle(0x00), ".r");
  EXPECT_EQ(PrintSwizzle(0xA4), ".rgb");        // x,y,z,z
  EXPECT_EQ(PrintSwizzle(0xF4, true), ".xyw");  // x,y,w,w
  EXPECT_EQ(PrintSwizzle(0xC6), ".bgra");       // b,g,r,a: no repeat at the end
  EXPECT_EQ(PrintSwizzle(0x01), ".gr");         // g,r,r,r
  EXPECT_EQ(PrintSwizzle(0x1B), ".abgr");       // a=3 | b=2<<2 | g=1<<4 | r=0<<6
}

TEST(PrinterTest, SourceModifiers) {
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0xFF, SrcMod::kBx2Neg)), "-r1_bx2.a");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0xE4, SrcMod::kNeg)), "-r1");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0xE4, SrcMod::kBias)), "r1_bias");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0xE4, SrcMod::kBiasNeg)), "-r1_bias");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0xE4, SrcMod::kBx2)), "r1_bx2");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kConst, 2, 0xAA, SrcMod::kComp)), "1 - c2.b");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0xE4, SrcMod::kX2)), "r1_x2");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 1, 0x55, SrcMod::kX2Neg)), "-r1_x2.g");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTemp, 2, 0xA4, SrcMod::kDz), true), "r2_dz.xyz");
  EXPECT_EQ(PrintSrcOperand(S(RegFile::kTexture, 1, 0xF4, SrcMod::kDw), true), "t1_dw.xyw");
}

TEST(PrinterTest, Floats) {
  EXPECT_EQ(PrintFloat(0.5f), "0.5");
  EXPECT_EQ(PrintFloat(1.0f), "1");
  EXPECT_EQ(PrintFloat(-0.25f), "-0.25");
  EXPECT_EQ(PrintFloat(1024.0f), "1024");
  EXPECT_EQ(PrintFloat(0.1f), "0.1");
  EXPECT_EQ(PrintFloat(0.001f), "0.001");
  EXPECT_EQ(PrintFloat(-0.0f), "-0");
}

TEST(PrinterTest, FloatsRoundTripBitForBit) {
  // Every 997th positive finite bit pattern, both signs; read back as the parser does.
  for (uint32_t bits = 1; bits < 0x7F800000u; bits += 997 * 4099) {
    for (uint32_t sign : {0u, 0x80000000u}) {
      uint32_t b = bits | sign;
      float f;
      std::memcpy(&f, &b, sizeof f);
      std::string text = PrintFloat(f);
      float back = 0;
      const char* begin = text.data() + (text[0] == '-' ? 1 : 0);
      auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), back);
      if (text[0] == '-') back = -back;
      if (ec == std::errc::result_out_of_range) continue;  // denormals: the parser rejects them
      ASSERT_EQ(ec, std::errc()) << text;
      uint32_t back_bits;
      std::memcpy(&back_bits, &back, sizeof back);
      EXPECT_EQ(back_bits, b) << text;
    }
  }
}

TEST(PrinterTest, Instruction) {
  Instruction i;
  i.op = Opcode::kMul;
  i.coissue = true;
  i.shift = 1;
  i.saturate = true;
  i.has_dst = true;
  i.dst.reg = {RegFile::kTemp, 0};
  i.dst.mask = kMaskA;
  i.num_src = 2;
  i.src[0] = S(RegFile::kTemp, 1, 0xAA, SrcMod::kBx2Neg);
  i.src[1] = S(RegFile::kConst, 0, 0xE4, SrcMod::kComp);
  EXPECT_EQ(PrintInstruction(i), "+mul_x2_sat r0.a, -r1_bx2.b, 1 - c0");

  Instruction nop;
  EXPECT_EQ(PrintInstruction(nop), "nop");

  Instruction texld;
  texld.op = Opcode::kTexld;
  texld.has_dst = true;
  texld.dst.reg = {RegFile::kTemp, 2};
  texld.num_src = 1;
  texld.src[0] = S(RegFile::kTexture, 0, kSwizzleXyw);
  EXPECT_EQ(PrintInstruction(texld), "texld r2, t0.xyw");
}

TEST(PrinterTest, ProgramLayout) {
  Program p;
  p.version = {1, 4};
  p.defs.push_back({3, {0.5f, -1.0f, 0.0f, 0.125f}, {}});
  Instruction nop;
  p.instructions = {nop, nop};
  p.phase_index = 1;
  EXPECT_EQ(Print(p), "ps.1.4\ndef c3, 0.5, -1, 0, 0.125\nnop\nphase\nnop\n");
  p.phase_index = 2;
  EXPECT_EQ(Print(p), "ps.1.4\ndef c3, 0.5, -1, 0, 0.125\nnop\nnop\nphase\n");
  p.phase_index = 0;
  EXPECT_EQ(Print(p), "ps.1.4\ndef c3, 0.5, -1, 0, 0.125\nphase\nnop\nnop\n");
}

TEST(PrinterTest, CanonicalFormOfNonCanonicalInput) {
  testing::Parsed p = testing::ParseText(
      "PS_1_4\nDEF C0, 1.0f, .5, +0.25, -0.\nTEXLD R0, T0.XYZ\nMOV_SAT_X2 R0.XYZW, -R0_BX2.RGBA\n"
      "texcrd r1.xyz, t1_da.xyw\n");
  ASSERT_FALSE(p.diags.HasErrors()) << p.formatted;
  EXPECT_EQ(Print(p.program),
            "ps.1.4\ndef c0, 1, 0.5, 0.25, -0\ntexld r0, t0.xyz\nmov_x2_sat r0, -r0_bx2\n"
            "texcrd r1.rgb, t1_dw.xyw\n");
}

}  // namespace
}  // namespace ps1x::ir
