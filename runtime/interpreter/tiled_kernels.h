// The kernels of the tiled executor: each runs one step of one instruction over a whole tile
// of kTile pixels, as a plain loop over float arrays calling the inline functions of
// semantics.h, which the compiler turns into SIMD code (no intrinsics, no fast-math, no
// contraction: a vectorized loop computes each lane with the same IEEE operations in the same
// order as the scalar code, docs/interpreter.md). Which kernel runs is decided once per
// program, from the opcode, the source modifiers, the write mask and the result pipeline, and
// the table is compiled twice: for the baseline instruction set and, on x86-64, for AVX2
// (without FMA), chosen at run time.
#pragma once

#include <bit>
#include <cstdint>

#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"

namespace ps1x::interp::tiled {

/// Pixels per tile. Every kernel runs over all kTile lanes (those past the image's end in the
/// last tile compute values nobody reads).
inline constexpr int kTile = 256;

/// The per-channel arithmetic operations (dp3, dp4 and bem have kernels of their own).
enum class Op : uint8_t { kMov, kAdd, kSub, kMul, kMad, kLrp, kCmp, kCnd };
inline constexpr int kNumOps = 8;
inline constexpr int kNumSrcMods = 11;  // ir::SrcMod kNone .. kDw

/// The quantization a Finish kernel applies: none, Round by one of the rules (1 + int(Rounding)),
/// or kEvenBounded: round half to even by RoundEvenBounded, for a pipeline whose _sat or range
/// clamp bounds every product v * scale to |v * scale| <= kBoundedRoundLimit and to codes whose
/// product with the step's high part is exact (sem::ExactHiProductLimit; the AVX2 kernels then
/// dequantize with one fused multiply-add).
inline constexpr int kEvenBounded = 5;
inline constexpr int kNumQuantizers = 6;
/// The sides of the range clamp a result pipeline runs (a bit each).
inline constexpr int kClampNone = 0;
inline constexpr int kClampBelow = 1;  ///< Max(x, range_min)
inline constexpr int kClampAbove = 2;  ///< Min(x, range_max)
inline constexpr int kClampBoth = 3;   ///< Clamp(x, range_min, range_max)
inline constexpr int kNumClampSides = 4;

/// 2^22: the largest |v| for which RoundEvenBounded(v) is sem::RoundEven(v).
inline constexpr float kBoundedRoundLimit = 4194304.0f;

/// sem::RoundEven(v), bit for bit, for every float |v| <= 2^22 (not NaN), in fewer operations.
/// With C = 1.5 * 2^23, v + C lies in [2^23, 2^24], where the floats are the integers, so the
/// sum rounds v to the nearest integer, ties to the even one (C is even, so the parity of the
/// sum is that of the integer); subtracting C is then exact (Sterbenz: C/2 <= v + C <= 2C) and
/// gives roundEven(v) with the sign of zero lost (+0). RoundEven keeps the sign of v (-0.3 ->
/// -0, -0 -> -0): OR-ing v's sign bit back restores it, and changes nothing else, because a
/// nonzero result already has v's sign.
inline float RoundEvenBounded(float v) {
  constexpr float kC = 12582912.0f;  // 1.5 * 2^23
  const float r = (v + kC) - kC;
  return std::bit_cast<float>(std::bit_cast<uint32_t>(r) |
                              (std::bit_cast<uint32_t>(v) & 0x80000000u));
}

/// The parameters of the result pipeline (semantics.h RESULT PIPELINE) and of Quantize.
struct FinishParams {
  float shift = 1;  ///< 2^shift
  float lo = 0, hi = 0;
  /// _sat's bounds, as data rather than constants: with the constants 0 and 1 the compiler
  /// turns Clamp's max and min into compares and selects, with these one vmaxps and vminps.
  float sat_lo = 0, sat_hi = 1;
  float scale = 0;
  float step_hi = 0, step_lo = 0;
};

using ModKernel = void (*)(const float* in, float* out);
using OpKernel = void (*)(const float* a, const float* b, const float* c, float* out);
/// a[0..3], b[0..3]: the channels of the two sources; writes one channel.
using DotKernel = void (*)(const float* const* a, const float* const* b, float* out);
/// bem: out0, out1 from s0.rg, s1.rg and the 2x2 matrix m.
using BemKernel = void (*)(const float* const* a, const float* const* b, const float* m,
                           float* out0, float* out1);
/// x = Store(Saturate?(x * 2^shift?)) in place, each part as the template says.
using FinishKernel = void (*)(float* x, const FinishParams& p);
/// OpKernel then FinishKernel, in one pass over the tile.
using FusedKernel = void (*)(const float* a, const float* b, const float* c, float* out,
                             const FinishParams& p);
/// The UNORM8 code of each lane of `x`, or of `clear` where `discarded`.
using OutputKernel = void (*)(const float* x, const uint8_t* discarded, float clear, float* color,
                              uint8_t* code);

/// A full tile of Float4 values into four channel arrays.
using GatherKernel = void (*)(const float* aos, float* x, float* y, float* z, float* w);
/// One channel of a gradient input over a full tile within one row: out[i] = col[i] + row
/// (tiled_inputs.h).
using GradientKernel = void (*)(const float* col, float row, float* out);
/// GradientKernel followed by a FinishKernel, in one pass.
using GradientFinishKernel = void (*)(const float* col, float row, float* out,
                                      const FinishParams& p);
/// GradientFinishKernel with the terms' roles swapped: out[i] = finish(col + row[i]).
using GradientRowsKernel = void (*)(float col, const float* row, float* out, const FinishParams& p);
/// out[i] = sem::SampleCoordinate(in[i]) over a tile (tiled_fetch.h).
using CoordinateKernel = void (*)(const float* in, float* out);
/// OutputKernel for a full tile and all four channels, written as Float4 values (unless
/// `color` is null) and as codes, both interleaved by pixel.
using OutputTileKernel = void (*)(const float* const* r0, const uint8_t* discarded,
                                  const float* clear, float* color, uint8_t* code,
                                  const FinishParams& p);

struct KernelTable {
  ModKernel mods[kNumSrcMods];
  OpKernel ops[kNumOps];
  DotKernel dp3, dp4;
  BemKernel bem;
  // [shift][saturate][range clamp sides][quantizer]; kEvenBounded only where a _sat or the
  // range clamp (run, or proved idle) bounds the value.
  FinishKernel finish[2][2][kNumClampSides][kNumQuantizers];
  // [op][shift][saturate][range clamp sides][0: no quantization, 1: kEvenBounded], under the
  // same condition.
  FusedKernel fused[kNumOps][2][2][kNumClampSides][2];
  OutputKernel output;
  GatherKernel gather;
  GradientKernel gradient_tile;
  CoordinateKernel sample_coordinates;
  // A colour input's load (semantics.h: _sat, then the quantization) fused into the gradient
  // kernel: [0] without quantization, [1] with kEvenBounded.
  GradientFinishKernel gradient_color[2];
  GradientRowsKernel gradient_color_rows[2];
  OutputTileKernel output_tile;
};

const KernelTable& BaselineKernels();
/// The AVX2 kernels, or null where the build or the CPU has none.
const KernelTable* Avx2Kernels();

}  // namespace ps1x::interp::tiled
