// The equal-ripple fit of the non-integer power function (ShaderX, "A Non-Integer Power
// Function on the Pixel Shader"):
//
//   x^n  ~  f(x) = max(A*x + B, 0)^m,   x in [0, 1], n > 1, m = 2^L
//
// with f(1) = 1 (A + B = 1) and one crossing point k in (0, 1) where f(k) = k^n, so
//
//   A(k) = (k^(n/m) - 1) / (k - 1),   B(k) = 1 - A(k).
//
// k is found by bisection so that the largest |f - x^n| left of k equals the largest one right
// of k (the minimax member of this one-parameter family). Everything is computed in double.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "frontend/support/result.h"

namespace ps1x::pow {

/// Largest m accepted: one `mad` and at most 7 squarings fill the 8 arithmetic slots of ps.1.x.
inline constexpr int kMaxM = 128;
/// Largest exponent accepted (the fit itself is stable far beyond what 8 bits can show).
inline constexpr double kMaxExponent = 1e6;

/// True for m = 1, 2, 4, ..., kMaxM.
bool IsValidM(int m);

/// log2(m) for a valid m: the number of squarings.
int SquaringsOf(int m);

/// f(x) = max(a*x + b, 0)^m.
double Approximation(double a, double b, int m, double x);

struct PowerFit {
  double n = 0;
  int m = 0;
  double a = 0;  ///< A
  double b = 0;  ///< B = 1 - A
  double k = 0;  ///< crossing point: f(k) = k^n
  /// 1 - 1/A clamped to [0, 1]: f(x) = 0 exactly for x below it (0 when A <= 1).
  double cutoff = 0;
  double max_error = 0;                ///< max over [0, 1] of |f(x) - x^n|
  std::array<double, 2> x_at_max{};    ///< peak position left of k, right of k
  std::array<double, 2> side_error{};  ///< peak |error| left of k, right of k
};

/// Fits (n, m). Fails (kInvalidInput) when n is not a finite number in (1, kMaxExponent] or
/// m is not a power of two in [1, kMaxM].
Result<PowerFit> FitPower(double n, int m);

/// Largest |f(x) - x^n| over [0, 1] for arbitrary (a, b), found by dense sampling refined by
/// golden-section search; returns the position in `x_at` when non-null. Used to check a fit
/// independently of the equal-ripple construction.
double MaxAbsError(double a, double b, int m, double n, double* x_at = nullptr);

}  // namespace ps1x::pow
