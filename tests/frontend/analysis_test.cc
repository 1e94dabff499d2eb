// The opcode table's columns (opcodes.def) and the analysis built on them (analysis.h):
// expected values from the reference (§3.2 slot costs, §4.4/§4.5 what each texture
// instruction reads, samples and writes).
#include "frontend/ir/analysis.h"

#include <gtest/gtest.h>

#include <string>

#include "frontend/ir/verify.h"
#include "tests/frontend/test_util.h"

namespace ps1x::ir {
namespace {

Program Parse(const std::string& text) {
  testing::Parsed p = testing::ParseText(text);
  EXPECT_FALSE(p.diags.HasErrors()) << p.formatted;
  EXPECT_TRUE(Verify(p.program).empty()) << text;
  return p.program;
}

TEST(OpcodeTableTest, EveryOpcodeHasItsRowAndTheCountCoversThemAll) {
  for (size_t i = 0; i < kOpcodeCount; ++i) {
    const Opcode op = static_cast<Opcode>(i);
    EXPECT_EQ(Info(op).op, op);
    EXPECT_EQ(LookupMnemonic(Info(op).mnemonic), op);
  }
  EXPECT_EQ(static_cast<size_t>(Opcode::kTexdepth) + 1, kOpcodeCount);
}

TEST(OpcodeTableTest, TexmRoles) {
  EXPECT_EQ(Info(Opcode::kTexm3x2pad).texm, TexmRole::kPad3x2);
  EXPECT_EQ(Info(Opcode::kTexm3x3pad).texm, TexmRole::kPad3x3);
  EXPECT_EQ(Info(Opcode::kTexm3x2tex).texm_pads(), 1);
  EXPECT_EQ(Info(Opcode::kTexm3x2depth).texm_pads(), 1);
  for (Opcode op :
       {Opcode::kTexm3x3tex, Opcode::kTexm3x3, Opcode::kTexm3x3spec, Opcode::kTexm3x3vspec})
    EXPECT_EQ(Info(op).texm_pads(), 2) << Info(op).mnemonic;
  EXPECT_EQ(Info(Opcode::kTexdp3tex).texm, TexmRole::kNone);
  EXPECT_TRUE(Info(Opcode::kTexm3x3pad).is_texm_pad());
  EXPECT_FALSE(Info(Opcode::kTexm3x3pad).is_texm_end());
}

TEST(OpcodeTableTest, FlagsOfTheSpecialInstructions) {
  EXPECT_TRUE(Info(Opcode::kTexkill).discards());
  EXPECT_TRUE(Info(Opcode::kTexdepth).writes_depth());
  EXPECT_TRUE(Info(Opcode::kTexm3x2depth).writes_depth());
  EXPECT_FALSE(Info(Opcode::kTexm3x2tex).writes_depth());
  EXPECT_TRUE(Info(Opcode::kTexbeml).bump_luminance());
  EXPECT_FALSE(Info(Opcode::kTexbem).bump_luminance());
  EXPECT_TRUE(Info(Opcode::kBem).bump_matrix());
  EXPECT_TRUE(Info(Opcode::kTexm3x3spec).const_second_src());
  EXPECT_TRUE(Info(Opcode::kTex).projectable());
  EXPECT_FALSE(Info(Opcode::kTexld).projectable());  // ps.1.4 ignores D3DTTFF_PROJECTED
  // §5.5: dp4, bem, nop and texture instructions never pair; the rest of arithmetic may.
  for (Opcode op : {Opcode::kNop, Opcode::kDp4, Opcode::kBem, Opcode::kTex, Opcode::kTexld})
    EXPECT_TRUE(Info(op).never_paired()) << Info(op).mnemonic;
  for (Opcode op : {Opcode::kMov, Opcode::kDp3, Opcode::kCnd, Opcode::kCmp, Opcode::kLrp})
    EXPECT_FALSE(Info(op).never_paired()) << Info(op).mnemonic;
}

TEST(OpcodeTableTest, FetchDimensions) {
  EXPECT_EQ(Info(Opcode::kTexdp3tex).fetch, FetchUse::k1d);
  EXPECT_EQ(Info(Opcode::kTexreg2ar).fetch, FetchUse::k2d);
  EXPECT_EQ(Info(Opcode::kTexm3x2tex).fetch, FetchUse::k2d);
  EXPECT_EQ(Info(Opcode::kTexreg2rgb).fetch, FetchUse::k3d);
  EXPECT_EQ(Info(Opcode::kTexm3x3vspec).fetch, FetchUse::k3d);
  EXPECT_EQ(Info(Opcode::kTex).fetch, FetchUse::kAny);
  EXPECT_FALSE(Info(Opcode::kTexm3x3).samples_stage());
  EXPECT_FALSE(Info(Opcode::kTexcoord).samples_stage());
}

TEST(OpcodeTableTest, SlotCosts) {
  auto cost = [](Opcode op, int v) {
    SlotCost c = SlotCostOf(op, v);
    return std::to_string(c.texture) + "/" + std::to_string(c.arith) +
           (c.counts_toward_total ? "" : " free");
  };
  EXPECT_EQ(cost(Opcode::kNop, 11), "0/0");
  EXPECT_EQ(cost(Opcode::kMad, 11), "0/1");
  EXPECT_EQ(cost(Opcode::kTex, 10), "1/0 free");
  EXPECT_EQ(cost(Opcode::kTex, 11), "1/0");
  EXPECT_EQ(cost(Opcode::kTexbem, 10), "2/0");
  EXPECT_EQ(cost(Opcode::kTexbem, 11), "1/0");
  EXPECT_EQ(cost(Opcode::kTexbeml, 10), "2/1");
  EXPECT_EQ(cost(Opcode::kTexbeml, 13), "1/1");
  EXPECT_EQ(cost(Opcode::kCmp, 12), "0/2");
  EXPECT_EQ(cost(Opcode::kCmp, 14), "0/1");
  EXPECT_EQ(cost(Opcode::kDp4, 13), "0/2");
  EXPECT_EQ(cost(Opcode::kBem, 14), "0/2");
}

TEST(AnalysisTest, WrittenMasks) {
  Program p =
      Parse("ps.1.1\ntex t0\ntexm3x2pad t1, t0\ntexm3x2tex t2, t0\ntexkill t3\nmov r0.rgb, t2\n");
  EXPECT_EQ(WrittenMask(p.instructions[0]), kMaskAll);
  EXPECT_EQ(WrittenMask(p.instructions[1]), kMaskAll);  // reserved: counts as written
  EXPECT_FALSE(WritesRegister(p.instructions[1]));
  EXPECT_TRUE(WritesRegister(p.instructions[2]));
  EXPECT_EQ(WrittenMask(p.instructions[3]), 0);
  EXPECT_FALSE(WritesRegister(p.instructions[3]));
  EXPECT_EQ(WrittenMask(p.instructions[4]), kMaskRgb);
  EXPECT_FALSE(UsesDstRegister(p.instructions[3], 11));  // texkill t3 tests coordinate set 3
  EXPECT_FALSE(UsesDstRegister(p.instructions[1], 11));
  EXPECT_TRUE(UsesDstRegister(p.instructions[3], 14));
}

TEST(AnalysisTest, SourceReadMasks) {
  Program p = Parse(
      "ps.1.4\ndef c0, 1, 0, 0, 0\ntexld r1, t0\ntexcrd r2.rgb, t1.xyw\n"
      "dp3 r0, r1, c0.a\nmad r0.rg, r1, r2, c0\n");
  const Instruction& dp3 = p.instructions[2];
  EXPECT_EQ(SourceReadMask(dp3, 0), kMaskRgb);
  EXPECT_EQ(SourceReadMask(dp3, 1), kMaskA);  // .a replicated over the three channels
  const Instruction& mad = p.instructions[3];
  EXPECT_EQ(SourceReadMask(mad, 2), kMaskRg);
  const Instruction& texcrd = p.instructions[1];
  EXPECT_EQ(SourceReadMask(texcrd, 0), 0xB);  // x, y, w
}

TEST(AnalysisTest, Ps13StagesAndCoordinateSets) {
  Program p = Parse(
      "ps.1.3\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3vspec t3, t0\n"
      "mov r0, t3\n");
  const Access a = Analyze(p);
  EXPECT_TRUE(a.stages[0].sampled);
  EXPECT_TRUE(a.stages[0].projectable_fetch);
  EXPECT_TRUE(a.stages[0].coords_by_texture_type);
  EXPECT_EQ(a.stages[0].coord_mask, 0);
  EXPECT_FALSE(a.stages[1].sampled);
  // The pads read xyz; vspec reads its own four and the w (eye vector) of the pads' sets.
  EXPECT_EQ(a.stages[1].coord_mask, kMaskAll);
  EXPECT_EQ(a.stages[2].coord_mask, kMaskAll);
  EXPECT_EQ(a.stages[3].coord_mask, kMaskAll);
  EXPECT_TRUE(a.stages[3].sampled);
  EXPECT_FALSE(a.stages[3].projectable_fetch);
  EXPECT_TRUE(a.reads_texcoords);
  EXPECT_FALSE(a.reads_colors);
  EXPECT_FALSE(a.writes_depth);
  // t0 and t3; the pads keep their dot products aside and name no register.
  EXPECT_EQ(a.registers[size_t(RegFile::kTexture)], 0x9);
  EXPECT_EQ(a.registers[size_t(RegFile::kTemp)], 0x1);
}

TEST(AnalysisTest, BumpAndLuminance) {
  Program p = Parse("ps.1.1\ntex t0\ntexbeml t1, t0\nmov r0, t1\n");
  const Access a = Analyze(p);
  EXPECT_TRUE(a.stages[1].bump_matrix);
  EXPECT_TRUE(a.stages[1].bump_luminance);
  EXPECT_TRUE(a.stages[1].projectable_fetch);
  EXPECT_EQ(a.stages[1].coord_mask, 0x3);
  EXPECT_FALSE(a.stages[0].bump_matrix);
}

TEST(AnalysisTest, Ps14CoordinatesComeFromTheSources) {
  Program p = Parse(
      "ps.1.4\ntexld r0, t2\ntexcrd r1.rgb, t3.xyw\ntexkill t4\nmov r0.a, v1.b\n"
      "add r0.rgb, r0, c3\n");
  const Access a = Analyze(p);
  EXPECT_TRUE(a.stages[0].sampled);  // texld samples the stage of its destination
  EXPECT_FALSE(a.stages[2].sampled);
  EXPECT_EQ(a.stages[2].coord_mask, kMaskRgb);
  EXPECT_EQ(a.stages[3].coord_mask, 0xB);
  EXPECT_EQ(a.stages[4].coord_mask, kMaskRgb);
  EXPECT_TRUE(a.discards);
  EXPECT_EQ(a.color_read[1], WriteMask(0x4));  // .b replicated: only b is read
  EXPECT_EQ(a.color_read[0], 0);
  EXPECT_TRUE(a.const_read[3]);
  EXPECT_FALSE(a.const_read[0]);
  EXPECT_TRUE(a.reads_colors);
}

TEST(AnalysisTest, Depth) {
  Program p = Parse("ps.1.4\nmov r5.rg, c0\nphase\ntexdepth r5\nmov r0, c1\n");
  EXPECT_TRUE(Analyze(p).writes_depth);
  EXPECT_FALSE(WritesDepthBefore(p, 1));
  EXPECT_TRUE(WritesDepthBefore(p, 2));
  EXPECT_TRUE(WritesDepth(p));
}

}  // namespace
}  // namespace ps1x::ir
