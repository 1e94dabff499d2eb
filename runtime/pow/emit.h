// Emission of a complete ps.1.x program that computes x^n with the power-function
// approximation, for a constant exponent (A', B' in `def` constants) or a per-pixel exponent
// (A' read from a texture or colour channel).
//
// Constant exponent (m = 4, _x4 on every instruction):
//
//   def c0, A', A', A', A'
//   def c1, B', B', B', B'
//   tex t0
//   mad_x4_sat r0, c0, t0, c1     ; 4 (A'x + B'), clamped at 0 below the cut-off
//   mul_x4 r0, r0, r0
//   mul_x4 r0, r0, r0
//
// Per-pixel exponent: since A + B = 1, B' = K^(-1/m) - A', so A'x + B' = K^(-1/m) - A'(1 - x):
//
//   def c0, s, s, s, s             ; s = K^(-1/m)
//   mad_x4_sat r0, -t1.a, 1-t0, c0
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "frontend/support/result.h"
#include "runtime/pow/fit.h"
#include "runtime/pow/range.h"

namespace ps1x::pow {

/// "ps.1.1", "ps_1_1" or "1.1" to a version code 10..14.
std::optional<int> ParseVersion(std::string_view text);

/// A source register of the emitted program: v0-v1 or t0-t3 (t0-t5 in ps.1.4), optionally
/// with one replicate selector. A t# operand means "the texture sampled in that stage".
struct Operand {
  char file = 't';  ///< 't' or 'v'
  int index = 0;
  char channel = 0;  ///< 0 (all four, per channel), or 'r', 'g', 'b', 'a'

  std::string ToString() const;
  bool operator==(const Operand&) const = default;
};

/// Parses "t0", "v1.a", "t2.w" (xyzw letters are accepted and printed as rgba). Selectors .r
/// and .g (and .b, which ps.1.1-1.3 allow only with an alpha-only destination) need ps.1.4.
/// On failure an ErrorKind::kInvalidInput error.
Result<Operand> ParseOperand(std::string_view text, int version_code);

struct EmitRequest {
  int version_code = 11;
  int m = 4;
  std::optional<double> n;               ///< required unless per_pixel is set
  Operand input;                         ///< x
  std::optional<Operand> per_pixel;      ///< where A' comes from, for a per-pixel exponent
  std::optional<MultiplierTable> table;  ///< default: _x4 on every instruction
  /// Constant variant: A' and B' to write instead of the fit's A/K^(1/m), B/K^(1/m) (for
  /// constants tuned to a quantized precision model). n is still required.
  std::optional<std::array<double, 2>> constants;
};

struct EmittedShader {
  std::string text;  ///< the program, ending in a newline
  MultiplierTable table;
  double ab_range = 0;          ///< K^(1/m)
  std::optional<PowerFit> fit;  ///< present when n was given
  double a_prime = 0;           ///< A' as written (constant variant), or for n (per-pixel)
  double b_prime = 0;           ///< B' as written (constant variant)
  double constant = 0;          ///< per-pixel: K^(-1/m) as written
  int arith_slots = 0;
  int texture_slots = 0;
};

/// Builds the program. On failure an error of kind ErrorKind::kInvalidRequest (inconsistent or
/// unsupported arguments) or ErrorKind::kLimit (the exponent or the chain does not fit the
/// multiplier table or the slots).
Result<EmittedShader> EmitPowerShader(const EmitRequest& request);

/// A constant as written in a `def`: 6 decimals, never outside [-1, 1] after rounding (a
/// ps.1.x constant is clamped to that range on load).
std::string FormatConstant(double v);

/// One sentence naming what would admit exponent n when the table `t` does not: a larger m
/// with the default table, or a stronger table of the version.
std::string SuggestFit(double n, const MultiplierTable& t, int version_code);

}  // namespace ps1x::pow
