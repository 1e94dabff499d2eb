// Unit tests of the validator on hand-built IR: the tricky rules, and valid edge cases that
// must not be rejected.
#include "frontend/validate/validate.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

#include "frontend/validate/codes.h"

namespace ps1x {
namespace {

namespace vc = validate_codes;
using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

ir::DstOperand D(RegFile file, int index, ir::WriteMask mask = ir::kMaskAll) {
  ir::DstOperand d;
  d.reg = {file, static_cast<uint8_t>(index)};
  d.mask = mask;
  return d;
}

ir::SrcOperand S(RegFile file, int index, ir::Swizzle swz = ir::kSwizzleIdentity,
                 SrcMod mod = SrcMod::kNone) {
  ir::SrcOperand s;
  s.reg = {file, static_cast<uint8_t>(index)};
  s.swizzle = swz;
  s.mod = mod;
  return s;
}

constexpr RegFile R = RegFile::kTemp;
constexpr RegFile T = RegFile::kTexture;
constexpr RegFile C = RegFile::kConst;
constexpr RegFile V = RegFile::kInput;

ir::Instruction I(Opcode op, ir::DstOperand dst, std::initializer_list<ir::SrcOperand> srcs = {},
                  bool coissue = false) {
  ir::Instruction ins;
  ins.op = op;
  ins.has_dst = true;
  ins.dst = dst;
  ins.coissue = coissue;
  for (const ir::SrcOperand& s : srcs) ins.src[ins.num_src++] = s;
  return ins;
}

ir::Instruction Plus(ir::Instruction ins) {
  ins.coissue = true;
  return ins;
}

ir::Program P(int minor, std::vector<ir::Instruction> ins, int phase_index = -1) {
  ir::Program p;
  p.version = {1, static_cast<uint8_t>(minor)};
  p.instructions = std::move(ins);
  p.phase_index = phase_index;
  return p;
}

std::vector<uint16_t> Codes(const ir::Program& p, bool strict = false) {
  Diagnostics diags;
  ValidateOptions options;
  options.strict_d9 = strict;
  Validate(p, options, diags);
  std::vector<uint16_t> out;
  for (const Diagnostic& d : diags.list()) out.push_back(d.code);
  return out;
}

const Diagnostic* Find(const Diagnostics& diags, uint16_t code) {
  for (const Diagnostic& d : diags.list())
    if (d.code == code) return &d;
  return nullptr;
}

using Codes_ = std::vector<uint16_t>;

TEST(ValidateTest, AcceptsMinimalShaders) {
  EXPECT_EQ(Codes(P(1, {I(Opcode::kMov, D(R, 0), {S(V, 0)})})), Codes_{});
  EXPECT_EQ(Codes(P(4, {I(Opcode::kTexld, D(R, 0), {S(T, 0)})})), Codes_{});
}

TEST(ValidateTest, RejectsVersionsOutsidePs1x) {
  ir::Program p = P(1, {I(Opcode::kMov, D(R, 0), {S(V, 0)})});
  p.version = {2, 0};
  EXPECT_EQ(Codes(p), Codes_{vc::kUnsupportedVersion});
  p.version = {1, 5};
  EXPECT_EQ(Codes(p), Codes_{vc::kUnsupportedVersion});
}

TEST(ValidateTest, PartialReadIsCheckedPerComponent) {
  // mov r1.a, r0 reads only r0.a (§10), which is written.
  ir::Program p = P(1, {I(Opcode::kMov, D(R, 0, ir::kMaskA), {S(V, 0)}),
                        I(Opcode::kMov, D(R, 1, ir::kMaskA), {S(R, 0)}),
                        I(Opcode::kMov, D(R, 0, ir::kMaskRgb), {S(R, 1, ir::kSwizzleA)})});
  EXPECT_EQ(Codes(p), Codes_{});
  // mov r1.rgb, r0 reads r0.rgb, which is not.
  p.instructions[1].dst.mask = ir::kMaskRgb;
  p.instructions[2].src[0].swizzle = ir::kSwizzleIdentity;
  EXPECT_EQ(Codes(p), Codes_{vc::kReadUnwritten});
}

TEST(ValidateTest, Dp3ReadsRgbAndDp4ReadsAlpha) {
  // r1.rgb written: dp3 is fine, dp4 reads r1.a (§10).
  std::vector<ir::Instruction> ins = {I(Opcode::kMov, D(R, 1, ir::kMaskRgb), {S(C, 0)}),
                                      I(Opcode::kDp3, D(R, 0), {S(R, 1), S(C, 1)})};
  EXPECT_EQ(Codes(P(2, ins)), Codes_{});
  ins[1].op = Opcode::kDp4;
  EXPECT_EQ(Codes(P(2, ins)), Codes_{vc::kReadUnwritten});
}

TEST(ValidateTest, CoissuedHalvesDoNotSeeEachOther) {
  // §5.5: the alpha half reads r0.b before the colour half writes it.
  ir::Program p = P(4, {I(Opcode::kMov, D(R, 0, ir::kMaskRgb), {S(C, 0)}),
                        Plus(I(Opcode::kMov, D(R, 0, ir::kMaskA), {S(R, 0, ir::kSwizzleB)}))});
  EXPECT_EQ(Codes(p), Codes_{vc::kReadUnwritten});
}

TEST(ValidateTest, Ps14ColourHalfMayWriteAnyRgbSubset) {
  ir::Program p = P(4, {I(Opcode::kMov, D(R, 0), {S(C, 0)}),
                        I(Opcode::kMul, D(R, 0, ir::kMaskRg), {S(R, 0), S(C, 1)}),
                        Plus(I(Opcode::kAdd, D(R, 0, ir::kMaskA), {S(R, 0), S(C, 1)}))});
  EXPECT_EQ(Codes(p), Codes_{});
  // ps.1.1 allows only .rgb for the colour half (the mask rule reports it).
  p.version.minor = 1;
  EXPECT_EQ(Codes(p), Codes_{vc::kWriteMaskVersion});
}

TEST(ValidateTest, Texm3x3specMayReadAConstant) {
  ir::Program p = P(1, {I(Opcode::kTex, D(T, 0)), I(Opcode::kTexm3x3pad, D(T, 1), {S(T, 0)}),
                        I(Opcode::kTexm3x3pad, D(T, 2), {S(T, 0)}),
                        I(Opcode::kTexm3x3spec, D(T, 3), {S(T, 0), S(C, 0)}),
                        I(Opcode::kMov, D(R, 0), {S(T, 3)})});
  EXPECT_EQ(Codes(p), Codes_{});
  p.instructions[3].src[1] = S(V, 0);  // the eye vector must be c#
  EXPECT_EQ(Codes(p), Codes_{vc::kTexSrcRegister});
}

TEST(ValidateTest, ReadTooEarlyPointsAtTheLaterWrite) {
  ir::Program p = P(1, {I(Opcode::kMov, D(R, 0), {S(R, 1)}), I(Opcode::kMov, D(R, 1), {S(V, 0)}),
                        I(Opcode::kAdd, D(R, 0), {S(R, 0), S(R, 1)})});
  p.instructions[1].dst.span = {40, 42};
  Diagnostics diags;
  Validate(p, {}, diags);
  const Diagnostic* d = Find(diags, vc::kReadUnwritten);
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->notes.size(), 1u);
  EXPECT_EQ(d->notes[0].span, (Span{40, 42}));
  EXPECT_EQ(diags.error_count(), 1u);
}

TEST(ValidateTest, NeverWrittenHasNoNote) {
  Diagnostics diags;
  Validate(P(1, {I(Opcode::kMov, D(R, 0), {S(R, 1)})}), {}, diags);
  const Diagnostic* d = Find(diags, vc::kReadUnwritten);
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(d->notes.empty());
}

TEST(ValidateTest, AlphaIsLostAtThePhaseMarker) {
  // Phase 1 writes r1 fully; phase 2 may read r1.rgb but not r1.a.
  std::vector<ir::Instruction> ins = {I(Opcode::kTexld, D(R, 1), {S(T, 0)}),
                                      I(Opcode::kMov, D(R, 0, ir::kMaskRgb), {S(R, 1)}),
                                      I(Opcode::kMov, D(R, 0, ir::kMaskA), {S(C, 0)})};
  EXPECT_EQ(Codes(P(4, ins, 1)), Codes_{});
  ins[2].src[0] = S(R, 1);
  EXPECT_EQ(Codes(P(4, ins, 1)), Codes_{vc::kAlphaLostAtPhase});
  EXPECT_EQ(Codes(P(4, ins)), Codes_{});  // without a marker nothing is lost
}

TEST(ValidateTest, R0AlphaMustBeWrittenAfterThePhase) {
  std::vector<ir::Instruction> ins = {I(Opcode::kTexld, D(R, 0), {S(T, 0)}),
                                      I(Opcode::kMov, D(R, 0, ir::kMaskRgb), {S(R, 0)})};
  EXPECT_EQ(Codes(P(4, ins, 1)), Codes_{vc::kOutputNotWritten});
  EXPECT_EQ(Codes(P(4, ins)), Codes_{});  // without a marker nothing is lost
}

TEST(ValidateTest, NegatingASaturatedValue) {
  std::vector<ir::Instruction> ins = {
      I(Opcode::kMov, D(R, 1), {S(V, 0)}),
      I(Opcode::kMov, D(R, 0), {S(R, 1, ir::kSwizzleIdentity, SrcMod::kBx2Neg)})};
  ins[0].saturate = true;
  EXPECT_EQ(Codes(P(1, ins)), Codes_{vc::kNegateSaturated});
  EXPECT_EQ(Codes(P(2, ins)), Codes_{});  // §10: ps.1.0 and 1.1 only
  ins[1].src[0].mod = SrcMod::kBias;      // not a negation
  EXPECT_EQ(Codes(P(1, ins)), Codes_{});
}

TEST(ValidateTest, StrictD9TurnsWarningsIntoErrors) {
  ir::Program p = P(4, {I(Opcode::kMov, D(R, 0), {S(C, 0, ir::kSwizzleIdentity, SrcMod::kNeg)})});
  Diagnostics relaxed, strict;
  Validate(p, {}, relaxed);
  Validate(p, {.strict_d9 = true}, strict);
  EXPECT_FALSE(relaxed.HasErrors());
  EXPECT_EQ(relaxed.warning_count(), 1u);
  EXPECT_TRUE(strict.HasErrors());
  ASSERT_NE(Find(strict, vc::kConstSrcModifier14), nullptr);
  EXPECT_EQ(Find(strict, vc::kConstSrcModifier14)->severity, Severity::kError);
}

TEST(ValidateTest, ReportsEveryErrorOnce) {
  // Three independent mistakes, each reported once; the unknown r7 does not cascade.
  ir::Program p =
      P(1, {I(Opcode::kMov, D(R, 7), {S(V, 0)}), I(Opcode::kMov, D(R, 0, 0x3), {S(V, 0)}),
            I(Opcode::kMov, D(R, 0), {S(V, 0, ir::kSwizzleR)})});
  EXPECT_EQ(Codes(p),
            (Codes_{vc::kRegisterIndex, vc::kWriteMaskVersion, vc::kSelectorRedGreenVersion}));
}

TEST(ValidateTest, UnavailableOpcodeDoesNotCascade) {
  // `tex t0` in ps.1.4 is one error, not also a t# write or an unknown t0 read.
  ir::Program p = P(4, {I(Opcode::kTex, D(T, 0)), I(Opcode::kMov, D(R, 0), {S(C, 0)})});
  EXPECT_EQ(Codes(p), Codes_{vc::kOpcodeVersion});
}

TEST(ValidateTest, Ps10TexBudgetExcludesTex) {
  // 4 tex + 8 arithmetic fit ps.1.0's total of 8 because tex is not counted (§3.2).
  std::vector<ir::Instruction> ins;
  for (int t = 0; t < 4; ++t) ins.push_back(I(Opcode::kTex, D(T, t)));
  ins.push_back(I(Opcode::kMov, D(R, 0), {S(T, 0)}));
  for (int k = 0; k < 7; ++k) ins.push_back(I(Opcode::kAdd, D(R, 0), {S(R, 0), S(C, 0)}));
  EXPECT_EQ(Codes(P(0, ins)), Codes_{});
  // texcoord is counted: 1 + 8 > 8.
  ins[0].op = Opcode::kTexcoord;
  EXPECT_EQ(Codes(P(0, ins)), Codes_{vc::kTotalSlots});
}

TEST(ValidateTest, CoissuedPairTakesOneSlot) {
  std::vector<ir::Instruction> ins;
  for (int k = 0; k < 8; ++k) {
    ins.push_back(I(Opcode::kMov, D(R, 0, ir::kMaskRgb), {S(C, 0)}));
    ins.push_back(Plus(I(Opcode::kMov, D(R, 0, ir::kMaskA), {S(C, 1)})));
  }
  EXPECT_EQ(Codes(P(1, ins)), Codes_{});
  ins.push_back(I(Opcode::kMov, D(R, 1), {S(C, 0)}));
  EXPECT_EQ(Codes(P(1, ins)), Codes_{vc::kArithSlots});
}

TEST(ValidateTest, TexkillOfATemporaryReadsRgb) {
  // §10: a 1.4 texkill of r# reads rgb; r1.a unwritten is fine.
  std::vector<ir::Instruction> ins = {I(Opcode::kTexcrd, D(R, 1, ir::kMaskRgb), {S(T, 0)}),
                                      I(Opcode::kTexkill, D(R, 1)),
                                      I(Opcode::kTexld, D(R, 0), {S(T, 1)})};
  EXPECT_EQ(Codes(P(4, ins)), Codes_{});
}

TEST(ValidateTest, TexcrdRgLosesBlue) {
  // Phase 1 writes r1.rgb; the phase-2 texcrd .rg leaves r1.b undefined (§10).
  std::vector<ir::Instruction> ins = {
      I(Opcode::kTexcrd, D(R, 1, ir::kMaskRgb), {S(T, 0)}),
      I(Opcode::kTexcrd, D(R, 1, ir::kMaskRg), {S(T, 1, ir::kSwizzleXyw, SrcMod::kDw)}),
      I(Opcode::kTexld, D(R, 0), {S(T, 2)}), I(Opcode::kMov, D(R, 0, ir::kMaskRgb), {S(R, 1)})};
  EXPECT_EQ(Codes(P(4, ins, 1)), Codes_{vc::kReadUnwritten});
}

}  // namespace
}  // namespace ps1x
