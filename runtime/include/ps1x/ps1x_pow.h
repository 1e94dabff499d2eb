// ps1x power-function toolkit: the non-integer power function of ps.1.x,
//
//   x^n  ~  f(x) = max(A x + B, 0)^m,   x in [0, 1], n > 1, m = 2^L,
//
// computed by one `mad` and L squarings (docs/power-function.md): the equal-ripple fit of A and
// B, the multiplier tables (the result modifiers that let constants in [-1, 1] stand for the
// larger A and B), the emission of a complete ps.1.x program, and constants tuned to a
// precision model by measuring programs on the reference interpreter. `ps1x pow` is built on
// this header. Part of the `runtime` component (ps1x::ps1x); the rules of
// <ps1x/ps1x_compile.h> hold here too (nothing throws, only the C++ standard library is
// included, every function is re-entrant).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ps1x_compile.h"

namespace ps1x {

/// Largest m: one `mad` and at most 7 squarings fill the 8 arithmetic slots of ps.1.x.
inline constexpr int kMaxPowerM = 128;
/// Largest exponent a fit accepts.
inline constexpr double kMaxPowerExponent = 1e6;

/// The outcome of a power-function call.
enum class PowerStatus : uint8_t {
  kOk,
  kInvalidRequest,  ///< a malformed or out-of-range argument (the message names it)
  kDoesNotFit,      ///< the exponent or the chain does not fit the multiplier table or slots
  kInternal,        ///< ps1x failed (out of memory, or an emitted program that does not run)
};

/// True for m = 1, 2, 4, ..., kMaxPowerM.
PS1X_API bool IsValidPowerM(int m) noexcept;
/// log2(m), the number of squarings, for a valid m; else -1.
PS1X_API int PowerSquarings(int m) noexcept;

/// "ps.1.1", "ps_1_1" or "1.1" (any case) to a version code 10..14; nullopt otherwise.
PS1X_API std::optional<int> ParseShaderVersion(std::string_view text) noexcept;

// ---------------------------------------------------------------------------------------------
// The fit

/// The equal-ripple member of the family: A + B = 1 (f(1) = 1) and one crossing point k in
/// (0, 1) where f(k) = k^n, chosen so that the largest |f - x^n| left of k equals the largest
/// one right of k. Computed in double.
struct PowerFit {
  double n = 0;
  int m = 0;
  double a = 0;  ///< A = (k^(n/m) - 1) / (k - 1)
  double b = 0;  ///< B = 1 - A
  double k = 0;  ///< the crossing point
  /// 1 - 1/A clamped to [0, 1]: f(x) = 0 exactly below it (0 when A <= 1).
  double cutoff = 0;
  double max_error = 0;                ///< max over [0, 1] of |f(x) - x^n|
  std::array<double, 2> x_at_max{};    ///< the peak positions left of k and right of k
  std::array<double, 2> side_error{};  ///< the peak |error| left of k and right of k
};

struct PowerFitResult {
  PowerStatus status = PowerStatus::kOk;
  std::string error;  ///< one sentence when status is not kOk
  PowerFit fit;

  bool ok() const { return status == PowerStatus::kOk; }
};

/// Fits (n, m). kInvalidRequest when n is not a finite number in (1, kMaxPowerExponent] or m
/// is not valid (IsValidPowerM).
PS1X_API PowerFitResult FitPower(double n, int m) noexcept;

// ---------------------------------------------------------------------------------------------
// Multiplier tables

/// One result modifier per instruction, the `mad` first, then the L squarings, each a
/// power-of-two shift: -3 (_d8), -2 (_d4), -1 (_d2), 0 (none), 1 (_x2), 2 (_x4), 3 (_x8).
/// The shader computes r = M_0 (A'x + B'), then r = M_i r r, so r = K (A'x + B')^m with
/// K_0 = M_0, K_i = M_i K_(i-1)^2, K = K_L, and A' = A / K^(1/m), B' = B / K^(1/m). A valid
/// table has 1 to 8 entries (m = 2^(entries - 1)), each from -3 to 3.
struct MultiplierTable {
  std::vector<int> shifts;

  bool operator==(const MultiplierTable&) const = default;
};

/// The m of a table: 2^(entries - 1), or 0 when it has no entry or more than 8.
PS1X_API int MultiplierTableM(const MultiplierTable& table) noexcept;

/// "x4,x4,x4" (a 0 shift prints as "none").
PS1X_API std::string MultiplierTableText(const MultiplierTable& table) noexcept;

/// The default table of m: _x4 on every instruction (empty for an invalid m).
PS1X_API MultiplierTable DefaultMultiplierTable(int m) noexcept;

struct MultiplierTableResult {
  PowerStatus status = PowerStatus::kOk;
  std::string error;
  MultiplierTable table;

  bool ok() const { return status == PowerStatus::kOk; }
};

/// Parses "x4,x4,x4": 1 to 8 entries none|x1|x2|x4|x8|d2|d4|d8 (an optional leading '_', any
/// case). With a version code 10..13, x8, d4 and d8 (ps.1.4 only) are rejected; 0 accepts
/// every modifier. kInvalidRequest with a sentence naming the entry otherwise.
PS1X_API MultiplierTableResult ParseMultiplierTable(std::string_view list,
                                                    int version_code = 0) noexcept;

/// What a table admits.
struct MultiplierRange {
  PowerStatus status = PowerStatus::kOk;
  std::string error;  ///< kInvalidRequest for a table that is not valid
  int m = 0;
  double factor = 0;    ///< K
  double ab_range = 0;  ///< K^(1/m): the largest |A| and |B| constants in [-1, 1] reach
  /// The largest n > 1 whose fit's A and B are within ab_range (relative precision 1e-9,
  /// at most kMaxPowerExponent), or nullopt when none is.
  std::optional<double> max_n;
  /// The largest value a register of the chain holds for x in [0, 1] when A + B = 1:
  /// max over i of K_i / K^(2^i / m). Above 1 the chain leaves the ps.1.0-1.3 register range.
  double peak_intermediate = 0;
  double mad_peak = 0;  ///< K_0 / K^(1/m), the `mad` alone; above 1 `_sat` clamps it

  bool ok() const { return status == PowerStatus::kOk; }
};

PS1X_API MultiplierRange DescribeMultiplierTable(const MultiplierTable& table) noexcept;

// ---------------------------------------------------------------------------------------------
// Emitting a program

/// A source register of the emitted program: v0-v1, or t0-t3 (t0-t5 in ps.1.4) standing for
/// the texture sampled in that stage, with at most one replicate selector.
struct PowerOperand {
  char file = 't';   ///< 't' or 'v'
  int index = 0;     ///< the register number
  char channel = 0;  ///< 0 (all four channels), or 'r', 'g', 'b', 'a'

  bool operator==(const PowerOperand&) const = default;
};

struct PowerOperandResult {
  PowerStatus status = PowerStatus::kOk;
  std::string error;
  PowerOperand operand;

  bool ok() const { return status == PowerStatus::kOk; }
};

/// Parses "t0", "v1.a", "t2.w" (xyzw letters stand for rgba) for a version code 10..14.
/// Selectors .r and .g (and .b) need ps.1.4. kInvalidRequest otherwise.
PS1X_API PowerOperandResult ParsePowerOperand(std::string_view text, int version_code) noexcept;

/// "t0", "v1.a".
PS1X_API std::string PowerOperandText(const PowerOperand& operand) noexcept;

struct PowerShaderRequest {
  int version_code = 11;  ///< 10..14
  int m = 4;
  std::optional<double> n;  ///< the constant exponent; required unless per_pixel is set
  PowerOperand input;       ///< x
  /// Where A' comes from, for a per-pixel exponent: the program then computes
  /// K^(-1/m) - A' (1 - x), which equals A'x + B' since A + B = 1.
  std::optional<PowerOperand> per_pixel;
  std::optional<MultiplierTable> table;  ///< default: _x4 on every instruction
  /// The constant variant's A' and B' to write instead of the fit's (constants tuned to a
  /// quantized model); n is still required.
  std::optional<std::array<double, 2>> constants;
};

struct PowerShader {
  PowerStatus status = PowerStatus::kOk;
  std::string error;  ///< one sentence, with what would admit the exponent for kDoesNotFit
  std::string text;   ///< the ps.1.x program, ending in a newline
  MultiplierTable table;
  double ab_range = 0;          ///< K^(1/m)
  std::optional<PowerFit> fit;  ///< present when n was given
  double a_prime = 0;           ///< A' as written (constant variant), or for n (per-pixel)
  double b_prime = 0;           ///< B' as written (constant variant)
  double constant = 0;          ///< per-pixel: K^(-1/m) as written
  int arith_slots = 0;
  int texture_slots = 0;

  bool ok() const { return status == PowerStatus::kOk; }
};

/// Builds the program. kInvalidRequest for inconsistent or unsupported arguments (a version
/// outside 10..14, an invalid m, a table whose length is not log2(m) + 1 or that uses a
/// modifier the version lacks, neither n nor per_pixel); kDoesNotFit when the exponent or the
/// chain does not fit the table or the version's slots and register range.
PS1X_API PowerShader EmitPowerShader(const PowerShaderRequest& request) noexcept;

// ---------------------------------------------------------------------------------------------
// Constants tuned to a precision model

struct PowerOptimizeRequest {
  double n = 0;
  int m = 4;
  int version_code = 11;
  std::string precision = "default";     ///< a profile name or custom list (NumericProfile)
  std::optional<MultiplierTable> table;  ///< the starting table (default: all _x4)
  int window = 6;                        ///< grid steps searched on each side, 0..64
};

/// One set of constants and the error measured on the reference interpreter over the 256
/// input codes x = c / 255.
struct PowerCandidate {
  MultiplierTable table;
  double a_prime = 0;         ///< as written in the `def`
  double b_prime = 0;         ///< as written in the `def`
  double measured_error = 0;  ///< max over c of |r0(c / 255) - (c / 255)^n|
  int worst_code = 0;         ///< the input code c where it occurs
};

struct PowerOptimizeResult {
  PowerStatus status = PowerStatus::kOk;
  std::string error;
  PowerFit fit;            ///< the real-number fit (its max_error is over continuous x)
  NumericProfile numeric;  ///< the resolved model
  std::string precision;   ///< its canonical text ("fixed8", "range=8,step=1/4096,...")
  double grid_step = 0;    ///< spacing of the constants searched
  PowerCandidate emitted;  ///< the real-number constants, as EmitPowerShader writes them
  PowerCandidate best;     ///< the best constants and table found
  int programs_run = 0;    ///< programs measured
  std::string best_text;   ///< the best program (x = v0)

  bool ok() const { return status == PowerStatus::kOk; }
};

/// Searches the precision's constant grid around the real-number A' and B', on the starting
/// table, every uniform table of the version and every table one entry away from the start,
/// for the program with the smallest measured maximum error. kInvalidRequest for a bad n, m,
/// version, precision, window or table; kDoesNotFit when the starting table admits no program.
PS1X_API PowerOptimizeResult OptimizePowerConstants(const PowerOptimizeRequest& request) noexcept;

}  // namespace ps1x
