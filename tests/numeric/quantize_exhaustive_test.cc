// Quantize without a division (semantics.h): both forms compute the same code
// k = Round(x * scale) and differ only in how k becomes a value, so checking every code a
// profile can produce checks every input x. The expected value is the float nearest to
// k / scale, which the CPU's IEEE division gives (this file is built without contraction).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "frontend/semantics/numeric_model.h"
#include "frontend/semantics/semantics.h"

namespace ps1x::sem {
namespace {

NumericModel Profile(const char* name, int version) {
  auto m = ResolveNumericModel(name, version);
  EXPECT_TRUE(m.ok()) << m.error().message;
  return m ? *m : NumericModel{};
}

// Every k in [lo, hi]: Dequantize(k) is exactly k / scale.
void ExpectExactCodes(float scale, int lo, int hi) {
  const QuantizeStep step = QuantizeStepOf(scale);
  volatile float divisor = scale;  // a real division, not a multiply folded by the compiler
  int mismatches = 0;
  for (int k = lo; k <= hi; ++k) {
    const float code = float(k);
    const float expected = code / divisor;
    const float got = Dequantize(code, step);
    if (got != expected && ++mismatches <= 5)
      ADD_FAILURE() << "scale " << scale << " code " << k << ": " << got << " != " << expected;
  }
  EXPECT_EQ(mismatches, 0) << "scale " << scale;
}

TEST(QuantizeExhaustiveTest, Fixed8EveryCode) {
  const NumericModel m = Profile("fixed8", 11);
  ASSERT_EQ(m.scale, 255.0f);
  // Store clamps to [-1, 1] first, so the codes are -255..255; constants, colours, fetches
  // and texcoords are in [-1, 1] too.
  ExpectExactCodes(m.scale, int(m.range_min * m.scale), int(m.range_max * m.scale));
  // Custom ranges with the same step stay exact up to |k| = 65280 (range 256).
  ExpectExactCodes(255.0f, -65280, 65280);
}

TEST(QuantizeExhaustiveTest, Fixed12EveryCode) {
  const NumericModel m = Profile("fixed12", 14);
  ASSERT_EQ(m.scale, 4096.0f);
  const QuantizeStep step = QuantizeStepOf(m.scale);
  EXPECT_EQ(step.hi, 1.0f / 4096.0f);
  EXPECT_EQ(step.lo, 0.0f);  // a power of two: one exact multiply
  ExpectExactCodes(m.scale, int(std::floor(m.range_min * m.scale)),
                   int(std::floor(m.range_max * m.scale)));
  // Every code a 24-bit float can hold.
  ExpectExactCodes(m.scale, -(1 << 24), 1 << 24);
}

// The fused form the GLSL writer uses for values within the register range,
// fma(k, hi, k * lo), against Dequantize: equal for every code up to ExactHiProductLimit,
// whether the device fuses it (std::fma) or not (a product, then a sum).
TEST(QuantizeExhaustiveTest, FusedFormEqualsDequantizeUpToTheLimit) {
  const QuantizeStep step = QuantizeStepOf(255.0f);
  // 1/255 = 0.0039215686...; ilogb = -8; hi = nearbyint(2^19 / 255) * 2^-19 = 2056 * 2^-19,
  // whose odd part is 257, so the limit is floor(2^24 / 257) = 65280.
  EXPECT_EQ(step.hi, std::ldexp(2056.0f, -19));
  EXPECT_EQ(ExactHiProductLimit(step), 65280.0);
  int mismatches = 0;
  for (int k = -65280; k <= 65280; ++k) {
    const float code = float(k);
    volatile float product = code * step.lo;
    volatile float hi_product = code * step.hi;
    const float fused = std::fma(code, step.hi, float(product));
    const float unfused = float(hi_product) + float(product);
    const float want = Dequantize(code, step);
    if ((fused != want || unfused != want) && ++mismatches <= 5)
      ADD_FAILURE() << "code " << k << ": fused " << fused << ", unfused " << unfused
                    << ", Dequantize " << want;
    // The premise: k * hi needs no rounding.
    if (double(float(hi_product)) != double(code) * double(step.hi) && ++mismatches <= 5)
      ADD_FAILURE() << "code " << k << ": k * hi is not exact";
  }
  EXPECT_EQ(mismatches, 0);
  // The limit is tight: 65281 * 257 = 2^24 + 1 is not a float.
  volatile float beyond = 65281.0f * step.hi;
  EXPECT_NE(double(float(beyond)), 65281.0 * double(step.hi));
  // A power-of-two step has nothing to fuse.
  EXPECT_EQ(ExactHiProductLimit(QuantizeStepOf(4096.0f)), 0.0);
  // Every step a custom list can name (1/N, N = 1..4096): where the limit covers a code,
  // both evaluations of the fused form are Dequantize's.
  for (int n = 1; n <= 4096; ++n) {
    const QuantizeStep s = QuantizeStepOf(float(n));
    const double limit = ExactHiProductLimit(s);
    for (int k : {1, 2, 3, n - 1, n, n + 1, int(std::min(limit, 8.0 * n))}) {
      if (k <= 0 || k > limit) continue;
      volatile float p = float(k) * s.lo;
      volatile float h = float(k) * s.hi;
      EXPECT_EQ(std::fma(float(k), s.hi, float(p)), Dequantize(float(k), s)) << n << " " << k;
      EXPECT_EQ(float(h) + float(p), Dequantize(float(k), s)) << n << " " << k;
    }
  }
}

TEST(QuantizeExhaustiveTest, OutputCodes) {
  // The shader writes Dequantize(code) with 255's step for the UNORM8 output codes.
  ExpectExactCodes(255.0f, 0, 255);
}

TEST(QuantizeExhaustiveTest, EveryFixed8InputThroughStore) {
  // The whole register-write pipeline on a dense sweep of inputs (every float step of 2^-20
  // in [-1.5, 1.5], which crosses every tie of the 1/255 grid): the new Quantize equals
  // Round(x * 255) / 255.
  const NumericModel m = Profile("fixed8", 11);
  volatile float divisor = m.scale;
  int mismatches = 0;
  for (int i = -(3 << 19); i <= (3 << 19); ++i) {
    const float x = std::ldexp(float(i), -20);
    const float c = Clamp(x, m.range_min, m.range_max);
    const float expected = RoundEven(c * m.scale) / divisor;
    if (Store(x, m) != expected && ++mismatches <= 5) ADD_FAILURE() << "x " << x;
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(QuantizeExhaustiveTest, TiesOfTheIssueCase) {
  // lrp_d2 of two -31/255 inputs: -31/255 * 0.5 * 255 is exactly -15.5 in float32 and
  // rounds to even, -16; the value is the float nearest to -16/255.
  const NumericModel m = Profile("fixed8", 11);
  const float a = Quantize(-0.12f, m);
  EXPECT_EQ(a * 255.0f, -31.0f);
  const float half = a * 0.5f;
  EXPECT_EQ(half * 255.0f, -15.5f);
  volatile float divisor = 255.0f;
  EXPECT_EQ(Store(half, m), -16.0f / divisor);
}

TEST(QuantizeExhaustiveTest, SpecialValues) {
  const QuantizeStep step = QuantizeStepOf(255.0f);
  EXPECT_TRUE(std::signbit(Dequantize(-0.0f, step)));
  EXPECT_EQ(Dequantize(0.0f, step), 0.0f);
  EXPECT_EQ(Dequantize(std::numeric_limits<float>::infinity(), step),
            std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(Dequantize(std::numeric_limits<float>::quiet_NaN(), step)));
  // hi has at most 12 significant bits, so k * hi is exact for |k| <= 4096.
  const float hi = step.hi;
  int e = 0;
  const float mant = std::frexp(hi, &e);
  EXPECT_EQ(std::ldexp(mant, 12), std::nearbyint(std::ldexp(mant, 12)));
  // lo is the float nearest to 1/255 - hi: off by at most half its ULP (2^-48).
  EXPECT_LE(std::fabs(double(step.hi) + double(step.lo) - 1.0 / 255.0), std::ldexp(1.0, -48));
  EXPECT_EQ(QuantizeStepOf(0.0f).hi, 0.0f);
}

}  // namespace
}  // namespace ps1x::sem
