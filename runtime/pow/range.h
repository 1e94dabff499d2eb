// Multiplier tables: the result modifiers that let ps.1.x constants in [-1, 1] stand for the
// much larger A and B of the fit.
//
// The shader computes r = M_0 * (A'x + B') (the `mad`), then r = M_i * r * r for i = 1..L, so
//
//   r = K * (A'x + B')^m,   K_0 = M_0,  K_i = M_i * K_(i-1)^2,  K = K_L,
//
// hence A' = A / K^(1/m), B' = B / K^(1/m), and the table admits a fit when |A|, |B| <= K^(1/m)
// (the "AB range"). With shifts s_i (M_i = 2^s_i): log2 K = sum_i s_i * 2^(L-i).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/pow/fit.h"

namespace ps1x::pow {

/// One result modifier per instruction, the `mad` first, then the L squarings. Each is a
/// power-of-two shift: -3 (_d8) ... +3 (_x8), 0 for no modifier.
struct MultiplierTable {
  std::vector<int> shifts;

  int m() const { return 1 << (static_cast<int>(shifts.size()) - 1); }
  /// "x4,x4,x4" (0 prints as "none").
  std::string ToString() const;
  bool operator==(const MultiplierTable&) const = default;
};

/// The same modifier on all log2(m) + 1 instructions.
MultiplierTable UniformTable(int m, int shift);

/// The table the chapter uses, and the default: `_x4` on every instruction.
inline MultiplierTable DefaultTable(int m) {
  return UniformTable(m, 2);
}

/// Largest shift a version allows (x4 up to ps.1.3, x8 in ps.1.4); version_code 10..14.
int MaxShift(int version_code);

/// Suffix of a shift as written in assembly: "" (0), "_x2", "_x4", "_x8", "_d2", "_d4", "_d8".
std::string_view ShiftSuffix(int shift);

/// Parses "x4,x4,x4" (entries none|x1|x2|x4|x8|d2|d4|d8, an optional leading '_', any case).
/// With a version_code, x8/d4/d8 are rejected below ps.1.4. The list has 1..8 entries
/// (the mad and up to 7 squarings; m = 2^(entries - 1)). On failure an
/// ErrorKind::kInvalidInput error.
Result<MultiplierTable> ParseMultiplierTable(std::string_view list,
                                             std::optional<int> version_code);

/// log2 K.
double Log2Factor(const MultiplierTable& t);
/// K.
double Factor(const MultiplierTable& t);
/// K^(1/m): the largest |A| and |B| the table can represent with constants in [-1, 1].
double AbRange(const MultiplierTable& t);

/// Largest value any register of the chain holds for x in [0, 1] when A + B = 1 and the fit's
/// A x + B <= 1: max over i of K_i / K^(2^i / m). It is 1 when no later instruction scales
/// down (e.g. all _x4); a value above 1 means the `mad` (saturated) or a squaring would leave
/// the register range of ps.1.0-1.3.
double PeakIntermediate(const MultiplierTable& t);
/// Same, for the `mad` result alone: K_0 / K^(1/m). Must not exceed 1 (the `_sat` clamp).
double MadPeak(const MultiplierTable& t);

/// True when the fit's |A| and |B| are within `ab_range`.
bool FitsRange(const PowerFit& fit, double ab_range);

/// The largest n > 1 whose optimal A and B fit the table (bisection on n, relative precision
/// 1e-9), or nullopt when not even n just above 1 fits. Capped at kMaxExponent.
std::optional<double> LargestExponent(const MultiplierTable& t);

}  // namespace ps1x::pow
