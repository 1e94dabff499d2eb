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
// quantization), in that order. C: the sides of the range clamp that run (kClampBelow,
// kClampAbove; both are sem::Clamp, one is the half of it that the value analysis could not
// prove idle). Q = 0 for none, kEvenBounded for RoundEvenBounded (where the plan has proved
// the bound), else 1 + the Rounding.
template <bool Shift, bool Sat, int C, int Q>
PS1X_KERNEL_ATTR inline float FinishValue(float v, const FinishParams& p) {
  if constexpr (Shift) v = v * p.shift;
  if constexpr (Sat) v = sem::Clamp(v, p.sat_lo, p.sat_hi);  // sem::Saturate
  if constexpr (C == kClampBoth)
    v = sem::Clamp(v, p.lo, p.hi);
  else if constexpr (C == kClampBelow)
    v = sem::Max(v, p.lo);
  else if constexpr (C == kClampAbove)
    v = sem::Min(v, p.hi);
  if constexpr (Q == kEvenBounded) {
    const float k = RoundEvenBounded(v * p.scale);
#if PS1X_KERNEL_FMA
    // sem::Dequantize's first product is exact for every code the plan lets reach here
    // (BoundedQuantizerOf), so one fused multiply-add rounds once, as the sum does.
    v = std::fma(k, p.step_hi, k * p.step_lo);
#else
    v = sem::Dequantize(k, {p.step_hi, p.step_lo});
#endif
  }
  else if constexpr (Q > 0)
    v = sem::Dequantize(sem::Round(v * p.scale, Rounding(Q - 1)), {p.step_hi, p.step_lo});
  return v;
}

template <bool Shift, bool Sat, int C, int Q>
PS1X_KERNEL_ATTR void Finish(float* __restrict x, const FinishParams& params) {
  const FinishParams p = params;  // a local copy the compiler knows no store can change
  for (int i = 0; i < kTile; ++i) x[i] = FinishValue<Shift, Sat, C, Q>(x[i], p);
}

// Arith and Finish in one pass: each lane's operation, then its result pipeline.
template <Op O, bool Shift, bool Sat, int C, int Q>
PS1X_KERNEL_ATTR void ArithFinish(const float* __restrict a, const float* __restrict b,
                                  const float* __restrict c, float* __restrict out,
                                  const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i)
    out[i] = FinishValue<Shift, Sat, C, Q>(Apply<O>(a[i], b[i], c[i]), p);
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

// GradientTile, then Finish<false, true, kClampNone, Q> (a colour input's load), in one pass.
template <int Q>
PS1X_KERNEL_ATTR void GradientColorTile(const float* __restrict col, float row,
                                        float* __restrict out, const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i) out[i] = FinishValue<false, true, kClampNone, Q>(col[i] + row, p);
}

// GradientColorTile along a column: one col term, a tile of row terms (the same sum col + row).
template <int Q>
PS1X_KERNEL_ATTR void GradientColorRows(float col, const float* __restrict row,
                                        float* __restrict out, const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i) out[i] = FinishValue<false, true, kClampNone, Q>(col + row[i], p);
}

// Unorm8 for one channel, shifted to its byte of the pixel's 32-bit word: for v in [0, 255],
// v + 2^23 rounds to 2^23 + roundEven(v) (the add of Unorm8), whose low mantissa bits are
// that integer, so the code is read from the bits instead of subtracting 2^23 and converting.
PS1X_KERNEL_ATTR inline uint32_t Unorm8Byte(float x, int shift, const FinishParams& p) {
  constexpr float kTwo23 = 8388608.0f;
  const float v = sem::Clamp(x, p.sat_lo, p.sat_hi) * 255.0f;  // sem::Saturate
  return (std::bit_cast<uint32_t>(v + kTwo23) & 0xFFu) << shift;
}

// One channel of the output tile: its codes OR-ed into the pixels' words (`First`: stored
// instead), r0's value or, where discarded (`Discards`), the clear colour's.
template <bool First, bool Discards>
PS1X_KERNEL_ATTR void OutputChannel(const float* __restrict x, const uint8_t* __restrict discarded,
                                    float clear, int shift, uint32_t* __restrict word,
                                    const FinishParams& params) {
  const FinishParams p = params;
  for (int i = 0; i < kTile; ++i) {
    float f = x[i];
    if constexpr (Discards) f = discarded[i] ? clear : f;
    const uint32_t b = Unorm8Byte(f, shift, p);
    word[i] = First ? b : word[i] | b;
  }
}

// The output of a full tile straight into the image's arrays: r0 (or the clear colour where
// discarded) as Float4 values and as UNORM8 codes, stored contiguously per pixel. The codes
// of a pixel are built as one 32-bit word (the byte of channel ch at offset ch), a channel at
// a time, each pass one vector loop. Color: also write the Float4 values; Discards: some lane
// of the tile is discarded (without one, the values are r0's own and no select runs).
template <bool Color, bool Discards>
PS1X_KERNEL_ATTR void OutputTileOf(const float* const* r0, const uint8_t* __restrict discarded,
                                   const float* clear, float* __restrict color,
                                   uint8_t* __restrict code, const FinishParams& p) {
  constexpr bool kLittle = std::endian::native == std::endian::little;
  constexpr int kShift[4] = {kLittle ? 0 : 24, kLittle ? 8 : 16, kLittle ? 16 : 8,
                             kLittle ? 24 : 0};
  alignas(64) uint32_t word[kTile];
  OutputChannel<true, Discards>(r0[0], discarded, clear[0], kShift[0], word, p);
  for (int ch = 1; ch < 4; ++ch)
    OutputChannel<false, Discards>(r0[ch], discarded, clear[ch], kShift[ch], word, p);
  std::memcpy(code, word, sizeof word);
  if constexpr (Color) {
    const float* __restrict x0 = r0[0];
    const float* __restrict x1 = r0[1];
    const float* __restrict x2 = r0[2];
    const float* __restrict x3 = r0[3];
    const float c0 = clear[0], c1 = clear[1], c2 = clear[2], c3 = clear[3];
    for (int i = 0; i < kTile; ++i) {
      float f0 = x0[i], f1 = x1[i], f2 = x2[i], f3 = x3[i];
      if constexpr (Discards) {
        const bool d = discarded[i] != 0;
        f0 = d ? c0 : f0;
        f1 = d ? c1 : f1;
        f2 = d ? c2 : f2;
        f3 = d ? c3 : f3;
      }
      color[4 * i] = f0;
      color[4 * i + 1] = f1;
      color[4 * i + 2] = f2;
      color[4 * i + 3] = f3;
    }
  }
}

PS1X_KERNEL_ATTR void OutputTile(const float* const* r0, const uint8_t* __restrict discarded,
                                 const float* clear, float* __restrict color,
                                 uint8_t* __restrict code, const FinishParams& p) {
  uint8_t any_discarded = 0;
  for (int i = 0; i < kTile; ++i) any_discarded |= discarded[i];
  if (color)
    (any_discarded ? OutputTileOf<true, true> : OutputTileOf<true, false>)(r0, discarded, clear,
                                                                           color, code, p);
  else
    (any_discarded ? OutputTileOf<false, true> : OutputTileOf<false, false>)(r0, discarded, clear,
                                                                             color, code, p);
}

template <bool Shift, bool Sat, int C>
void FillFinish(FinishKernel (&f)[kNumQuantizers]) {
  f[0] = &Finish<Shift, Sat, C, 0>;
  f[1] = &Finish<Shift, Sat, C, 1>;
  f[2] = &Finish<Shift, Sat, C, 2>;
  f[3] = &Finish<Shift, Sat, C, 3>;
  f[4] = &Finish<Shift, Sat, C, 4>;
  // Only a _sat or a range clamp bounds the value (the plan also counts a clamp the value
  // analysis left out: it proved the value within the range); without either the general
  // rounding runs.
  f[kEvenBounded] = &Finish<Shift, Sat, C, kEvenBounded>;
}

template <int Index>
void SetFinish(FinishKernel (&f)[2][2][kNumClampSides][kNumQuantizers]) {
  constexpr bool kShift = Index & 8, kSat = Index & 4;
  constexpr int kC = Index & 3;
  FillFinish<kShift, kSat, kC>(f[kShift][kSat][kC]);
}

template <int... Index>
void FillFinishes(FinishKernel (&f)[2][2][kNumClampSides][kNumQuantizers],
                  std::integer_sequence<int, Index...>) {
  (SetFinish<Index>(f), ...);
}

// fused[shift][sat][clamp sides][q] for one operation: q = 0 no quantization, 1 kEvenBounded.
template <Op O, int Index>
void SetFused(FusedKernel (&f)[2][2][kNumClampSides][2]) {
  constexpr bool kShift = Index & 16, kSat = Index & 8, kQuantize = Index & 1;
  constexpr int kC = (Index >> 1) & 3;
  f[kShift][kSat][kC][kQuantize] = &ArithFinish<O, kShift, kSat, kC, kQuantize ? kEvenBounded : 0>;
}

template <Op O, int... Index>
void FillFused(FusedKernel (&f)[2][2][kNumClampSides][2], std::integer_sequence<int, Index...>) {
  (SetFused<O, Index>(f), ...);
}

template <Op O>
void FillFused(KernelTable& t) {
  FillFused<O>(t.fused[int(O)], std::make_integer_sequence<int, 32>{});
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
  FillFinishes(t.finish, std::make_integer_sequence<int, 16>{});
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
