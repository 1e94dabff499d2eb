// The kernel templates of tiled_kernels.h, included by kernels_baseline.cc and
// kernels_avx2.cc with PS1X_KERNEL_NS (the namespace) and PS1X_KERNEL_ATTR (the target
// attribute) defined. Each loop body is the scalar code of semantics.h; __restrict tells the
// compiler which arrays do not overlap, the fixed trip count kTile lets it vectorize without
// a remainder.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/tiled_fetch.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled::PS1X_KERNEL_NS {
namespace {

using ir::SrcMod;

template <SrcMod M>
PS1X_KERNEL_ATTR void Mod(const float* __restrict in, float* __restrict out) {
  for (int i = 0; i < kTile; ++i) out[i] = sem::ApplySrcMod(in[i], M);
}

template <Op O>
PS1X_KERNEL_ATTR inline float Apply(float a, float b, float c) {
  if constexpr (O == Op::kMov) return a;
  if constexpr (O == Op::kAdd) return a + b;
  if constexpr (O == Op::kSub) return a - b;
  if constexpr (O == Op::kMul) return a * b;
  if constexpr (O == Op::kMad) return sem::Mad(a, b, c);
  if constexpr (O == Op::kLrp) return sem::Lrp(a, b, c);
  if constexpr (O == Op::kCmp) return sem::Cmp(a, b, c);
  if constexpr (O == Op::kCnd) return sem::Cnd(a, b, c);
  return a;
}

template <Op O>
PS1X_KERNEL_ATTR void Arith(const float* __restrict a, const float* __restrict b,
                            const float* __restrict c, float* __restrict out) {
  for (int i = 0; i < kTile; ++i) out[i] = Apply<O>(a[i], b[i], c[i]);
}

PS1X_KERNEL_ATTR void Dp3(const float* const* a, const float* const* b, float* __restrict out) {
  const float* __restrict a0 = a[0];
  const float* __restrict a1 = a[1];
  const float* __restrict a2 = a[2];
  const float* __restrict b0 = b[0];
  const float* __restrict b1 = b[1];
  const float* __restrict b2 = b[2];
  for (int i = 0; i < kTile; ++i) out[i] = ((a0[i] * b0[i]) + (a1[i] * b1[i])) + (a2[i] * b2[i]);
}

PS1X_KERNEL_ATTR void Dp4(const float* const* a, const float* const* b, float* __restrict out) {
  const float* __restrict a0 = a[0];
  const float* __restrict a1 = a[1];
  const float* __restrict a2 = a[2];
  const float* __restrict a3 = a[3];
  const float* __restrict b0 = b[0];
  const float* __restrict b1 = b[1];
  const float* __restrict b2 = b[2];
  const float* __restrict b3 = b[3];
  for (int i = 0; i < kTile; ++i)
    out[i] = (((a0[i] * b0[i]) + (a1[i] * b1[i])) + (a2[i] * b2[i])) + (a3[i] * b3[i]);
}

PS1X_KERNEL_ATTR void Bem(const float* const* a, const float* const* b, const float* m,
                          float* __restrict out0, float* __restrict out1) {
  const float* __restrict a0 = a[0];
  const float* __restrict a1 = a[1];
  const float* __restrict b0 = b[0];
  const float* __restrict b1 = b[1];
  const float m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3];
  for (int i = 0; i < kTile; ++i) {
    out0[i] = sem::BumpOffset(a0[i], m0, b0[i], m2, b1[i]);
    out1[i] = sem::BumpOffset(a1[i], m1, b0[i], m3, b1[i]);
  }
}

// semantics.h RESULT PIPELINE after the operation: shift, _sat, then Store (range clamp,
// quantization), in that order; Q = 0 for none, kEvenBounded for RoundEvenBounded (where the
// plan has proved the bound), else 1 + the Rounding.
template <bool Shift, bool Sat, bool RangeClamp, int Q>
PS1X_KERNEL_ATTR inline float FinishValue(float v, const FinishParams& p) {
  if constexpr (Shift) v = v * p.shift;
  if constexpr (Sat) v = sem::Saturate(v);
  if constexpr (RangeClamp) v = sem::Clamp(v, p.lo, p.hi);
  if constexpr (Q == kEvenBounded)
    v = sem::Dequantize(RoundEvenBounded(v * p.scale), {p.step_hi, p.step_lo});
  else if constexpr (Q > 0)
    v = sem::Dequantize(sem::Round(v * p.scale, Rounding(Q - 1)), {p.step_hi, p.step_lo});
  return v;
}

template <bool Shift, bool Sat, bool RangeClamp, int Q>
PS1X_KERNEL_ATTR void Finish(float* __restrict x, const FinishParams& params) {
  const FinishParams p = params;  // a local copy the compiler knows no store can change
  for (int i = 0; i < kTile; ++i) x[i] = FinishValue<Shift, Sat, RangeClamp, Q>(x[i], p);
}

// Arith and Finish in one pass: each lane's operation, then its result pipeline.
template <Op O, bool Shift, bool Sat, bool RangeClamp, int Q>
PS1X_KERNEL_ATTR void ArithFinish(const float* __restrict a, const float* __restrict b,
                                  const float* __restrict c, float* __restrict out,
                                  const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i)
    out[i] = FinishValue<Shift, Sat, RangeClamp, Q>(Apply<O>(a[i], b[i], c[i]), p);
}

// sem::OutputUnorm8 for the output kernels: Saturate gives a value in [+0, 1] (never NaN or
// -0), so the product is in [0, 255], where RoundEven's absolute value, sign copy and range
// select are the identity and only (v + 2^23) - 2^23 is left: the same code in fewer
// operations.
PS1X_KERNEL_ATTR inline uint8_t Unorm8(float x) {
  constexpr float kTwo23 = 8388608.0f;
  const float v = sem::Saturate(x) * 255.0f;
  return static_cast<uint8_t>((v + kTwo23) - kTwo23);
}

PS1X_KERNEL_ATTR void Output(const float* __restrict x, const uint8_t* __restrict discarded,
                             float clear, float* __restrict color, uint8_t* __restrict code) {
  for (int i = 0; i < kTile; ++i) {
    const float c = discarded[i] ? clear : x[i];
    color[i] = c;
    code[i] = Unorm8(c);
  }
}

// A full tile of Float4 values (AoS) into four channel arrays.
PS1X_KERNEL_ATTR void Gather(const float* __restrict aos, float* __restrict x,
                             float* __restrict y, float* __restrict z, float* __restrict w) {
  for (int i = 0; i < kTile; ++i) {
    x[i] = aos[4 * i];
    y[i] = aos[4 * i + 1];
    z[i] = aos[4 * i + 2];
    w[i] = aos[4 * i + 3];
  }
}

PS1X_KERNEL_ATTR void GradientTile(const float* __restrict col, float row,
                                   float* __restrict out) {
  for (int i = 0; i < kTile; ++i) out[i] = col[i] + row;
}

PS1X_KERNEL_ATTR void SampleCoordinateTile(const float* __restrict in, float* __restrict out) {
  for (int i = 0; i < kTile; ++i) out[i] = SampleCoordinateBits(in[i]);
}

// GradientTile, then Finish<false, true, false, Q> (a colour input's load), in one pass.
template <int Q>
PS1X_KERNEL_ATTR void GradientColorTile(const float* __restrict col, float row,
                                        float* __restrict out, const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i) out[i] = FinishValue<false, true, false, Q>(col[i] + row, p);
}

// GradientColorTile along a column: one col term, a tile of row terms (the same sum col + row).
template <int Q>
PS1X_KERNEL_ATTR void GradientColorRows(float col, const float* __restrict row,
                                        float* __restrict out, const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i) out[i] = FinishValue<false, true, false, Q>(col + row[i], p);
}

// The output of a full tile straight into the image's arrays: r0 (or the clear colour where
// discarded) as Float4 values and as UNORM8 codes, in one pass over the pixels that reads the
// four channel arrays and stores each pixel's values and codes contiguously. Color: write the Float4 values; Discards: some lane of the tile is discarded (without one,
// the values are r0's own arrays and no clear-colour select runs). The codes of a pixel are
// computed as 32-bit lanes and stored as one word (the byte of channel ch at offset ch).
template <bool Color, bool Discards>
PS1X_KERNEL_ATTR void OutputTileOf(const float* const* r0, const uint8_t* __restrict discarded,
                                   const float* clear, float* __restrict color,
                                   uint8_t* __restrict code) {
  const float* __restrict x0 = r0[0];
  const float* __restrict x1 = r0[1];
  const float* __restrict x2 = r0[2];
  const float* __restrict x3 = r0[3];
  const float c0 = clear[0], c1 = clear[1], c2 = clear[2], c3 = clear[3];
  constexpr bool kLittle = std::endian::native == std::endian::little;
  constexpr int kS0 = kLittle ? 0 : 24, kS1 = kLittle ? 8 : 16, kS2 = kLittle ? 16 : 8,
                kS3 = kLittle ? 24 : 0;
  for (int i = 0; i < kTile; ++i) {
    float f0 = x0[i], f1 = x1[i], f2 = x2[i], f3 = x3[i];
    if constexpr (Discards) {
      const bool d = discarded[i] != 0;
      f0 = d ? c0 : f0;
      f1 = d ? c1 : f1;
      f2 = d ? c2 : f2;
      f3 = d ? c3 : f3;
    }
    if constexpr (Color) {
      color[4 * i] = f0;
      color[4 * i + 1] = f1;
      color[4 * i + 2] = f2;
      color[4 * i + 3] = f3;
    }
    const uint32_t word = uint32_t(Unorm8(f0)) << kS0 | uint32_t(Unorm8(f1)) << kS1 |
                          uint32_t(Unorm8(f2)) << kS2 | uint32_t(Unorm8(f3)) << kS3;
    std::memcpy(code + 4 * i, &word, sizeof(word));
  }
}

PS1X_KERNEL_ATTR void OutputTile(const float* const* r0, const uint8_t* __restrict discarded,
                                 const float* clear, float* __restrict color,
                                 uint8_t* __restrict code) {
  uint8_t any_discarded = 0;
  for (int i = 0; i < kTile; ++i) any_discarded |= discarded[i];
  if (color)
    (any_discarded ? OutputTileOf<true, true> : OutputTileOf<true, false>)(r0, discarded, clear,
                                                                           color, code);
  else
    (any_discarded ? OutputTileOf<false, true> : OutputTileOf<false, false>)(r0, discarded, clear,
                                                                             color, code);
}

template <bool Shift, bool Sat, bool RangeClamp>
void FillFinish(FinishKernel (&f)[kNumQuantizers]) {
  f[0] = &Finish<Shift, Sat, RangeClamp, 0>;
  f[1] = &Finish<Shift, Sat, RangeClamp, 1>;
  f[2] = &Finish<Shift, Sat, RangeClamp, 2>;
  f[3] = &Finish<Shift, Sat, RangeClamp, 3>;
  f[4] = &Finish<Shift, Sat, RangeClamp, 4>;
  // Only a _sat or a range clamp bounds the value; without either the general rounding runs.
  if constexpr (Sat || RangeClamp)
    f[kEvenBounded] = &Finish<Shift, Sat, RangeClamp, kEvenBounded>;
  else
    f[kEvenBounded] = f[1 + int(Rounding::kNearestEven)];
}

// fused[shift][sat][clamp][q] for one operation: q = 0 no quantization, 1 kEvenBounded
// (null without _sat and range clamp, where nothing bounds the value).
template <Op O, int Index>
void SetFused(FusedKernel (&f)[2][2][2][2]) {
  constexpr bool kShift = Index & 8, kSat = Index & 4, kClamp = Index & 2, kQuantize = Index & 1;
  if constexpr (kQuantize && !kSat && !kClamp)
    f[kShift][kSat][kClamp][kQuantize] = nullptr;
  else
    f[kShift][kSat][kClamp][kQuantize] =
        &ArithFinish<O, kShift, kSat, kClamp, kQuantize ? kEvenBounded : 0>;
}

template <Op O, int... Index>
void FillFused(FusedKernel (&f)[2][2][2][2], std::integer_sequence<int, Index...>) {
  (SetFused<O, Index>(f), ...);
}

template <Op O>
void FillFused(KernelTable& t) {
  FillFused<O>(t.fused[int(O)], std::make_integer_sequence<int, 16>{});
}

KernelTable MakeTable() {
  KernelTable t{};
  t.mods[int(SrcMod::kNone)] = &Mod<SrcMod::kNone>;
  t.mods[int(SrcMod::kNeg)] = &Mod<SrcMod::kNeg>;
  t.mods[int(SrcMod::kBias)] = &Mod<SrcMod::kBias>;
  t.mods[int(SrcMod::kBiasNeg)] = &Mod<SrcMod::kBiasNeg>;
  t.mods[int(SrcMod::kBx2)] = &Mod<SrcMod::kBx2>;
  t.mods[int(SrcMod::kBx2Neg)] = &Mod<SrcMod::kBx2Neg>;
  t.mods[int(SrcMod::kComp)] = &Mod<SrcMod::kComp>;
  t.mods[int(SrcMod::kX2)] = &Mod<SrcMod::kX2>;
  t.mods[int(SrcMod::kX2Neg)] = &Mod<SrcMod::kX2Neg>;
  t.mods[int(SrcMod::kDz)] = &Mod<SrcMod::kDz>;
  t.mods[int(SrcMod::kDw)] = &Mod<SrcMod::kDw>;
  t.ops[int(Op::kMov)] = &Arith<Op::kMov>;
  t.ops[int(Op::kAdd)] = &Arith<Op::kAdd>;
  t.ops[int(Op::kSub)] = &Arith<Op::kSub>;
  t.ops[int(Op::kMul)] = &Arith<Op::kMul>;
  t.ops[int(Op::kMad)] = &Arith<Op::kMad>;
  t.ops[int(Op::kLrp)] = &Arith<Op::kLrp>;
  t.ops[int(Op::kCmp)] = &Arith<Op::kCmp>;
  t.ops[int(Op::kCnd)] = &Arith<Op::kCnd>;
  FillFused<Op::kMov>(t);
  FillFused<Op::kAdd>(t);
  FillFused<Op::kSub>(t);
  FillFused<Op::kMul>(t);
  FillFused<Op::kMad>(t);
  FillFused<Op::kLrp>(t);
  FillFused<Op::kCmp>(t);
  FillFused<Op::kCnd>(t);
  t.dp3 = &Dp3;
  t.dp4 = &Dp4;
  t.bem = &Bem;
  FillFinish<false, false, false>(t.finish[0][0][0]);
  FillFinish<false, false, true>(t.finish[0][0][1]);
  FillFinish<false, true, false>(t.finish[0][1][0]);
  FillFinish<false, true, true>(t.finish[0][1][1]);
  FillFinish<true, false, false>(t.finish[1][0][0]);
  FillFinish<true, false, true>(t.finish[1][0][1]);
  FillFinish<true, true, false>(t.finish[1][1][0]);
  FillFinish<true, true, true>(t.finish[1][1][1]);
  t.output = &Output;
  t.gather = &Gather;
  t.gradient_tile = &GradientTile;
  t.sample_coordinates = &SampleCoordinateTile;
  t.gradient_color[0] = &GradientColorTile<0>;
  t.gradient_color[1] = &GradientColorTile<kEvenBounded>;
  t.gradient_color_rows[0] = &GradientColorRows<0>;
  t.gradient_color_rows[1] = &GradientColorRows<kEvenBounded>;
  t.output_tile = &OutputTile;
  return t;
}

}  // namespace
}  // namespace ps1x::interp::tiled::PS1X_KERNEL_NS
