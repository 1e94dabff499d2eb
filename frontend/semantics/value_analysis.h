// Value analysis: what is known, before it runs, about every value a program computes under a
// NumericModel, and which steps of each register write (semantics.h Store: range clamp, then
// quantization) provably cannot change the value.
//
// Per register component the analysis tracks an interval [lo, hi], whether the value may be
// NaN, and whether it is known to lie on the quantization grid once clamped to the model's
// range, i.e. to be exactly Dequantize(k) for an integer code k (the form Quantize returns). It
// follows the float32 operations of semantics.h in their order: evaluated at the ends of the
// intervals with the same round-to-nearest operations, each monotone in each argument, the bounds
// enclose every result the executors can compute (the analysis is built with -ffp-contract=off, as
// they are).
//
// A write's clamp is dropped when the value's interval lies inside the range and it cannot be
// NaN (the clamp returns such a value unchanged); its quantization is dropped when the
// clamped value is on the grid (Quantize returns a grid value unchanged, GridFacts). Only -0 and +0
// may then differ, which no output shows (semantics.h: -0 is never visible). What the analysis
// cannot bound stays unknown and keeps the whole Store; texture instructions keep it, except the
// quantization of a fetch or texture coordinate the model already quantized, and the clamp of a
// fetch whose stage the draw's facts bound (DrawFacts: its texture's format, filter, border).
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"

namespace ps1x::sem {

/// What is known of one float value.
struct ValueFacts {
  float lo = 0;  ///< every value is in [lo, hi] ...
  float hi = 0;
  bool maybe_nan = true;  ///< ... or NaN, when this is set
  bool on_grid = false;   ///< the value clamped to the model's range is Dequantize(k)

  /// Nothing is known.
  static ValueFacts Unknown();
  /// Exactly `x` (on the grid when Quantize returns it unchanged under `m`).
  static ValueFacts Exactly(float x, const NumericModel& m);
  /// Any value in [lo, hi], never NaN.
  static ValueFacts Within(float lo, float hi, bool on_grid);
  bool operator==(const ValueFacts&) const = default;
};

/// The exhaustive facts about the grid of a model that the rules rely on, checked for every
/// code k in the model's range: Quantize(Dequantize(k)) == Dequantize(k) (the grid is a fixed
/// point of Quantize), Dequantize(-k) == -Dequantize(k) (negation stays on the grid),
/// Dequantize(k * 2^s) == Dequantize(k) * 2^s for s = 1..3 (so do _x2/_x4/_x8), and the bounds
/// of the clamps (the range, 0 and 1) are grid values. A model whose range holds more than
/// 2^18 codes, or that does not quantize, gets all false.
///
/// Two more facts, also exhaustive: `modifier[mod]`, that a source modifier maps every grid value
/// k of the range to the grid value of its code (_bx2: 2k - S, 1 - r: S - k, _bias: k - S/2 when
/// S/2 is a whole code, _x2: 2k, and their negations; S = scale), a result beyond the range lying
/// beyond its bound; and `addition`, that the float sum of two grid values of [-band, band] is
/// the grid value of the sum of their codes (or beyond the range's bound where that sum is):
/// with a step of a power of two (fixed12) every sum of grid values of the range is exact, else
/// band is the grid value nearest below 1 and every pair is checked when [-1, 1] holds at most
/// 1025 codes. In fixed8 (step 1/255) neither the modifiers nor the sums keep the grid bit for
/// bit (2 * (Dequantize(64) - 0.5) is an ULP away from Dequantize(-127)), and all are false.
struct GridFacts {
  bool fixed_point = false;
  bool negation = false;
  bool doubling = false;
  bool addition = false;
  float band = 0;                   ///< `addition` holds for grid values in [-band, band]
  std::array<bool, 11> modifier{};  ///< by ir::SrcMod
  bool codes = false;  ///< the grid admits arithmetic on codes (code_domain.h GridAdmitsCodes)
};
GridFacts CheckGrid(const NumericModel& model);

/// What each register write needs of its Store.
struct StorePlan {
  bool clamp = true;     ///< the range clamp can change the value
  bool quantize = true;  ///< the quantization can change the value
  bool codes = false;    ///< the instruction may run on integer codes (code_domain.h)
  /// Which side of the range clamp can change the value (both when `clamp` and the value is
  /// not known to be bounded; neither without `clamp`).
  bool clamp_below = true;
  bool clamp_above = true;
};

/// What a draw states about its textures and inputs.
///
/// `fetch`: per stage, an interval holding every value a fetch from it returns, after the
/// fetch's own quantization where the model quantizes fetches (semantics.h Fetched), and
/// whether a fetch may also return NaN. A stage left at [-inf, inf] is unknown.
///
/// `colors`, `texcoords`: inputs whose value is the same at every pixel of the draw, as the
/// shader reads them (before the colour load's saturation and quantization): v0 and v1, and
/// the texture coordinates TC(0)..TC(5). The analysis then knows v# exactly, and the result of
/// a `texcoord` or `texcrd` (without _dz/_dw) that reads a known coordinate.
struct DrawFacts {
  struct Range {
    float lo = -std::numeric_limits<float>::infinity();
    float hi = std::numeric_limits<float>::infinity();
    bool maybe_nan = false;  ///< a fetch may return NaN besides the values in [lo, hi]
  };
  using Value = std::array<float, 4>;
  std::array<Range, 6> fetch{};
  std::array<std::optional<Value>, 2> colors{};
  std::array<std::optional<Value>, 6> texcoords{};
};

/// One StorePlan per instruction of `program` (index = instruction index), for a program that
/// ir::Verify accepts at kExecutable. Instructions that write nothing, and every step the
/// model does not enable, get false. Texture instructions keep every enabled step, except
/// the quantization of a result the model quantized as it was fetched (or as a texcoord/texcrd
/// value) when the range clamp makes it a grid value, and the clamp sides of a fetch from a
/// stage that `facts` bound (the fetch then has the stage's interval).
std::vector<StorePlan> PlanStores(const ir::Program& program, const NumericModel& model,
                                  const DrawFacts& facts = {});

/// PlanStores and EndsOnOutputGrid from one walk over the program (what the GLSL writer needs).
struct ProgramPlan {
  std::vector<StorePlan> stores;
  bool output_on_grid = false;
};
ProgramPlan PlanProgram(const ir::Program& program, const NumericModel& model,
                        const DrawFacts& facts = {});

/// Whether r0 after the last instruction is, in every channel, a grid value of a model whose
/// scale is 255, so that Saturate(r0) is already Dequantize(code) of its UNORM8 code and the
/// output's own quantization (semantics.h OUTPUT) cannot change it.
bool EndsOnOutputGrid(const ir::Program& program, const NumericModel& model);

/// The facts of one arithmetic result component before its Store, for tests: instruction
/// `inst` with source facts `src[s][c]` (after swizzle and modifier, per channel c).
ValueFacts ResultFacts(const ir::Instruction& inst, const ValueFacts (&src)[3][4], int channel,
                       const GridFacts& grid);

/// The facts of a source component after its modifier (for tests).
ValueFacts ModifiedFacts(ValueFacts x, ir::SrcMod mod, const NumericModel& model,
                         const GridFacts& grid);

}  // namespace ps1x::sem
