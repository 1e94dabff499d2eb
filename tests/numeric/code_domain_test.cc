// Arithmetic on integer codes (frontend/semantics/code_domain.h): for the instruction forms the
// analysis lets run on codes, the evaluation the GLSL writer emits (backend/glsl ArithCodes:
// whole numbers, one multiply by the float nearest to 1/S, round half to even, the clamps as
// bounds of codes) gives the register value that semantics.h's float operations give. Checked
// over every pair of codes for the two-source forms and on random triples for the others;
// and the forms it refuses, derived by hand from the error bound.
#include "frontend/semantics/code_domain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "frontend/semantics/semantics.h"

namespace ps1x::sem {
namespace {

using ir::Opcode;
using ir::SrcMod;

NumericModel Model(const std::string& spec, int version) {
  Result<NumericModel> m = ResolveNumericModel(spec, version);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? *m : NumericModel{};
}

ir::Instruction Inst(Opcode op, std::vector<SrcMod> mods, int shift = 0, bool sat = false) {
  ir::Instruction i;
  i.op = op;
  i.has_dst = true;
  i.dst.reg = {ir::RegFile::kTemp, 0};
  i.shift = int8_t(shift);
  i.saturate = sat;
  i.num_src = uint8_t(mods.size());
  for (size_t s = 0; s < mods.size(); ++s) {
    i.src[s].reg = {ir::RegFile::kTemp, uint8_t(s + 1)};
    i.src[s].mod = mods[s];
  }
  return i;
}

// Every source component a grid value of [lo, hi].
bool Accepts(const ir::Instruction& inst, const NumericModel& m, float lo, float hi) {
  ValueFacts raw[3][4];
  for (auto& s : raw)
    for (auto& c : s) c = ValueFacts::Within(lo, hi, true);
  return RunsOnCodes(inst, raw, m);
}

// semantics.h: the register value after `inst` (one channel; dp3/dp4 read a[0..3], b[0..3]).
float OnValues(const ir::Instruction& inst, const float (&k)[3][4], const NumericModel& m) {
  const QuantizeStep step = QuantizeStepOf(m.scale);
  float x[3][4];
  for (int s = 0; s < inst.num_src; ++s)
    for (int c = 0; c < 4; ++c) x[s][c] = ApplySrcMod(Dequantize(k[s][c], step), inst.src[s].mod);
  float r = 0;
  switch (inst.op) {
    case Opcode::kMov:
      r = x[0][0];
      break;
    case Opcode::kAdd:
      r = x[0][0] + x[1][0];
      break;
    case Opcode::kSub:
      r = x[0][0] - x[1][0];
      break;
    case Opcode::kMul:
      r = x[0][0] * x[1][0];
      break;
    case Opcode::kMad:
      r = Mad(x[0][0], x[1][0], x[2][0]);
      break;
    case Opcode::kLrp:
      r = Lrp(x[0][0], x[1][0], x[2][0]);
      break;
    case Opcode::kCnd:
      r = Cnd(x[0][0], x[1][0], x[2][0]);
      break;
    case Opcode::kCmp:
      r = Cmp(x[0][0], x[1][0], x[2][0]);
      break;
    case Opcode::kDp3:
      r = Dp3(x[0], x[1]);
      break;
    case Opcode::kDp4:
      r = Dp4(x[0], x[1]);
      break;
    default:
      ADD_FAILURE() << "unexpected opcode";
  }
  return Store(ApplyShiftSat(r, inst.shift, inst.saturate), m);
}

float CodeMod(float k, SrcMod mod, float s) {
  switch (mod) {
    case SrcMod::kNeg:
      return -k;
    case SrcMod::kBx2:
      return (2.0f * k) - s;
    case SrcMod::kBx2Neg:
      return -((2.0f * k) - s);
    case SrcMod::kComp:
      return s - k;
    case SrcMod::kX2:
      return 2.0f * k;
    case SrcMod::kX2Neg:
      return -(2.0f * k);
    default:
      return k;
  }
}

// The evaluation on codes, operation for operation as backend/glsl/instructions.cc emits it.
float OnCodes(const ir::Instruction& inst, const float (&k)[3][4], const NumericModel& m) {
  const float s = m.scale, inv = float(1.0 / double(m.scale));
  float a[3][4];
  for (int i = 0; i < inst.num_src; ++i)
    for (int c = 0; c < 4; ++c) a[i][c] = CodeMod(k[i][c], inst.src[i].mod, s);
  float r = 0;
  switch (inst.op) {
    case Opcode::kMov:
      r = a[0][0];
      break;
    case Opcode::kAdd:
      r = a[0][0] + a[1][0];
      break;
    case Opcode::kSub:
      r = a[0][0] - a[1][0];
      break;
    case Opcode::kMul:
      r = (a[0][0] * a[1][0]) * inv;
      break;
    case Opcode::kMad:
      r = ((a[0][0] * a[1][0]) + (a[2][0] * s)) * inv;
      break;
    case Opcode::kLrp:
      r = ((a[0][0] * a[1][0]) + ((s - a[0][0]) * a[2][0])) * inv;
      break;
    case Opcode::kCnd:
      r = a[0][0] > s / 2 ? a[1][0] : a[2][0];
      break;
    case Opcode::kCmp:
      r = a[0][0] > -0.5f ? a[1][0] : a[2][0];
      break;
    case Opcode::kDp3:
      r = Dp3(a[0], a[1]) * inv;
      break;
    case Opcode::kDp4:
      r = Dp4(a[0], a[1]) * inv;
      break;
    default:
      ADD_FAILURE() << "unexpected opcode";
  }
  if (inst.shift != 0) r = r * ShiftFactor(inst.shift);
  if (!CodeResultIsWhole(inst.op)) r = RoundEven(r);
  if (inst.saturate) r = Min(Max(r, 0.0f), s);
  r = Min(Max(r, m.range_min * s), m.range_max * s);
  return Dequantize(r, QuantizeStepOf(m.scale));
}

std::string Describe(const ir::Instruction& inst, const float (&k)[3][4]) {
  std::string d = "op " + std::to_string(int(inst.op)) + " shift " + std::to_string(inst.shift) +
                  (inst.saturate ? " sat" : "") + " mods";
  for (int s = 0; s < inst.num_src; ++s) d += " " + std::to_string(int(inst.src[s].mod));
  d += " codes";
  for (int s = 0; s < inst.num_src; ++s)
    for (int c = 0; c < 4; ++c) d += " " + std::to_string(int(k[s][c]));
  return d;
}

const SrcMod kCodeMods[] = {SrcMod::kNone, SrcMod::kNeg, SrcMod::kBx2,  SrcMod::kBx2Neg,
                            SrcMod::kComp, SrcMod::kX2,  SrcMod::kX2Neg};

TEST(CodeDomainTest, OnlyOddWholeScalesWithAClampedQuantizedRangeQualify) {
  EXPECT_TRUE(HasCodeDomain(Model("fixed8", 11)));
  EXPECT_TRUE(HasCodeDomain(Model("fixed8", 14)));    // range 8: codes up to 2040
  EXPECT_FALSE(HasCodeDomain(Model("fixed12", 14)));  // 4096 is even: halves are ties
  EXPECT_FALSE(HasCodeDomain(Model("float", 11)));
  EXPECT_FALSE(HasCodeDomain(Model("clamp", 11)));
  EXPECT_FALSE(HasCodeDomain(Model("range=1,step=1/255,round=up", 11)));
  // (R S + 1) 2^-22 < 1 / (2S) fails for S = 2047, R = 1: 2048 * 2047 * 2 > 2^22.
  EXPECT_FALSE(HasCodeDomain(Model("range=1,step=1/2047", 11)));
}

// Hand-derived from the bound of code_domain.h (u = 2^-24, S = 255, limit 1/(2S) ~ 1.96e-3 for
// products and 1/2 for whole results).
TEST(CodeDomainTest, TheBoundRefusesWhatCouldDecideATieDifferently) {
  const NumericModel m = Model("fixed8", 11);
  // Whole results and products of [-1, 1] grid values: tiny errors.
  EXPECT_TRUE(Accepts(Inst(Opcode::kAdd, {SrcMod::kNone, SrcMod::kBx2}, 1), m, -1, 1));
  EXPECT_TRUE(Accepts(Inst(Opcode::kMul, {SrcMod::kNone, SrcMod::kNone}, 3), m, -1, 1));
  EXPECT_TRUE(Accepts(Inst(Opcode::kLrp, {SrcMod::kNone, SrcMod::kNone, SrcMod::kNone}), m, 0, 1));
  // Halves of codes have ties: _bias and the division shifts stay on values.
  EXPECT_FALSE(Accepts(Inst(Opcode::kMul, {SrcMod::kBias, SrcMod::kNone}), m, -1, 1));
  EXPECT_FALSE(Accepts(Inst(Opcode::kAdd, {SrcMod::kNone, SrcMod::kNone}, -1), m, -1, 1));
  EXPECT_FALSE(Accepts(Inst(Opcode::kBem, {SrcMod::kNone, SrcMod::kNone}), m, -1, 1));
  // dp3 of _bx2 sources of [-1, 1] (each term magnitude 3, error 5u): products 9 with error
  // 39u, the sum 27 with error 162u, i.e. 162 * 255 u ~ 2.5e-3 codes: refused. With one source
  // of [0, 1] (_bx2 magnitude 1, error 3u) the sum's error is 66u ~ 1.0e-3 codes: accepted.
  EXPECT_FALSE(Accepts(Inst(Opcode::kDp3, {SrcMod::kBx2, SrcMod::kBx2}), m, -1, 1));
  EXPECT_TRUE(Accepts(Inst(Opcode::kDp3, {SrcMod::kBx2, SrcMod::kBx2}), m, 0, 1));
  ValueFacts raw[3][4];
  for (int c = 0; c < 4; ++c) {
    raw[0][c] = ValueFacts::Within(-1, 1, true);
    raw[1][c] = ValueFacts::Within(0, 1, true);
  }
  EXPECT_TRUE(RunsOnCodes(Inst(Opcode::kDp3, {SrcMod::kBx2, SrcMod::kBx2}), raw, m));
  // A source that is not a grid value (a float input, an unknown register) stays on values.
  raw[1][2] = ValueFacts::Within(0, 1, false);
  EXPECT_FALSE(RunsOnCodes(Inst(Opcode::kDp3, {SrcMod::kBx2, SrcMod::kBx2}), raw, m));
  raw[1][2] = ValueFacts::Unknown();
  EXPECT_FALSE(RunsOnCodes(Inst(Opcode::kDp3, {SrcMod::kNone, SrcMod::kNone}), raw, m));
  // ps.1.4's range 8: dp4 of _x2 sources of [-8, 8] forms 4 * 16 * 16 * 255^2 > 2^24.
  const NumericModel m14 = Model("fixed8", 14);
  EXPECT_FALSE(Accepts(Inst(Opcode::kDp4, {SrcMod::kX2, SrcMod::kX2}), m14, -8, 8));
  EXPECT_TRUE(Accepts(Inst(Opcode::kAdd, {SrcMod::kX2, SrcMod::kNeg}, 2), m14, -8, 8));
  // Not on codes at all without a code domain.
  EXPECT_FALSE(
      Accepts(Inst(Opcode::kAdd, {SrcMod::kNone, SrcMod::kNone}), Model("fixed12", 14), -1, 1));
}

// The pairs: every code of [-255, 255] against every other, for every accepted form of the
// two-source operations with each code modifier, unshifted; the shifts and _sat on a sample.
TEST(CodeDomainTest, TwoSourceFormsAgreeWithTheFloatOperationsOnEveryPairOfCodes) {
  const NumericModel m = Model("fixed8", 11);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> code(-255, 255);
  int forms = 0;
  for (Opcode op : {Opcode::kAdd, Opcode::kSub, Opcode::kMul})
    for (SrcMod ma : kCodeMods)
      for (SrcMod mb : kCodeMods)
        for (int shift = 0; shift <= 3; ++shift)
          for (bool sat : {false, true}) {
            const ir::Instruction inst = Inst(op, {ma, mb}, shift, sat);
            if (!Accepts(inst, m, -1, 1)) continue;
            ++forms;
            const bool all = shift == 0 && !sat && (ma == mb || ma == SrcMod::kNone);
            float k[3][4] = {};
            for (int i = 0; i < (all ? 511 * 511 : 4000); ++i) {
              k[0][0] = float(all ? i / 511 - 255 : code(rng));
              k[1][0] = float(all ? i % 511 - 255 : code(rng));
              const float v = OnValues(inst, k, m), c = OnCodes(inst, k, m);
              ASSERT_EQ(v, c) << Describe(inst, k);
            }
          }
  // Every unshifted mul and add of these modifiers fits the bound; so must most shifted ones.
  EXPECT_GT(forms, 3 * 49);
}

TEST(CodeDomainTest, MovAndTheSelectionsAgreeOnEveryCode) {
  const NumericModel m = Model("fixed8", 11);
  for (SrcMod mod : kCodeMods)
    for (int shift = 0; shift <= 3; ++shift)
      for (bool sat : {false, true}) {
        const ir::Instruction inst = Inst(Opcode::kMov, {mod}, shift, sat);
        ASSERT_TRUE(Accepts(inst, m, -1, 1));
        float k[3][4] = {};
        for (int c = -255; c <= 255; ++c) {
          k[0][0] = float(c);
          ASSERT_EQ(OnValues(inst, k, m), OnCodes(inst, k, m)) << Describe(inst, k);
        }
      }
  // cnd's > 0.5 and cmp's >= 0 on every code of src0 (with each modifier), src1 and src2
  // distinct codes.
  for (Opcode op : {Opcode::kCnd, Opcode::kCmp})
    for (SrcMod mod : kCodeMods) {
      const ir::Instruction inst = Inst(op, {mod, SrcMod::kComp, SrcMod::kNeg});
      ASSERT_TRUE(Accepts(inst, m, -1, 1));
      float k[3][4] = {};
      k[1][0] = 100;
      k[2][0] = 37;
      for (int c = -255; c <= 255; ++c) {
        k[0][0] = float(c);
        ASSERT_EQ(OnValues(inst, k, m), OnCodes(inst, k, m)) << Describe(inst, k);
      }
    }
}

// mad: the residue of N = a b + S c modulo S is that of a b, so every pair (a, b) with a few
// addends reaches every rounding case; lrp and the rest on random triples.
TEST(CodeDomainTest, ThreeSourceFormsAgreeWithTheFloatOperations) {
  const NumericModel m = Model("fixed8", 11);
  {
    const ir::Instruction inst = Inst(Opcode::kMad, {SrcMod::kNone, SrcMod::kNone, SrcMod::kNone});
    ASSERT_TRUE(Accepts(inst, m, -1, 1));
    float k[3][4] = {};
    for (int c : {-255, -128, -1, 0, 1, 77, 254, 255})
      for (int i = 0; i < 511 * 511; ++i) {
        k[0][0] = float(i / 511 - 255);
        k[1][0] = float(i % 511 - 255);
        k[2][0] = float(c);
        ASSERT_EQ(OnValues(inst, k, m), OnCodes(inst, k, m)) << Describe(inst, k);
      }
  }
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> code(-255, 255);
  std::uniform_int_distribution<int> pick(0, int(std::size(kCodeMods)) - 1);
  int accepted = 0;
  for (int i = 0; i < 300000; ++i) {
    const Opcode op = std::array{Opcode::kMad, Opcode::kLrp, Opcode::kCnd, Opcode::kCmp}[i % 4];
    const ir::Instruction inst =
        Inst(op, {kCodeMods[pick(rng)], kCodeMods[pick(rng)], kCodeMods[pick(rng)]}, (i / 4) % 3,
             (i / 12) % 2 == 1);
    // lrp's weight from [0, 1] (a colour, a _sat result), the others from the whole range.
    ValueFacts raw[3][4];
    for (int s = 0; s < 3; ++s)
      for (auto& c : raw[s])
        c = ValueFacts::Within(op == Opcode::kLrp && s == 0 ? 0.0f : -1.0f, 1.0f, true);
    if (!RunsOnCodes(inst, raw, m)) continue;
    ++accepted;
    float k[3][4] = {};
    for (int s = 0; s < 3; ++s)
      k[s][0] = float(op == Opcode::kLrp && s == 0 ? std::abs(code(rng)) : code(rng));
    ASSERT_EQ(OnValues(inst, k, m), OnCodes(inst, k, m)) << Describe(inst, k);
  }
  EXPECT_GT(accepted, 100000);
}

TEST(CodeDomainTest, DotProductsAgreeWithTheFloatOperations) {
  const NumericModel m = Model("fixed8", 11);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> code(-255, 255);
  std::uniform_int_distribution<int> pick(0, int(std::size(kCodeMods)) - 1);
  int accepted = 0;
  for (int i = 0; i < 200000; ++i) {
    const ir::Instruction inst = Inst(i % 2 ? Opcode::kDp3 : Opcode::kDp4,
                                      {kCodeMods[pick(rng)], kCodeMods[pick(rng)]}, (i / 2) % 3);
    // One source of [0, 1] (a colour or texel), the other of the whole range.
    ValueFacts raw[3][4];
    for (int c = 0; c < 4; ++c) {
      raw[0][c] = ValueFacts::Within(-1, 1, true);
      raw[1][c] = ValueFacts::Within(0, 1, true);
    }
    if (!RunsOnCodes(inst, raw, m)) continue;
    ++accepted;
    float k[3][4] = {};
    for (int c = 0; c < 4; ++c) {
      k[0][c] = float(code(rng));
      k[1][c] = float(std::abs(code(rng)));
    }
    ASSERT_EQ(OnValues(inst, k, m), OnCodes(inst, k, m)) << Describe(inst, k);
  }
  EXPECT_GT(accepted, 20000);
}

// ps.1.4's fixed8: range [-8, 8], codes up to 2040, on random pairs and triples.
TEST(CodeDomainTest, Ps14RangeFormsAgreeWithTheFloatOperations) {
  const NumericModel m = Model("fixed8", 14);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> code(-2040, 2040);
  std::uniform_int_distribution<int> pick(0, int(std::size(kCodeMods)) - 1);
  int accepted = 0;
  const Opcode ops[] = {Opcode::kAdd, Opcode::kSub, Opcode::kMul, Opcode::kMad, Opcode::kCmp};
  for (int i = 0; i < 300000; ++i) {
    const Opcode op = ops[i % 5];
    const ir::Instruction inst =
        Inst(op, {kCodeMods[pick(rng)], kCodeMods[pick(rng)], kCodeMods[pick(rng)]}, (i / 5) % 3);
    ir::Instruction two = inst;
    if (op == Opcode::kAdd || op == Opcode::kSub || op == Opcode::kMul) two.num_src = 2;
    if (!Accepts(two, m, -8, 8)) continue;
    ++accepted;
    float k[3][4] = {};
    for (auto& s : k) s[0] = float(code(rng));
    ASSERT_EQ(OnValues(two, k, m), OnCodes(two, k, m)) << Describe(two, k);
  }
  EXPECT_GT(accepted, 50000);
}

}  // namespace
}  // namespace ps1x::sem
