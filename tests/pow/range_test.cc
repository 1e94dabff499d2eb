#include "runtime/pow/range.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ps1x::pow {
namespace {

MultiplierTable Parse(std::string_view list, std::optional<int> version = std::nullopt) {
  Result<MultiplierTable> t = ParseMultiplierTable(list, version);
  EXPECT_TRUE(t.ok()) << list << ": " << (t ? "" : t.error().message);
  return t ? *t : MultiplierTable{{0}};
}

// The list is the mad's modifier then one per squaring; m = 2^(entries - 1).
TEST(PowRange, ParsesModifierLists) {
  EXPECT_EQ(Parse("x4,x4,x4").shifts, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(Parse("x4,x4,x4").m(), 4);
  EXPECT_EQ(Parse(" none, _X2 ,d2").shifts, (std::vector<int>{0, 1, -1}));
  EXPECT_EQ(Parse("x1").shifts, (std::vector<int>{0}));
  EXPECT_EQ(Parse("x1").m(), 1);
  EXPECT_EQ(Parse("x8,d4,d8", 14).shifts, (std::vector<int>{3, -2, -3}));
  EXPECT_EQ(Parse("x4,x2,none,d2").ToString(), "x4,x2,none,d2");
}

// x8, d4 and d8 exist only in ps.1.4; unknown names and more than 8 entries are refused.
TEST(PowRange, RejectsBadLists) {
  for (auto [list, version] : std::vector<std::pair<std::string, std::optional<int>>>{
           {"x8,x4", 11},
           {"x4,d4", 13},
           {"d8", 10},
           {"x3", std::nullopt},
           {"", std::nullopt},
           {"x4,,x4", std::nullopt},
           {"x4,x4,x4,x4,x4,x4,x4,x4,x4", std::nullopt}}) {
    Result<MultiplierTable> t = ParseMultiplierTable(list, version);
    ASSERT_FALSE(t.ok()) << list;
    EXPECT_FALSE(t.error().message.empty());
  }
}

// K by hand from K_0 = M_0, K_i = M_i K_(i-1)^2:
//   x4,x4:        K_0 = 4, K = 4 * 4^2 = 64, range 64^(1/2) = 8
//   x4,x4,x4:     K_1 = 64, K = 4 * 64^2 = 16384, range 16384^(1/4) = 2^3.5
//   x2,x4:        K = 4 * 2^2 = 16, range 4
//   none,x2,x4:   K_0 = 1, K_1 = 2, K = 4 * 2^2 = 16, range 16^(1/4) = 2
//   d2,x4:        K = 4 * 0.5^2 = 1, range 1
//   x8,x8,x8:     K_1 = 8 * 64 = 512, K = 8 * 512^2 = 2^21, range 2^(21/4)
//   x4 (m = 1):   K = 4, range 4
TEST(PowRange, FactorAndRangeByHand) {
  struct Case {
    const char* list;
    double k, range;
  };
  for (const Case& c : {Case{"x4,x4", 64, 8}, Case{"x4,x4,x4", 16384, std::exp2(3.5)},
                        Case{"x2,x4", 16, 4}, Case{"none,x2,x4", 16, 2}, Case{"d2,x4", 1, 1},
                        Case{"x8,x8,x8", std::exp2(21), std::exp2(21.0 / 4)}, Case{"x4", 4, 4}}) {
    MultiplierTable t = Parse(c.list);
    EXPECT_DOUBLE_EQ(Factor(t), c.k) << c.list;
    EXPECT_DOUBLE_EQ(AbRange(t), c.range) << c.list;
  }
}

// The document's closed form: _x4 everywhere gives K^(1/m) = 2^(4 - 2/m); generally a uniform
// shift s gives log2 K = s (2m - 1), so K^(1/m) = 2^(s (2 - 1/m)).
TEST(PowRange, UniformTablesClosedForm) {
  for (int m = 1; m <= kMaxM; m *= 2) {
    EXPECT_DOUBLE_EQ(AbRange(DefaultTable(m)), std::exp2(4.0 - 2.0 / m)) << m;
    for (int s = -3; s <= 3; ++s)
      EXPECT_DOUBLE_EQ(AbRange(UniformTable(m, s)), std::exp2(s * (2.0 - 1.0 / m))) << m;
  }
  EXPECT_EQ(DefaultTable(8).ToString(), "x4,x4,x4,x4");
}

// The document: all _x4 with m = 2 gives the range [-8, 8], which admits n up to about 21.8.
// The bisection's answer is the boundary: the fit at max_n has A <= 8, slightly above it
// A > 8.
TEST(PowRange, LargestExponentAllX4M2) {
  MultiplierTable t = Parse("x4,x4");
  std::optional<double> max_n = LargestExponent(t);
  ASSERT_TRUE(max_n.has_value());
  EXPECT_NEAR(*max_n, 21.8, 0.05);
  Result<PowerFit> at = FitPower(*max_n, 2);
  Result<PowerFit> above = FitPower(*max_n * (1 + 1e-6), 2);
  ASSERT_TRUE(at && above);
  EXPECT_LE(at->a, 8.0);
  EXPECT_NEAR(at->a, 8.0, 1e-6);
  EXPECT_GT(above->a, 8.0);
  EXPECT_TRUE(FitsRange(*at, 8.0));
  EXPECT_FALSE(FitsRange(*above, 8.0));
}

// Larger m admits larger n (the document), and so does a larger range at equal m.
TEST(PowRange, LargestExponentGrows) {
  double prev = 1;
  for (int m = 1; m <= kMaxM; m *= 2) {
    std::optional<double> n = LargestExponent(DefaultTable(m));
    ASSERT_TRUE(n.has_value()) << m;
    EXPECT_GT(*n, prev) << m;
    EXPECT_TRUE(std::isfinite(*n));
    std::optional<double> n8 = LargestExponent(UniformTable(m, 3));
    ASSERT_TRUE(n8.has_value());
    EXPECT_GT(*n8, *n);
    prev = *n;
  }
}

// A + B = 1 forces max(|A|, |B|) >= 1/2, so a range below 1/2 admits nothing: d2,d2 has
// K = 0.5 * 0.5^2 = 1/8 and range 8^(-1/2) = 0.354.
TEST(PowRange, NoExponentFitsATinyRange) {
  MultiplierTable t = Parse("d2,d2");
  EXPECT_NEAR(AbRange(t), 1 / std::sqrt(8.0), 1e-15);
  EXPECT_FALSE(LargestExponent(t).has_value());
}

// Register peaks, K_i / K^(2^i/m):
//   x4,x4:      4/8 = 0.5 after the mad, 64/64 = 1 at the end -> 1
//   x4,d2:      K = 0.5 * 16 = 8, the mad reaches 4 / sqrt(8) = sqrt(2) (over the _sat clamp)
//   x2,x4,x4:   K = 4 * (4 * 2^2)^2 = 1024, mad 2 / 1024^(1/4) = 0.354, then 16 / 32 = 0.5, 1
//   none,x4,d2: K = 0.5 * (4 * 1)^2 = 8, mad 1 / 8^(1/4) = 0.595, then 4 / 8^(1/2) = 1.414
TEST(PowRange, IntermediatePeaks) {
  EXPECT_DOUBLE_EQ(PeakIntermediate(Parse("x4,x4")), 1.0);
  EXPECT_DOUBLE_EQ(MadPeak(Parse("x4,x4")), 0.5);
  EXPECT_DOUBLE_EQ(MadPeak(Parse("x4,d2")), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(PeakIntermediate(Parse("x4,d2")), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(MadPeak(Parse("x2,x4,x4")), 2 / std::pow(1024.0, 0.25));
  EXPECT_DOUBLE_EQ(PeakIntermediate(Parse("x2,x4,x4")), 1.0);
  EXPECT_DOUBLE_EQ(MadPeak(Parse("none,x4,d2")), 1 / std::pow(8.0, 0.25));
  EXPECT_DOUBLE_EQ(PeakIntermediate(Parse("none,x4,d2")), std::sqrt(2.0));
  for (int m = 1; m <= kMaxM; m *= 2) EXPECT_DOUBLE_EQ(PeakIntermediate(DefaultTable(m)), 1.0);
}

}  // namespace
}  // namespace ps1x::pow
