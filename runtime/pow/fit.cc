#include "runtime/pow/fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ps1x::pow {
namespace {

// |f(x) - x^n| for one candidate (A, B).
struct Curve {
  double a, b, n;
  int m;
  double AbsError(double x) const { return std::fabs(Approximation(a, b, m, x) - std::pow(x, n)); }
};

struct Peak {
  double x = 0;
  double error = 0;
};

// Golden-section search for the maximum of |e| on [lo, hi], assuming one peak in the bracket.
Peak GoldenMax(const Curve& c, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double e1 = c.AbsError(x1), e2 = c.AbsError(x2);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
    if (e1 > e2) {
      hi = x2;
      x2 = x1;
      e2 = e1;
      x1 = hi - g * (hi - lo);
      e1 = c.AbsError(x1);
    } else {
      lo = x1;
      x1 = x2;
      e1 = e2;
      x2 = lo + g * (hi - lo);
      e2 = c.AbsError(x2);
    }
  }
  return e1 > e2 ? Peak{x1, e1} : Peak{x2, e2};
}

// Maximum of |e| on [lo, hi]: dense sampling (so a peak narrower than the interval is not
// missed), then golden-section refinement inside the bracket around the best sample. The
// endpoints are samples, so a maximum at an end (the cut-off, x = 0) is found exactly.
Peak IntervalMax(const Curve& c, double lo, double hi, int samples) {
  if (!(hi > lo)) return {lo, c.AbsError(lo)};
  Peak best{lo, c.AbsError(lo)};
  int best_i = 0;
  for (int i = 1; i <= samples; ++i) {
    double x = i == samples ? hi : lo + (hi - lo) * i / samples;
    double e = c.AbsError(x);
    if (e > best.error) {
      best = {x, e};
      best_i = i;
    }
  }
  double step = (hi - lo) / samples;
  double a = std::max(lo, lo + (best_i - 1) * step);
  double b = std::min(hi, lo + (best_i + 1) * step);
  Peak refined = GoldenMax(c, a, b);
  return refined.error > best.error ? refined : best;
}

constexpr int kSideSamples = 128;

struct Sides {
  double a = 0, b = 0, cutoff = 0;
  Peak left, right;
};

// A(k), B(k) and the peak error on each side of k. Left of the cut-off |e| = x^n grows with x,
// so the left maximum lies in [cutoff, k] (the cut-off included).
Sides Evaluate(double n, int m, double k) {
  Sides s;
  // k^(n/m) - 1 via expm1 keeps A accurate for k close to 1.
  s.a = std::expm1((n / m) * std::log(k)) / (k - 1.0);
  s.b = 1.0 - s.a;
  s.cutoff = s.a > 1.0 ? 1.0 - 1.0 / s.a : 0.0;
  Curve c{s.a, s.b, n, m};
  s.left = IntervalMax(c, std::min(s.cutoff, k), k, kSideSamples);
  s.right = IntervalMax(c, k, 1.0, kSideSamples);
  return s;
}

}  // namespace

bool IsValidM(int m) {
  return m >= 1 && m <= kMaxM && (m & (m - 1)) == 0;
}

int SquaringsOf(int m) {
  int l = 0;
  while ((1 << l) < m) ++l;
  return l;
}

double Approximation(double a, double b, int m, double x) {
  double t = a * x + b;
  if (!(t > 0.0)) return 0.0;
  for (int i = 1; i < m; i *= 2) t *= t;
  return t;
}

Result<PowerFit> FitPower(double n, int m) {
  if (!std::isfinite(n) || !(n > 1.0) || n > kMaxExponent) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the exponent must be a number greater than 1 and at most %g",
                  kMaxExponent);
    return Error{ErrorKind::kInvalidInput, buf};
  }
  if (!IsValidM(m)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "m must be a power of two from 1 to %d (got %d)", kMaxM, m);
    return Error{ErrorKind::kInvalidInput, buf};
  }

  // g(k) = left peak - right peak grows with k: a larger k widens the left side and narrows
  // the right one. Bisection on the sign of g; k stays strictly inside (0, 1).
  double lo = 0.0, hi = 1.0;
  Sides s;
  for (int i = 0; i < 200; ++i) {
    double k = 0.5 * (lo + hi);
    if (k <= lo || k >= hi) break;
    s = Evaluate(n, m, k);
    if (s.left.error < s.right.error)
      lo = k;
    else
      hi = k;
  }
  double k = 0.5 * (lo + hi);
  s = Evaluate(n, m, k);

  PowerFit fit;
  fit.n = n;
  fit.m = m;
  fit.a = s.a;
  fit.b = s.b;
  fit.k = k;
  fit.cutoff = s.cutoff;
  fit.x_at_max = {s.left.x, s.right.x};
  fit.side_error = {s.left.error, s.right.error};
  fit.max_error = std::max(s.left.error, s.right.error);
  return fit;
}

double MaxAbsError(double a, double b, int m, double n, double* x_at) {
  Curve c{a, b, n, m};
  Peak p = IntervalMax(c, 0.0, 1.0, 1 << 16);
  if (x_at) *x_at = p.x;
  return p.error;
}

}  // namespace ps1x::pow
