// The value analysis: its grid facts checked exhaustively, hand-derived plans, and its claims
// checked on random arithmetic programs evaluated with the operations of semantics.h.
#include "frontend/semantics/value_analysis.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include "frontend/semantics/semantics.h"

namespace ps1x::sem {
namespace {

using ir::Opcode;
using ir::RegFile;

NumericModel Model(const std::string& spec, int version) {
  Result<NumericModel> m = ResolveNumericModel(spec, version);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? *m : NumericModel{};
}

// Every code of fixed8 and fixed12, independently of CheckGrid.
TEST(ValueAnalysisTest, GridFactsHoldForEveryCodeOfTheQuantizedProfiles) {
  for (const auto& [spec, version] : {std::pair{"fixed8", 11}, std::pair{"fixed12", 14}}) {
    const NumericModel m = Model(spec, version);
    const QuantizeStep step = QuantizeStepOf(m.scale);
    const int kmin = int(std::ceil(m.range_min * m.scale));
    const int kmax = int(std::floor(m.range_max * m.scale));
    for (int k = kmin; k <= kmax; ++k) {
      const float d = Dequantize(float(k), step);
      ASSERT_EQ(Quantize(d, m), d) << spec << " code " << k;
      if (-k >= kmin && -k <= kmax) {
        ASSERT_EQ(Dequantize(float(-k), step), -d) << k;
      }
      for (int f = 2; f <= 8; f *= 2) {
        if (k * f >= kmin && k * f <= kmax) {
          ASSERT_EQ(Dequantize(float(k * f), step), d * float(f)) << k;
        }
      }
    }
    EXPECT_EQ(Dequantize(float(kmax), step), m.range_max) << spec;
    EXPECT_EQ(Dequantize(float(kmin), step), m.range_min) << spec;
    EXPECT_EQ(Dequantize(m.scale, step), 1.0f) << spec;
    const GridFacts g = CheckGrid(m);
    EXPECT_TRUE(g.fixed_point && g.negation && g.doubling) << spec;
  }
  // Nothing to rely on without quantization or without a finite range.
  const GridFacts none = CheckGrid(Model("clamp", 14));
  EXPECT_FALSE(none.fixed_point || none.negation || none.doubling);
  EXPECT_FALSE(CheckGrid(Model("float", 11)).fixed_point);
}

// The modifier and sum facts, independently of CheckGrid. With the step 1/4096 of fixed12 every
// grid value is k / 4096 exactly: _bx2 maps k to 2k - 4096, 1 - r to 4096 - k, _bias to k - 2048,
// and a sum of two grid values is exact. With fixed8's 1/255 the float operations drift by an ULP.
TEST(ValueAnalysisTest, ModifierAndSumFactsHoldOnlyWhereTheyAreExact) {
  using ir::SrcMod;
  for (const int version : {11, 14}) {
    const NumericModel m = Model("fixed12", version);
    const QuantizeStep step = QuantizeStepOf(m.scale);
    const int kmin = int(std::ceil(m.range_min * 4096.0f));
    const int kmax = int(std::floor(m.range_max * 4096.0f));
    auto code = [&](float y, int e) {
      if (e > kmax) return y >= m.range_max;
      if (e < kmin) return y <= m.range_min;
      return y == float(e) / 4096.0f;  // exact: a power of two
    };
    const std::pair<SrcMod, std::pair<int, int>> kMaps[] = {
        {SrcMod::kBias, {1, -2048}},   {SrcMod::kBiasNeg, {-1, 2048}}, {SrcMod::kBx2, {2, -4096}},
        {SrcMod::kBx2Neg, {-2, 4096}}, {SrcMod::kComp, {-1, 4096}},    {SrcMod::kX2, {2, 0}},
        {SrcMod::kX2Neg, {-2, 0}}};
    for (int k = kmin; k <= kmax; ++k) {
      const float d = Dequantize(float(k), step);
      ASSERT_EQ(d, float(k) / 4096.0f);
      for (const auto& [mod, ab] : kMaps)
        ASSERT_TRUE(code(ApplySrcMod(d, mod), ab.first * k + ab.second))
            << "mod " << int(mod) << " code " << k;
    }
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> pick(kmin, kmax);
    for (int t = 0; t < 200000; ++t) {
      const int a = pick(rng), b = pick(rng);
      ASSERT_TRUE(code(float(a) / 4096.0f + float(b) / 4096.0f, a + b)) << a << " + " << b;
    }
    const GridFacts g = CheckGrid(m);
    EXPECT_TRUE(g.addition);
    EXPECT_EQ(g.band, std::min(m.range_max, -m.range_min));
    for (const auto& [mod, ab] : kMaps) EXPECT_TRUE(g.modifier[size_t(mod)]) << int(mod);
  }
  // fixed8: 2 * (Dequantize(64) - 0.5) = -0.498039186 but Dequantize(-127) = -0.498039216, and
  // 1 - Dequantize(65) = 0.745097995 but Dequantize(190) = 0.745098054; some sum drifts too.
  const NumericModel m8 = Model("fixed8", 11);
  const QuantizeStep s8 = QuantizeStepOf(255.0f);
  EXPECT_NE(ApplySrcMod(Dequantize(64, s8), SrcMod::kBx2), Dequantize(-127, s8));
  EXPECT_NE(ApplySrcMod(Dequantize(65, s8), SrcMod::kComp), Dequantize(190, s8));
  bool drift = false;
  for (int a = -255; a <= 255 && !drift; ++a)
    for (int b = -255; b <= 255 && !drift; ++b)
      if (std::abs(a + b) <= 255 && Dequantize(a, s8) + Dequantize(b, s8) != Dequantize(a + b, s8))
        drift = true;
  EXPECT_TRUE(drift);
  const GridFacts g8 = CheckGrid(m8);
  EXPECT_FALSE(g8.addition);
  for (const SrcMod mod : {SrcMod::kBias, SrcMod::kBx2, SrcMod::kBx2Neg, SrcMod::kComp})
    EXPECT_FALSE(g8.modifier[size_t(mod)]) << int(mod);
  // _x2 is a doubling, which fixed8 keeps (GridFacts::doubling).
  EXPECT_TRUE(g8.modifier[size_t(SrcMod::kX2)]);
}

ir::SrcOperand Src(RegFile f, int index, ir::SrcMod mod = ir::SrcMod::kNone,
                   ir::Swizzle swizzle = ir::kSwizzleIdentity) {
  ir::SrcOperand s;
  s.reg = {f, uint8_t(index)};
  s.mod = mod;
  s.swizzle = swizzle;
  return s;
}

ir::Instruction Inst(Opcode op, int dst, std::initializer_list<ir::SrcOperand> srcs, int shift = 0,
                     bool sat = false, ir::WriteMask mask = ir::kMaskAll) {
  ir::Instruction i;
  i.op = op;
  i.has_dst = true;
  i.dst.reg = {RegFile::kTemp, uint8_t(dst)};
  i.dst.mask = mask;
  i.shift = int8_t(shift);
  i.saturate = sat;
  for (const ir::SrcOperand& s : srcs) i.src[i.num_src++] = s;
  return i;
}

ir::Program Ps(int minor, std::vector<ir::Instruction> insts) {
  ir::Program p;
  p.version = {1, uint8_t(minor)};
  p.instructions = std::move(insts);
  return p;
}

StorePlan Only(const ir::Instruction& i, const NumericModel& m, int minor = 1) {
  // r1 and r2 hold stored values: written by a texture-free mov of v0 and of c0 first.
  std::vector<StorePlan> plans =
      PlanStores(Ps(minor, {Inst(Opcode::kMov, 1, {Src(RegFile::kInput, 0)}),
                            Inst(Opcode::kMov, 2, {Src(RegFile::kConst, 0)}), i}),
                 m);
  return plans.back();
}

// In fixed8 every register, v# and c# value is a grid value in [-1, 1] (v# in [0, 1]).
TEST(ValueAnalysisTest, HandDerivedPlansInFixed8) {
  const NumericModel m = Model("fixed8", 11);
  auto plan = [&](const ir::Instruction& i) {
    const StorePlan p = Only(i, m);
    return std::pair{p.clamp, p.quantize};
  };
  using P = std::pair<bool, bool>;
  // A copy, a negation, a selection of stored values: nothing to do.
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1)})), (P{false, false}));
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 2, ir::SrcMod::kNeg)})),
            (P{false, false}));
  EXPECT_EQ(plan(Inst(Opcode::kCnd, 0,
                      {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2), Src(RegFile::kInput, 1)})),
            (P{false, false}));
  // A product of two values in [-1, 1] stays in it but leaves the grid.
  EXPECT_EQ(plan(Inst(Opcode::kMul, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)})),
            (P{false, true}));
  // A sum reaches [-2, 2]; _bx2 and _bias leave the grid.
  EXPECT_EQ(plan(Inst(Opcode::kAdd, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)})),
            (P{true, true}));
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1, ir::SrcMod::kBx2)})),
            (P{false, true}));
  // v0 in [0, 1] minus 0.5 is in [-0.5, 0.5].
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1, ir::SrcMod::kBias)})),
            (P{false, true}));
  // _x2 of a grid value stays on the grid but may leave the range; _d2 leaves the grid.
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 2)}, 1)), (P{true, false}));
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 2)}, -1)), (P{false, true}));
  // _sat of a sum: in [0, 1] but off the grid.
  EXPECT_EQ(plan(Inst(Opcode::kAdd, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)}, 0, true)),
            (P{false, true}));
  // dp3 of values in [-1, 1] reaches [-3, 3].
  EXPECT_EQ(plan(Inst(Opcode::kDp3, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)})),
            (P{true, true}));
}

// Which side of the clamp a write needs, and which writes run on codes (code_domain.h), with
// r1 = v0 in [0, 1] and r2 = c0 in [-1, 1].
TEST(ValueAnalysisTest, HandDerivedClampSidesAndCodesInFixed8) {
  const NumericModel m = Model("fixed8", 11);
  auto sides = [&](const ir::Instruction& i) {
    const StorePlan p = Only(i, m);
    return std::array{p.clamp, p.clamp_below, p.clamp_above, p.codes};
  };
  using A = std::array<bool, 4>;
  // r1 + r1 in [0, 2]: only the upper bound; r2 - r1 in [-2, 1]: only the lower.
  EXPECT_EQ(sides(Inst(Opcode::kAdd, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 1)})),
            (A{true, false, true, true}));
  EXPECT_EQ(sides(Inst(Opcode::kSub, 0, {Src(RegFile::kTemp, 2), Src(RegFile::kTemp, 1)})),
            (A{true, true, false, true}));
  // A product within the range: no clamp, on codes.
  EXPECT_EQ(sides(Inst(Opcode::kMul, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)})),
            (A{false, false, false, true}));
  // _bias makes halves of codes, _d2 too: on values.
  EXPECT_FALSE(sides(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1, ir::SrcMod::kBias)}))[3]);
  EXPECT_FALSE(sides(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 2)}, -1))[3]);
  // No code domain in fixed12 (an even scale).
  EXPECT_FALSE(
      Only(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1)}), Model("fixed12", 14), 4).codes);
}

// fixed12's step 1/4096 over [-1, 1] (exact): sums, differences and the modifiers of grid
// values stay on the grid; products do not.
TEST(ValueAnalysisTest, HandDerivedPlansWithAPowerOfTwoStep) {
  const NumericModel m = Model("range=1,step=1/4096", 11);
  auto plan = [&](const ir::Instruction& i) {
    const StorePlan p = Only(i, m);
    return std::pair{p.clamp, p.quantize};
  };
  using P = std::pair<bool, bool>;
  // r1 = v0 in [0, 1], r2 = c0 in [-1, 1]: the sum reaches [-1, 2], so only the clamp stays.
  EXPECT_EQ(plan(Inst(Opcode::kAdd, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)})),
            (P{true, false}));
  EXPECT_EQ(plan(Inst(Opcode::kSub, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kInput, 1)})),
            (P{false, false}));
  // v0_bx2 is in [-1, 1]; 1 - c0 in [0, 2]; v0_bias in [-0.5, 0.5].
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1, ir::SrcMod::kBx2)})),
            (P{false, false}));
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 2, ir::SrcMod::kComp)})),
            (P{true, false}));
  EXPECT_EQ(plan(Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1, ir::SrcMod::kBias)})),
            (P{false, false}));
  EXPECT_EQ(plan(Inst(Opcode::kCmp, 0,
                      {Src(RegFile::kTemp, 2), Src(RegFile::kTemp, 1, ir::SrcMod::kBx2),
                       Src(RegFile::kTemp, 1, ir::SrcMod::kBx2Neg)})),
            (P{false, false}));
  EXPECT_EQ(plan(Inst(Opcode::kMul, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)})),
            (P{false, true}));
  // A sum of a product (off the grid) and a grid value is off the grid.
  EXPECT_EQ(plan(Inst(Opcode::kMad, 0,
                      {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2), Src(RegFile::kTemp, 1)})),
            (P{true, true}));
}

// r0 ends on the UNORM8 grid in every profile whose step is 1/255 and that quantizes register
// writes (a Store result is a grid value); not in fixed12 (1/4096), clamp or float.
TEST(ValueAnalysisTest, OutputGridNeedsThe8BitStep) {
  const ir::Program p =
      Ps(1, {Inst(Opcode::kMul, 0, {Src(RegFile::kInput, 0), Src(RegFile::kConst, 0)})});
  EXPECT_TRUE(EndsOnOutputGrid(p, Model("fixed8", 11)));
  EXPECT_TRUE(EndsOnOutputGrid(Ps(4, p.instructions), Model("fixed8", 14)));
  EXPECT_TRUE(EndsOnOutputGrid(p, Model("range=2,step=1/255", 14)));
  EXPECT_TRUE(EndsOnOutputGrid(Ps(1, {}), Model("fixed8", 11)));  // r0 = 0
  EXPECT_FALSE(EndsOnOutputGrid(p, Model("fixed12", 11)));
  EXPECT_FALSE(EndsOnOutputGrid(p, Model("clamp", 11)));
  EXPECT_FALSE(EndsOnOutputGrid(p, Model("float", 11)));
  // Only constants quantized: r0 holds an unquantized product.
  EXPECT_FALSE(EndsOnOutputGrid(p, Model("range=1,step=1/255,quantize=constants", 11)));
}

TEST(ValueAnalysisTest, DefinedConstantsAreKnownExactly) {
  const NumericModel m = Model("fixed8", 11);
  ir::Program p =
      Ps(1, {Inst(Opcode::kMul, 0, {Src(RegFile::kConst, 0), Src(RegFile::kConst, 1)}),
             Inst(Opcode::kAdd, 1, {Src(RegFile::kConst, 0), Src(RegFile::kConst, 0)})});
  p.defs.push_back({0, {0.25f, 0.25f, 0.25f, 0.25f}, {}});
  p.defs.push_back({1, {0.0f, 1.0f, 0.0f, 1.0f}, {}});
  const std::vector<StorePlan> plans = PlanStores(p, m);
  // 0.25 loads as the grid value nearest it; times 0 or 1 gives it back or 0, yet the analysis
  // only knows the product lies in [0, 0.2509804]: in range, off the grid.
  EXPECT_FALSE(plans[0].clamp);
  EXPECT_TRUE(plans[0].quantize);
  // c0 + c0 = 0.5019608 < 1.
  EXPECT_FALSE(plans[1].clamp);
}

// Inputs the draw states (DrawFacts::colors): v0 = (0.25, 2, -1, 1) loads in fixed8 as
// (64/255, 1, 0, 1). Unknown, v0 lies in [0, 1] and v0 + v0 in [0, 2].
TEST(ValueAnalysisTest, KnownColoursAreLoadedExactly) {
  const NumericModel m = Model("fixed8", 11);
  DrawFacts facts;
  facts.colors[0] = DrawFacts::Value{0.25f, 2.0f, -1.0f, 1.0f};
  auto add = [&](ir::WriteMask mask, const DrawFacts& f) {
    return PlanStores(
               Ps(1, {Inst(Opcode::kAdd, 0, {Src(RegFile::kInput, 0), Src(RegFile::kInput, 0)}, 0,
                           false, mask)}),
               m, f)
        .back();
  };
  // x: 128/255 < 1, no clamp; still off the grid (fixed8 sums are not exact).
  EXPECT_FALSE(add(0x1, facts).clamp);
  EXPECT_TRUE(add(0x1, facts).quantize);
  EXPECT_TRUE(add(0x1, {}).clamp_above);
  // y: 1 + 1 = 2, the upper side only; z: 0 + 0, nothing to clamp.
  EXPECT_TRUE(add(0x2, facts).clamp_above);
  EXPECT_FALSE(add(0x2, facts).clamp_below);
  EXPECT_FALSE(add(0x4, facts).clamp);
  // v1 is not stated: as before.
  EXPECT_TRUE(
      PlanStores(Ps(1, {Inst(Opcode::kAdd, 0, {Src(RegFile::kInput, 1), Src(RegFile::kInput, 1)})}),
                 m, facts)
          .back()
          .clamp_above);
}

// A texcoord or texcrd of a coordinate the draw states (DrawFacts::texcoords) has that value:
// texcoord saturates x, y, z and sets w = 1; texcrd keeps the value, so -9 lies below
// fixed12's range [-8, 8 - 1/4096]. With _dz the value is not derived (a division).
TEST(ValueAnalysisTest, KnownTextureCoordinatesGiveTheirValues) {
  const NumericModel m11 = Model("fixed8", 11);
  const NumericModel m14 = Model("fixed12", 14);
  ASSERT_EQ(m14.range_min, -8.0f);
  ASSERT_EQ(m14.range_max, 8.0f - 1.0f / 4096);
  ir::Instruction texcoord;
  texcoord.op = Opcode::kTexcoord;
  texcoord.has_dst = true;
  texcoord.dst.reg = {RegFile::kTexture, 0};
  DrawFacts facts;
  facts.texcoords[0] = DrawFacts::Value{2.0f, 0.5f, -1.0f, 7.0f};
  EXPECT_FALSE(PlanStores(Ps(1, {texcoord}), m11, facts)[0].clamp);
  EXPECT_TRUE(PlanStores(Ps(1, {texcoord}), m11)[0].clamp);

  auto texcrd = [&](ir::SrcMod mod, const DrawFacts& f) {
    ir::Instruction i = Inst(Opcode::kTexcrd, 0, {Src(RegFile::kTexture, 0, mod)}, 0, false, 0x7);
    return PlanStores(Ps(4, {i}), m14, f)[0];
  };
  facts.texcoords[0] = DrawFacts::Value{0.5f, 3.0f, -9.0f, 100.0f};  // w is not written
  EXPECT_TRUE(texcrd(ir::SrcMod::kNone, facts).clamp_below);
  EXPECT_FALSE(texcrd(ir::SrcMod::kNone, facts).clamp_above);
  facts.texcoords[0] = DrawFacts::Value{0.5f, 3.0f, -2.0f, 100.0f};
  EXPECT_FALSE(texcrd(ir::SrcMod::kNone, facts).clamp);
  const StorePlan unknown = texcrd(ir::SrcMod::kNone, {});
  EXPECT_TRUE(unknown.clamp_below && unknown.clamp_above);
  const StorePlan divided = texcrd(ir::SrcMod::kDz, facts);
  EXPECT_TRUE(divided.clamp_below && divided.clamp_above);
}

// In clamp (no quantization) only the clamp can be dropped; in float there is no Store.
TEST(ValueAnalysisTest, OnlyEnabledStepsArePlanned) {
  const NumericModel clamp = Model("clamp", 11);
  const StorePlan mul =
      Only(Inst(Opcode::kMul, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)}), clamp);
  EXPECT_FALSE(mul.clamp);
  EXPECT_FALSE(mul.quantize);
  const StorePlan add =
      Only(Inst(Opcode::kAdd, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)}), clamp);
  EXPECT_TRUE(add.clamp);
  const StorePlan f = Only(Inst(Opcode::kAdd, 0, {Src(RegFile::kTemp, 1), Src(RegFile::kTemp, 2)}),
                           Model("float", 11));
  EXPECT_FALSE(f.clamp || f.quantize);
}

// When +-1 is off the grid, a quantized load of 1 may lie an ULP beyond it: with the step
// 1/4543, Dequantize(4543) = 1.00000012. The constant's interval must say so, or the clamp of
// `mov r1, -c0` would be left out of -1.00000012.
TEST(ValueAnalysisTest, QuantizedLoadsMayLieBeyondTheirClampBounds) {
  const NumericModel m = Model("range=1,step=1/4543,round=floor", 11);
  ASSERT_GT(LoadConstant(1.0f, m), 1.0f);
  ASSERT_GT(LoadColor(1.0f, m), 1.0f);
  EXPECT_TRUE(Only(Inst(Opcode::kMov, 0, {Src(RegFile::kConst, 0, ir::SrcMod::kNeg)}), m).clamp);
  EXPECT_TRUE(Only(Inst(Opcode::kMov, 0, {Src(RegFile::kInput, 0)}), m).clamp);
}

// texkill reads its register and leaves it as it was: 0 before any write, outside a range of
// [0.25, 1], so `mov r0, r1` after it keeps its clamp.
TEST(ValueAnalysisTest, InstructionsThatDoNotWriteTheirRegisterLeaveItsFacts) {
  const NumericModel m = Model("min=0.25,max=1", 14);
  ir::Instruction kill;
  kill.op = Opcode::kTexkill;
  kill.has_dst = true;
  kill.dst.reg = {RegFile::kTemp, 1};
  const std::vector<StorePlan> plans =
      PlanStores(Ps(4, {kill, Inst(Opcode::kMov, 0, {Src(RegFile::kTemp, 1)})}), m);
  EXPECT_TRUE(plans[1].clamp);
}

// Random arithmetic programs over random inputs, evaluated here with semantics.h: wherever a
// plan leaves out the clamp, the value is in range and not NaN; wherever it leaves out the
// quantization, Quantize(RangeClamp(x)) is x (up to the sign of zero, which no output shows).
class Evaluator {
 public:
  Evaluator(const ir::Program& p, const NumericModel& m) : p_(p), m_(m) {}

  // Returns the first broken claim, or "".
  std::string Run(const std::vector<StorePlan>& plans, std::mt19937& rng) {
    for (auto& r : regs_) r.fill(0.0f);
    for (int c = 0; c < 8; ++c)
      for (int i = 0; i < 4; ++i) consts_[c][i] = LoadConstant(Draw(rng), m_);
    for (const ir::Constant& d : p_.defs)
      for (int i = 0; i < 4; ++i) consts_[d.index][i] = LoadConstant(d.value[i], m_);
    for (int v = 0; v < 2; ++v)
      for (int i = 0; i < 4; ++i) colors_[v][i] = LoadColor(Draw(rng), m_);
    for (size_t i = 0; i < p_.instructions.size();) {
      const size_t n = i + 1 < p_.instructions.size() && p_.instructions[i + 1].coissue ? 2 : 1;
      std::array<std::array<float, 4>, 2> out{};
      for (size_t k = 0; k < n; ++k) {
        const ir::Instruction& inst = p_.instructions[i + k];
        const ir::DstUse use = ir::Info(inst.op).dst;
        if (use != ir::DstUse::kMasked && use != ir::DstUse::kWhole) continue;  // no write
        for (int c = 0; c < 4; ++c) {
          const float x = Result(inst, c, rng);
          if (!(inst.dst.mask & (1u << c))) continue;
          if (std::string e = Claims(plans[i + k], x, i + k, c); !e.empty()) return e;
          out[k][c] = Store(x, m_);
        }
      }
      for (size_t k = 0; k < n; ++k) {
        const ir::Instruction& inst = p_.instructions[i + k];
        const ir::DstUse use = ir::Info(inst.op).dst;
        if (use != ir::DstUse::kMasked && use != ir::DstUse::kWhole) continue;
        for (int c = 0; c < 4; ++c)
          if (inst.dst.mask & (1u << c)) regs_[inst.dst.reg.index][c] = out[k][c];
      }
      i += n;
    }
    return "";
  }

  static float Draw(std::mt19937& rng) {
    static const float kSpecial[] = {0,  -0.0f, 1,  -1,  0.5f,   1e-40f,     -3e-39f, 1.5f,
                                     -2, 8,     -8, NAN, 0.999f, 1.0f / 255, 7.9999f};
    std::uniform_int_distribution<int> pick(0, 3);
    if (pick(rng) == 0) return kSpecial[rng() % std::size(kSpecial)];
    return std::uniform_real_distribution<float>(-1.2f, 1.2f)(rng);
  }

 private:
  float Read(const ir::SrcOperand& s, int c) {
    const int comp = ir::SwizzleComponent(s.swizzle, c);
    float x = 0;
    switch (s.reg.file) {
      case RegFile::kTemp:
        x = regs_[s.reg.index][comp];
        break;
      case RegFile::kConst:
        x = consts_[s.reg.index][comp];
        break;
      case RegFile::kInput:
        x = colors_[s.reg.index][comp];
        break;
      case RegFile::kTexture:
        break;
    }
    return ApplySrcMod(x, s.mod);
  }

  float Result(const ir::Instruction& inst, int c, std::mt19937& rng) {
    auto s = [&](int i) { return Read(inst.src[size_t(i)], c); };
    float x = 0;
    switch (inst.op) {
      case Opcode::kMov:
        x = s(0);
        break;
      case Opcode::kAdd:
        x = s(0) + s(1);
        break;
      case Opcode::kSub:
        x = s(0) - s(1);
        break;
      case Opcode::kMul:
        x = s(0) * s(1);
        break;
      case Opcode::kMad:
        x = Mad(s(0), s(1), s(2));
        break;
      case Opcode::kLrp:
        x = Lrp(s(0), s(1), s(2));
        break;
      case Opcode::kCnd:
        x = Cnd(s(0), s(1), s(2));
        break;
      case Opcode::kCmp:
        x = Cmp(s(0), s(1), s(2));
        break;
      case Opcode::kDp3:
      case Opcode::kDp4: {
        float a[4], b[4];
        for (int k = 0; k < 4; ++k) {
          a[k] = Read(inst.src[0], k);
          b[k] = Read(inst.src[1], k);
        }
        x = inst.op == Opcode::kDp3 ? Dp3(a, b) : Dp4(a, b);
        break;
      }
      case Opcode::kTexcrd:  // a texture coordinate as the model loads it, then Store
        return TexcoordValue(Draw(rng) * 9.0f, m_);
      default:  // a texture instruction: any value, then Store
        return Draw(rng) * 9.0f;
    }
    return ApplyShiftSat(x, inst.shift, inst.saturate);
  }

  std::string Claims(const StorePlan& plan, float x, size_t i, int c) const {
    const std::string where = "instruction " + std::to_string(i) + " channel " + std::to_string(c) +
                              " value " + std::to_string(x) + ": ";
    if (m_.clamp_range && !plan.clamp && !(x >= m_.range_min && x <= m_.range_max))
      return where + "the clamp was left out of a value it changes";
    if (m_.quantize_register_writes && m_.quantizes() && !plan.quantize) {
      const float clamped = m_.clamp_range ? Clamp(x, m_.range_min, m_.range_max) : x;
      const float q = Quantize(clamped, m_);
      if (!(q == clamped)) return where + "the quantization was left out of a value it changes";
    }
    return "";
  }

  const ir::Program& p_;
  const NumericModel& m_;
  std::array<std::array<float, 4>, 6> regs_{};
  std::array<std::array<float, 4>, 8> consts_{};
  std::array<std::array<float, 4>, 2> colors_{};
};

ir::Program RandomProgram(std::mt19937& rng, int minor) {
  static const Opcode kOps[] = {Opcode::kMov, Opcode::kAdd, Opcode::kSub,    Opcode::kMul,
                                Opcode::kMad, Opcode::kLrp, Opcode::kCnd,    Opcode::kCmp,
                                Opcode::kDp3, Opcode::kDp4, Opcode::kTexcrd, Opcode::kTexkill};
  static const ir::SrcMod kMods[] = {ir::SrcMod::kNone,   ir::SrcMod::kNone,    ir::SrcMod::kNeg,
                                     ir::SrcMod::kBias,   ir::SrcMod::kBiasNeg, ir::SrcMod::kBx2,
                                     ir::SrcMod::kBx2Neg, ir::SrcMod::kComp,    ir::SrcMod::kX2,
                                     ir::SrcMod::kX2Neg};
  static const ir::Swizzle kSwizzles[] = {ir::kSwizzleIdentity, ir::kSwizzleR, ir::kSwizzleG,
                                          ir::kSwizzleB,        ir::kSwizzleA, 0x1B};
  ir::Program p = Ps(minor, {});
  for (int d = 0; d < 3; ++d) {
    ir::Constant c;
    c.index = uint8_t(rng() % 8);
    for (float& v : c.value) v = Evaluator::Draw(rng);
    if (!std::isnan(c.value[0])) p.defs.push_back(c);
  }
  const int n = 1 + int(rng() % 10);
  for (int k = 0; k < n; ++k) {
    ir::Instruction i;
    i.op = kOps[rng() % std::size(kOps)];
    i.has_dst = true;
    i.dst.reg = {RegFile::kTemp, uint8_t(rng() % 6)};
    i.dst.mask = ir::WriteMask(1 + rng() % 15);
    i.shift = int8_t(int(rng() % 7) - 3);
    i.saturate = rng() % 3 == 0;
    i.num_src = uint8_t(ir::Info(i.op).num_src);
    for (int s = 0; s < i.num_src; ++s) {
      static const RegFile kFiles[] = {RegFile::kTemp, RegFile::kTemp, RegFile::kConst,
                                       RegFile::kInput};
      const RegFile f = kFiles[rng() % 4];
      const int count = f == RegFile::kTemp ? 6 : f == RegFile::kConst ? 8 : 2;
      i.src[size_t(s)] = Src(f, int(rng() % count), kMods[rng() % std::size(kMods)],
                             kSwizzles[rng() % std::size(kSwizzles)]);
    }
    if (k > 0 && !p.instructions.back().coissue && ir::IsArith(i.op) &&
        ir::IsArith(p.instructions.back().op) && rng() % 4 == 0)
      i.coissue = true;
    p.instructions.push_back(i);
  }
  return p;
}

TEST(ValueAnalysisTest, ClaimsHoldOnRandomPrograms) {
  std::mt19937 rng(20261223);
  const std::pair<const char*, int> kModels[] = {{"fixed8", 11},
                                                 {"fixed8", 14},
                                                 {"fixed12", 14},
                                                 {"clamp", 11},
                                                 {"clamp", 14},
                                                 {"range=2,step=1/64,round=floor", 14},
                                                 {"range=1,step=1/256,round=zero", 11},
                                                 {"range=8,step=1/1024,round=up", 14},
                                                 {"range=1,step=1/4543,round=floor", 11},
                                                 {"range=1,step=1/4543,quantize=constants", 14},
                                                 {"min=0.25,max=1", 14},
                                                 {"min=-0.5,max=1,step=1/3", 11}};
  int dropped = 0, writes = 0;
  for (const auto& [spec, version] : kModels) {
    const NumericModel m = Model(spec, version);
    for (int t = 0; t < 1500; ++t) {
      const ir::Program p = RandomProgram(rng, version % 10);
      const std::vector<StorePlan> plans = PlanStores(p, m);
      ASSERT_EQ(plans.size(), p.instructions.size());
      for (const StorePlan& s : plans) {
        ++writes;
        dropped += (m.clamp_range && !s.clamp) + (m.quantize_register_writes && !s.quantize);
      }
      Evaluator e(p, m);
      for (int run = 0; run < 8; ++run) {
        const std::string problem = e.Run(plans, rng);
        ASSERT_EQ(problem, "") << spec << " ps.1." << version % 10 << " program " << t;
      }
    }
  }
  // The analysis is not vacuous: a good share of the steps go.
  EXPECT_GT(dropped, writes / 10);
}

}  // namespace
}  // namespace ps1x::sem
