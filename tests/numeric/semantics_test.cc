// The scalar operations of semantics.h, by hand.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "frontend/semantics/semantics.h"

namespace ps1x::sem {
namespace {

NumericModel Step(float scale, Rounding r) {
  NumericModel m;
  m.scale = scale;
  m.rounding = r;
  m.quantize_register_writes = true;
  return m;
}

TEST(SemanticsTest, RoundEvenAtTies) {
  EXPECT_EQ(RoundEven(0.5f), 0.0f);
  EXPECT_EQ(RoundEven(1.5f), 2.0f);
  EXPECT_EQ(RoundEven(2.5f), 2.0f);
  EXPECT_EQ(RoundEven(-2.5f), -2.0f);
  EXPECT_EQ(RoundEven(127.5f), 128.0f);
  EXPECT_EQ(RoundEven(126.5f), 126.0f);
  EXPECT_EQ(RoundEven(2.4999998f), 2.0f);
  EXPECT_TRUE(std::signbit(RoundEven(-0.3f)));
  EXPECT_EQ(RoundEven(8388607.5f), 8388608.0f);  // largest float with a .5 fraction
  EXPECT_EQ(RoundEven(1e30f), 1e30f);
  EXPECT_TRUE(std::isinf(RoundEven(INFINITY)));
  EXPECT_TRUE(std::isnan(RoundEven(NAN)));
  // Agrees with the C library's nearbyint (round-to-nearest-even mode) on a sweep.
  for (float v = -300.0f; v < 300.0f; v += 0.125f) EXPECT_EQ(RoundEven(v), std::nearbyint(v));
}

TEST(SemanticsTest, QuantizeTiesPerRule) {
  // scale 4096: 1.5/4096 and 2.5/4096 are exact ties in units of the step.
  const float a = 1.5f / 4096, b = 2.5f / 4096;
  EXPECT_EQ(Quantize(a, Step(4096, Rounding::kNearestEven)), 2.0f / 4096);
  EXPECT_EQ(Quantize(b, Step(4096, Rounding::kNearestEven)), 2.0f / 4096);
  EXPECT_EQ(Quantize(b, Step(4096, Rounding::kNearestUp)), 3.0f / 4096);
  EXPECT_EQ(Quantize(-b, Step(4096, Rounding::kNearestUp)), -2.0f / 4096);
  EXPECT_EQ(Quantize(-b, Step(4096, Rounding::kTowardZero)), -2.0f / 4096);
  EXPECT_EQ(Quantize(-b, Step(4096, Rounding::kFloor)), -3.0f / 4096);
  // scale 255: 0.5 * 255 = 127.5 -> 128 (even); k/255 is a fixed point for every k.
  EXPECT_EQ(Quantize(0.5f, Step(255, Rounding::kNearestEven)), 128.0f / 255);
  for (int k = -255; k <= 255; ++k)
    EXPECT_EQ(Quantize(k / 255.0f, Step(255, Rounding::kNearestEven)), k / 255.0f);
}

TEST(SemanticsTest, StoreClampsThenQuantizes) {
  NumericModel m = Step(255, Rounding::kNearestEven);
  m.clamp_range = true;
  m.range_min = -1;
  m.range_max = 1;
  EXPECT_EQ(Store(1.7f, m), 1.0f);
  EXPECT_EQ(Store(-3.0f, m), -1.0f);
  EXPECT_EQ(Store(0.25f, m), 64.0f / 255);  // 63.75 -> 64
  m.quantize_register_writes = false;
  EXPECT_EQ(Store(0.25f, m), 0.25f);
}

TEST(SemanticsTest, ClampMapsNanToTheLowerBound) {
  EXPECT_EQ(Clamp(NAN, -1, 1), -1.0f);
  EXPECT_EQ(Saturate(NAN), 0.0f);
  EXPECT_EQ(OutputUnorm8(NAN), 0);
}

TEST(SemanticsTest, ModifiersAndShifts) {
  EXPECT_EQ(ApplySrcMod(0.75f, ir::SrcMod::kBx2), 0.5f);
  EXPECT_EQ(ApplySrcMod(0.75f, ir::SrcMod::kBx2Neg), -0.5f);
  EXPECT_EQ(ApplySrcMod(0.75f, ir::SrcMod::kBiasNeg), -0.25f);
  EXPECT_EQ(ApplySrcMod(0.75f, ir::SrcMod::kComp), 0.25f);
  EXPECT_EQ(ApplySrcMod(0.75f, ir::SrcMod::kX2Neg), -1.5f);
  EXPECT_EQ(ApplySrcMod(0.75f, ir::SrcMod::kDz), 0.75f);
  EXPECT_EQ(ApplyShiftSat(0.75f, 1, true), 1.0f);
  EXPECT_EQ(ApplyShiftSat(0.75f, -3, false), 0.09375f);
}

TEST(SemanticsTest, ReflectIsTwoNdotEOverNdotNTimesNMinusE) {
  // N = (0, 0, 2), E = (0, 0.5, 0.5): N.E = 1, N.N = 4, k = 0.5, R = (0, -0.5, 0.5).
  const float n[3] = {0, 0, 2}, e[3] = {0, 0.5f, 0.5f};
  float r[3];
  Reflect(n, e, r);
  EXPECT_EQ(r[0], 0.0f);
  EXPECT_EQ(r[1], -0.5f);
  EXPECT_EQ(r[2], 0.5f);
}

TEST(SemanticsTest, DivisionRules) {
  float v[4] = {0.5f, 0.25f, 0, 2};
  ProjectiveDivide(v, 2);
  EXPECT_EQ(v[0], 0.25f);
  EXPECT_EQ(v[1], 0.125f);
  ProjectiveDivide(v, -0.0f);  // -0 counts as zero
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 1.0f);
  EXPECT_EQ(DepthRatio(0.5f, 0), 1.0f);
  EXPECT_EQ(DepthRatio(0.25f, 0.5f), 0.5f);
  EXPECT_EQ(DepthRatio(-0.25f, 0.5f), 0.0f);
  EXPECT_EQ(DepthRatio(2, 1), 1.0f);
}

// A denormal counts as zero in every comparison with zero, whatever its sign; the smallest
// normal float does not.
TEST(SemanticsTest, DenormalsCountAsZeroInComparisons) {
  const float tiny = 1e-40f, neg_tiny = -3e-39f, min_normal = 0x1p-126f;
  ASSERT_EQ(kMinNormal, min_normal);
  ASSERT_EQ(std::fpclassify(neg_tiny), FP_SUBNORMAL);
  EXPECT_EQ(Cmp(neg_tiny, 1, 2), 1.0f);  // as for 0
  EXPECT_EQ(Cmp(-0.0f, 1, 2), 1.0f);
  EXPECT_EQ(Cmp(-min_normal, 1, 2), 2.0f);  // a normal negative value
  EXPECT_EQ(Cmp(NAN, 1, 2), 2.0f);          // NaN >= 0 is false
  const float kill_tiny[3] = {neg_tiny, tiny, -tiny};
  EXPECT_FALSE(Killed(kill_tiny));
  const float kill_normal[3] = {0, -min_normal, 0};
  EXPECT_TRUE(Killed(kill_normal));
  EXPECT_TRUE(IsZero(neg_tiny) && IsZero(tiny) && IsZero(-0.0f));
  EXPECT_FALSE(IsZero(min_normal) || IsZero(NAN));
  EXPECT_EQ(DepthRatio(0.5f, tiny), 1.0f);  // a zero denominator
  // A denormal depth is written as +0; the smallest normal one stays.
  EXPECT_EQ(std::bit_cast<uint32_t>(DepthRatio(tiny, 0.5f)), 0u);
  EXPECT_EQ(std::bit_cast<uint32_t>(DepthRatio(0x1p-125f, 4)), 0u);  // 2^-127
  EXPECT_EQ(DepthRatio(0x1p-125f, 2), min_normal);
  float v[4] = {0.5f, 0.25f, 0, neg_tiny};
  ProjectiveDivide(v, v[3]);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 1.0f);
  float p[4] = {0.5f, 0.25f, 0.125f, tiny};
  ProjectedDivide(p, p[3]);
  EXPECT_EQ(p[0], 1.0f);
  EXPECT_EQ(p[2], 1.0f);
  // A denormal normal vector reflects as a zero one: k = 0, R = -E.
  const float n[3] = {tiny, 0, 0}, e[3] = {0.5f, 0.25f, 1};
  float r[3];
  Reflect(n, e, r);
  EXPECT_EQ(r[0], -0.5f);
  EXPECT_EQ(r[1], -0.25f);
  EXPECT_EQ(r[2], -1.0f);
}

TEST(SemanticsTest, OutputConversion) {
  EXPECT_EQ(OutputUnorm8(0.5f), 128);  // 127.5 -> 128
  EXPECT_EQ(OutputUnorm8(-0.0f), 0);
  EXPECT_EQ(OutputUnorm8(1.5f), 255);
  for (int k = 0; k < 256; ++k) EXPECT_EQ(OutputUnorm8(k / 255.0f), k);
}

}  // namespace
}  // namespace ps1x::sem
