#include "runtime/pow/fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace ps1x::pow {
namespace {

PowerFit Fit(double n, int m) {
  Result<PowerFit> f = FitPower(n, m);
  EXPECT_TRUE(f.ok()) << (f ? "" : f.error().message);
  return f ? *f : PowerFit{};
}

// Signed error e(x) = f(x) - x^n.
double Err(const PowerFit& f, double x) {
  return Approximation(f.a, f.b, f.m, x) - std::pow(x, f.n);
}

bool AllFinite(const PowerFit& f) {
  for (double v : {f.a, f.b, f.k, f.cutoff, f.max_error, f.x_at_max[0], f.x_at_max[1],
                   f.side_error[0], f.side_error[1]})
    if (!std::isfinite(v)) return false;
  return true;
}

// The chapter's table: m = 2, n = 18 gives A = 6.645, B = -5.645, max error 0.063146.
// The chapter prints A to three decimals, so |A - 6.645| < 5e-4. Its error figure is a little
// above the exact equal-ripple optimum: evaluating the chapter's own rounded constants on a
// fine grid gives 0.063133, and the optimum (which rounds to A = 6.645) is lower still, so the
// printed 0.063146 is matched to 2e-5.
TEST(PowFit, ChapterValueM2N18) {
  PowerFit f = Fit(18, 2);
  EXPECT_NEAR(f.a, 6.645, 5e-4);
  EXPECT_NEAR(f.b, -5.645, 5e-4);
  EXPECT_DOUBLE_EQ(f.a + f.b, 1.0);
  EXPECT_NEAR(f.max_error, 0.063146, 2e-5);
  // The chapter's rounded constants are no better than the fit (the fit is the minimax of the
  // family), and their error is the chapter's figure to 2e-5.
  double rounded = MaxAbsError(6.645, -5.645, 2, 18);
  EXPECT_NEAR(rounded, 0.063146, 2e-5);
  EXPECT_GE(rounded, f.max_error - 1e-12);
}

// m = 4, n = 16: error about 0.0253 with two equal peaks near x = 0.84 and 0.97 and the zero
// (crossing) near 0.92. A follows from the crossing by hand: with k = 0.92,
// A = (k^(16/4) - 1) / (k - 1) = (0.71639 - 1) / (-0.08) = 3.545, and A moves by about
// 0.25 per 0.01 of k, so A lies in [3.4, 3.65] for k in [0.915, 0.925]. (The "A = 1.8" that
// a summary of the chapter quotes does not satisfy A = (k^4 - 1)/(k - 1) for any k near
// 0.92; the other figures do.)
TEST(PowFit, ChapterValueM4N16) {
  PowerFit f = Fit(16, 4);
  EXPECT_NEAR(f.max_error, 0.0253, 1e-4);
  EXPECT_NEAR(f.x_at_max[0], 0.84, 5e-3);
  EXPECT_NEAR(f.x_at_max[1], 0.97, 5e-3);
  EXPECT_NEAR(f.k, 0.92, 5e-3);
  EXPECT_GT(f.a, 3.4);
  EXPECT_LT(f.a, 3.65);
  EXPECT_NEAR(f.a, (std::pow(f.k, 4.0) - 1.0) / (f.k - 1.0), 1e-9);
}

const std::vector<std::pair<double, int>> kSweep = {
    {1.5, 1},   {1.5, 2},    {3, 2},    {7.3, 2},  {18, 2},    {16, 4},
    {33.3, 4},  {60, 8},     {100, 8},  {2.5, 16}, {200, 16},  {500, 32},
    {1000, 64}, {3000, 128}, {12.7, 1}, {1.01, 8}, {4096, 16}, {20, 128}};

// Equal ripple: the construction's defining property, the two side peaks agree to 1e-7.
TEST(PowFit, EqualRipple) {
  for (auto [n, m] : kSweep) {
    PowerFit f = Fit(n, m);
    EXPECT_NEAR(f.side_error[0], f.side_error[1], 1e-7) << "n=" << n << " m=" << m;
    EXPECT_LT(f.x_at_max[0], f.k) << "n=" << n << " m=" << m;
    EXPECT_GT(f.x_at_max[1], f.k) << "n=" << n << " m=" << m;
  }
}

// The reported maximum error and peaks are what an independent dense scan of |f - x^n| over
// [0, 1] finds; the peak positions carry that error.
TEST(PowFit, MaxErrorMatchesIndependentScan) {
  for (auto [n, m] : kSweep) {
    PowerFit f = Fit(n, m);
    EXPECT_NEAR(MaxAbsError(f.a, f.b, m, n), f.max_error, 1e-9) << "n=" << n << " m=" << m;
    EXPECT_NEAR(std::fabs(Err(f, f.x_at_max[0])), f.side_error[0], 1e-12);
    EXPECT_NEAR(std::fabs(Err(f, f.x_at_max[1])), f.side_error[1], 1e-12);
  }
}

// The fit crosses x^n at k, is exact at 1 (A + B = 1), and at an interior peak e'(x) = 0, i.e.
// f'(x) = A m (A x + B)^(m-1) equals n x^(n-1) (the sign-of-e' characterisation).
TEST(PowFit, CrossingAndStationaryPeaks) {
  for (auto [n, m] : kSweep) {
    PowerFit f = Fit(n, m);
    EXPECT_NEAR(Err(f, f.k), 0.0, 1e-12) << "n=" << n << " m=" << m;
    EXPECT_NEAR(Err(f, 1.0), 0.0, 1e-12);
    for (double x : f.x_at_max) {
      if (x <= f.cutoff || x <= 0.0 || x >= 1.0) continue;
      double slope_f = f.a * m * std::pow(f.a * x + f.b, m - 1);
      double slope_p = n * std::pow(x, n - 1);
      EXPECT_NEAR(slope_f, slope_p, 1e-5 * std::max(1.0, slope_p)) << "n=" << n << " m=" << m;
    }
  }
}

// Numerical edge points: f(1) = 1 exactly, x = 0 gives max(B, 0)^m (0 once B < 0, i.e.
// n > m), 1 - 1/255 (the top 8-bit code below 1) has an error within the maximum, every
// x below the cut-off 1 - 1/A gives exactly 0, and f is positive above it.
TEST(PowFit, EdgePoints) {
  for (auto [n, m] : kSweep) {
    PowerFit f = Fit(n, m);
    EXPECT_NEAR(Approximation(f.a, f.b, m, 1.0), 1.0, 1e-12);
    if (f.b > 0)
      EXPECT_NEAR(Approximation(f.a, f.b, m, 0.0), std::pow(f.b, m), 1e-15);
    else
      EXPECT_EQ(Approximation(f.a, f.b, m, 0.0), 0.0);
    double e = std::fabs(Err(f, 1.0 - 1.0 / 255.0));
    EXPECT_TRUE(std::isfinite(e));
    EXPECT_LE(e, f.max_error + 1e-12);
    if (f.a > 1.0) {
      EXPECT_DOUBLE_EQ(f.cutoff, 1.0 - 1.0 / f.a);
      for (int i = 0; i < 100; ++i) {
        double x = f.cutoff * i / 100.0;
        EXPECT_EQ(Approximation(f.a, f.b, m, x), 0.0) << "n=" << n << " m=" << m << " x=" << x;
      }
      // Half-way between the cut-off and 1, A x + B = 1 - A (1 - x) = 1 - 1/2, so f = 2^-m.
      double half = f.cutoff + 0.5 * (1 - f.cutoff);
      EXPECT_NEAR(Approximation(f.a, f.b, m, half), std::exp2(-m), 1e-12 * std::exp2(-m));
    }
  }
}

// n = m is represented exactly: A = 1, B = 0 and zero error.
TEST(PowFit, ExactWhenNEqualsM) {
  for (int m : {2, 4, 16}) {
    PowerFit f = Fit(m, m);
    EXPECT_NEAR(f.a, 1.0, 1e-9);
    EXPECT_NEAR(f.max_error, 0.0, 1e-12);
  }
}

// n just above 1: everything finite. With m = 1 the fit is the line A x + B ~ x^n, whose error
// vanishes as n -> 1: |x^n - x| <= (n - 1) max |x ln x| = (n - 1)/e, so below 1e-8 here.
TEST(PowFit, ExponentJustAboveOne) {
  for (int m : {1, 2, 8, 128}) {
    PowerFit f = Fit(1.0 + 1e-9, m);
    EXPECT_TRUE(AllFinite(f)) << "m=" << m;
    EXPECT_DOUBLE_EQ(f.a + f.b, 1.0);
    EXPECT_GT(f.k, 0.0);
    EXPECT_LT(f.k, 1.0);
  }
  EXPECT_LT(Fit(1.0 + 1e-9, 1).max_error, 1e-8);
}

// Large exponents: m = 32, n = 500 and the extremes of the accepted range stay finite, with
// k inside (0, 1) and close to 1, and the error bounded by the m = 1 saturation level
// (0.15 > the n -> infinity limit of the m = 1 error, about 0.1437 at n = 1e6).
TEST(PowFit, LargeExponents) {
  PowerFit f = Fit(500, 32);
  EXPECT_TRUE(AllFinite(f));
  EXPECT_GT(f.k, 0.99);
  EXPECT_LT(f.k, 1.0);
  EXPECT_LT(f.max_error, 0.01);
  EXPECT_NEAR(f.side_error[0], f.side_error[1], 1e-7);
  for (int m : {1, 2, 32, 128}) {
    PowerFit g = Fit(kMaxExponent, m);
    EXPECT_TRUE(AllFinite(g)) << "m=" << m;
    EXPECT_LT(g.max_error, 0.15);
    EXPECT_NEAR(g.side_error[0], g.side_error[1], 1e-7) << "m=" << m;
  }
}

// The chapter's trends: for fixed m the error grows with n and saturates; each doubling of m
// roughly halves the worst-case error (checked while m is well below n).
TEST(PowFit, ErrorTrends) {
  double prev = 0;
  for (double n : {3.0, 5.0, 10.0, 20.0, 50.0, 100.0, 1000.0, 10000.0}) {
    double e = Fit(n, 2).max_error;
    EXPECT_GT(e, prev) << "n=" << n;
    EXPECT_LT(e, 0.075);
    prev = e;
  }
  for (int m = 1; m <= 32; m *= 2) {
    double ratio = Fit(256, m).max_error / Fit(256, 2 * m).max_error;
    EXPECT_GT(ratio, 1.8) << "m=" << m;
    EXPECT_LT(ratio, 2.5) << "m=" << m;
  }
}

// Invalid requests are refused with a message, never NaN.
TEST(PowFit, RejectsInvalidArguments) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double n : {1.0, 0.5, -3.0, 0.0, nan, inf, 2 * kMaxExponent}) {
    Result<PowerFit> f = FitPower(n, 2);
    ASSERT_FALSE(f.ok()) << n;
    EXPECT_EQ(f.error().kind, ErrorKind::kInvalidInput);
    EXPECT_NE(f.error().message.find("exponent"), std::string::npos);
  }
  for (int m : {0, 3, 6, -2, 256}) {
    Result<PowerFit> f = FitPower(10, m);
    ASSERT_FALSE(f.ok()) << m;
    EXPECT_NE(f.error().message.find("power of two"), std::string::npos);
  }
}

}  // namespace
}  // namespace ps1x::pow
