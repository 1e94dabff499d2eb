// Arithmetic on integer codes: when an instruction of a quantized model can be computed from
// the codes k of its sources (each register value being Dequantize(k) = the float nearest to
// k / S, S the scale) and give, bit for bit, the register value semantics.h's float operations
// give.
//
// The argument. Let every source be a grid value and its modifier one of none, -, _bx2, 1 - r
// and _x2 (each maps code k to a whole code: 2k - S, S - k, 2k and their negations), and the
// result shift a multiply (x1 .. x8). Then, in exact arithmetic, the value of
//   mov, add, sub, cnd, cmp   is K / S for a whole number K (a sum or choice of codes), and of
//   mul, mad, lrp, dp3, dp4   is N / S^2 for a whole number N (products of codes, plus S times
//                             a code for mad's addend, (S - k) for lrp's 1 - f),
// so the code Round_even(S * value * 2^shift) the Store computes is, for the first kind, K
// times 2^shift itself, and for the second, N * 2^shift / S rounded, where S is odd: that
// quotient is never a tie (2^(shift+1) N - (2j + 1) S is odd, so it lies at least 1 / (2S)
// away from every j + 1/2). The float operations of semantics.h compute the value with an
// error that a bound on the sources' magnitudes limits (below); when that error, in code
// units, stays under the distance to the nearest rounding boundary (1/2 for the first kind,
// 1 / (2S) for the second), they round to the same code as the exact value, and so does any
// other evaluation that is accurate enough: codes multiplied and added as whole numbers below
// 2^24 (exact in float32), then one multiply by the float nearest to 1/S, whose error is far
// below 1 / (2S) for every code of the range. _sat and the range clamp commute with the
// rounding (their bounds are whole codes), and cnd's > 0.5 and cmp's >= 0 tests decide alike
// on K (2K - S is odd, so the value is never within 1 / (2S) of 0.5; K = 0 is an exact +-0).
//
// The error bound (value units, u = 2^-24, for magnitude bounds M and error bounds e): a grid
// value M u; -x as x; 2x: 2M, 2e; 1 - x: 1 + M, e + (1 + M) u; 2(x - 0.5): 2M + 1,
// 2(e + (M + 1/2) u); a product: Ma Mb, Ma eb + Mb ea + ea eb + Ma Mb u; a sum: Ma + Mb,
// ea + eb + (Ma + Mb) u; the shift multiplies both exactly; the clamps do not enlarge it; the
// product by S adds S min(M, R) u; the total is enlarged by 2^-10 for the second-order terms
// left out. An instruction runs on codes when that bound is below the distance above, every
// whole number it forms is below 2^24, and (a property of the model) the multiply by the float
// nearest to 1/S errs by less than half of 1 / (2S) over the range. _bias and the division shifts
// (_d2, _d4, _d8) make halves of codes, where ties exist: such instructions, and texture
// instructions, bem and any source not known to be a grid value, stay on values.
#pragma once

#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/semantics/value_analysis.h"

namespace ps1x::sem {

/// Whether the model admits arithmetic on codes at all: it clamps to its range and quantizes
/// every register write, rounding half to even, with an odd whole scale S whose grid values
/// (Dequantize) are the floats nearest to k / S for every code of the range, the range's
/// bounds whole codes, and (R S + 1) 2^-22 < 1 / (2S) for R the range's larger bound
/// (fixed8: S = 255, R = 1 or 8).
bool HasCodeDomain(const NumericModel& model);

/// The part of HasCodeDomain that is a property of the grid alone (every condition but the
/// quantization of register writes), which CheckGrid computes once per grid (GridFacts::codes).
bool GridAdmitsCodes(const NumericModel& model);

/// Whether arithmetic instruction `inst` runs on codes under `model`, given the facts of the
/// register components its sources read (before the modifier): raw[s][c] for source s and
/// result channel c (dp3/dp4 read channels 0-2 / 0-3 of every result channel). Every source
/// component read must be a bounded grid value.
bool RunsOnCodes(const ir::Instruction& inst, const ValueFacts (&raw)[3][4],
                 const NumericModel& model);

/// Whether the code of `op`'s result is a whole number before any rounding (mov, add, sub, cnd,
/// cmp) rather than N / S rounded (mul, mad, lrp, dp3, dp4).
bool CodeResultIsWhole(ir::Opcode op);

}  // namespace ps1x::sem
