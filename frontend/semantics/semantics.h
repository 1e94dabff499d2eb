// The exact float32 semantics of ps.1.x as executed by ps1x. This module belongs to neither
// executor: the reference interpreter (runtime/interpreter) calls the inline functions below,
// and the GLSL writer (backend/glsl) emits the same operations in the same order, each as its
// own `precise` float operation, so the two agree bit for bit. Every line below is one
// correctly rounded float32 operation; a parenthesis is an evaluation order, not a suggestion.
// Nothing is fused (no FMA).
//
// NUMBERS
//   Max(a, b)      = a > b ? a : b          (so Max(NaN, b) = b)
//   Min(a, b)      = a < b ? a : b          (so Min(NaN, b) = b)
//   Clamp(x,lo,hi) = Min(Max(x, lo), hi)    (GLSL: min(max(x, lo), hi); NaN -> lo)
//   Saturate(x)    = Clamp(x, 0.0f, 1.0f)
//   Round(v), by the model's rounding rule:
//     even : round half to even (GLSL roundEven). Computed as
//            |v| < 2^23 ? copysign((|v| + 2^23) - 2^23, v) : v
//            which is exactly roundEven for every float (ties go to even because adding 2^23
//            rounds to nearest-even), keeps the sign (-0.3 -> -0), and passes inf/NaN through.
//     up   : floor(v + 0.5f)       zero : trunc(v)       floor : floor(v)
//   Quantize(x)    = k = Round(x * scale);  (k * step_hi) + (k * step_lo)
//                    where step_hi is 1/scale rounded to 12 significant bits and step_lo is
//                    the float nearest to 1/scale - step_hi (QuantizeStepOf). Only a multiply
//                    and an add, which Vulkan requires to be correctly rounded: OpFDiv may be
//                    2.5 ULP off. For every code of fixed8 (|k| <= 255, and up to 65280) and
//                    fixed12 (a power of two: step_lo = 0, k * step_hi exact) this is exactly
//                    the float nearest to k / scale (tests/numeric/quantize_exhaustive_test.cc);
//                    for some custom steps and large codes it can be 1 ULP away from it.
//   RangeClamp(x)  = Clamp(x, range_min, range_max)  (only when the model's clamp_range)
//   Store(x)       = Quantize(RangeClamp(x))         (each part only when the model enables it;
//                                                     Quantize only with
//                                                     quantize_register_writes)
//
// -0, DENORMALS AND NaN. Negation and modifiers may produce -0; every comparison treats -0 as
// 0 (cmp: -0 >= 0 is true; cnd: -0 > 0.5 is false; texkill: -0 < 0 is false; "== 0" tests in
// _dz/_dw/depth are true for -0), Quantize keeps it, and the UNORM output maps it to 0, so it
// is never visible. A denormal (0 < |x| < 2^-126, kMinNormal) counts as zero in every
// comparison with zero: cmp selects s1 for s0 > -kMinNormal, texkill discards for
// x <= -kMinNormal, and the zero tests of divisions are |d| < kMinNormal. Vulkan lets a device
// flush denormals to zero or keep them; with these tests both kinds of device, and this
// interpreter, take the same branch. For the same reason every sampled coordinate component
// that is a denormal is sampled as +0 (SampleCoordinate), and a denormal depth (texdepth,
// texm3x2depth) is written as +0 (DepthRatio). Elsewhere a denormal stays as IEEE
// computes it; no instruction can scale it to a visible 8-bit difference. A division by zero that
// no rule catches gives +-inf or NaN as IEEE says; clamps map NaN to their lower bound and the
// sampler reads a NaN coordinate as 0.
//
// INPUTS (once per pixel, before the first instruction)
//   c#  : Clamp(c, -1, 1), then Quantize if quantize_constants. `def` values replace the API
//         value of their register (D3D9 semantics) before the clamp. By Clamp's rule a NaN
//         constant loads as -1 and +-inf as +-1 in every profile; the Vulkan runtime uploads
//         the clamped values (and the writer folds a def's), so the device never sees them.
//   v#  : Saturate(v), then Quantize if quantize_color_inputs.
//   TC(n): the interpolated texture coordinates, as given (no clamp, no quantization).
//   r#  : (0, 0, 0, 0).  t# in ps.1.0-1.3: TC(n) (Wine's initial value; valid shaders never
//         read t# before a texture instruction writes it). t# in ps.1.4 always reads TC(n).
//   The register file keeps alpha across the ps.1.4 `phase` marker (as Wine, DXVK and
//   MojoShader: valid shaders cannot observe the documented alpha loss).
//
// SOURCE OPERAND (arithmetic and texture sources alike)
//   1. read the register (the stored value, see Store), 2. swizzle, 3. modifier:
//     none  x          neg   -x            bias  x - 0.5f        -bias -(x - 0.5f)
//     bx2   2.0f * (x - 0.5f)               -bx2  -(2.0f * (x - 0.5f))
//     comp  1.0f - x   x2    2.0f * x      -x2   -(2.0f * x)
//     dz/dw x (the divide belongs to texld/texcrd, see below)
//
// ARITHMETIC (per written channel i; sources after step 3)
//   mov  a                       add  a + b           sub  a - b          mul  a * b
//   mad  (a * b) + c
//   lrp  (f * a) + ((1.0f - f) * b)          (exact at f = 0 and f = 1)
//   dp3  ((a.x * b.x) + (a.y * b.y)) + (a.z * b.z), written to every masked channel
//   dp4  (((a.x * b.x) + (a.y * b.y)) + (a.z * b.z)) + (a.w * b.w)
//   cnd  s0_i > 0.5f ? s1_i : s2_i   (ps.1.0-1.3: s0 is r0.a replicated, so this is the
//        documented r0.a test; ps.1.4 per channel). Quirk quirk_coissued_cnd_selects_src1:
//        in ps.1.0-1.3 a cnd carrying the co-issue flag `+` whose mask has no alpha writes s1.
//   cmp  s0_i > -kMinNormal ? s1_i : s2_i   (s0_i >= 0, a negative denormal counting as 0)
//   bem  (stage n = destination register number, M = its bumpenv):
//        r = s0.r + ((M00 * s1.r) + (M10 * s1.g));   g = s0.g + ((M01 * s1.r) + (M11 * s1.g))
//   Then RESULT PIPELINE, every instruction that writes a register (texture ones included):
//     x = op(...);  x = x * 2^shift (one multiply by 2, 4, 8, 0.5, 0.25 or 0.125; none for
//     shift 0);  if _sat: x = Saturate(x);  x = Store(x);  write the masked channels.
//   A co-issued pair computes both halves from the register file as it was before the pair,
//   then writes both.
//
// TEXTURE ADDRESSING (F = the sampled RGBA; then F = Quantize(F) if quantize_texture_fetches;
// the result then goes through the result pipeline above; S = the source operand after step 3)
//   tex t(m)        : c = TC(m); if stage m is projected (count k = 2, 3, 4) and not a cube
//                     map: q = c[k-1]; IsZero(q) ? c.xyz = (1, 1, 1) : (c.x = c.x / q;
//                     c.y = c.y / q; c.z = c.z / q) (ProjectedDivide); F = Sample(m, c)
//   texcoord t(m)   : (Saturate(TC.x), Saturate(TC.y), Saturate(TC.z), 1.0f), then Quantize
//                     if quantize_texcoords
//   texkill         : discard when x, y or z <= -kMinNormal (< 0, a negative denormal
//                     counting as 0) of TC(m) (ps.1.0-1.3), of the
//                     register or TC (ps.1.4). The pixel still runs to the end.
//   texbem t(m),S   : c = TC(m), projected as for tex (the base coordinate only);
//                     u' = c.x + ((M00 * S.r) + (M10 * S.g));
//                     v' = c.y + ((M01 * S.r) + (M11 * S.g));  F = Sample(m, (u', v', 0, 1))
//   texbeml         : as texbem, then L = (S.b * lscale) + loffset, L = Saturate(L) if
//                     quirk_texbeml_clamp_luminance; result_i = F_i * L for all four channels
//                     (F already quantized when fetches are)
//   texreg2ar       : F = Sample(m, (S.a, S.r, 0, 1))   texreg2gb : (S.g, S.b, 0, 1)
//   texreg2rgb      : F = Sample(m, (S.r, S.g, S.b, 1))
//   texm3x2pad t(m) : u' = Dp3(TC(m), S); the register is not written
//   texm3x2tex      : v' = Dp3(TC(m+1), S); F = Sample(m+1, (u', v', 0, 1))
//   texm3x2depth    : z = u', w = Dp3(TC(m+1), S); depth = IsZero(w) ? 1.0f : Saturate(z / w),
//                     +0 where that is a denormal; the register is not written
//   texm3x3pad x2   : u', v' as above (Dp3 with TC(m), TC(m+1))
//   texm3x3tex      : w' = Dp3(TC(m+2), S); F = Sample(m+2, (u', v', w', 1))
//   texm3x3         : result = (u', v', w', 1.0f)
//   texm3x3spec     : N = (u', v', w'), E = c#.xyz (the loaded constant);
//   texm3x3vspec    :   E = (TC(m).w, TC(m+1).w, TC(m+2).w);  for both:
//                     ne = Dp3(N, E); nn = Dp3(N, N); k = nn >= kMinNormal ? (2.0f * ne) / nn :
//                     0.0f; R_i = (k * N_i) - E_i;  F = Sample(m+2, (R.x, R.y, R.z, 1))
//   texdp3 t(m)     : d = Dp3(TC(m), S); result = (d, d, d, d)
//   texdp3tex       : F = Sample(m, (Dp3(TC(m), S), 0, 0, 1))
//   (Dp3(P, Q) = ((P.x * Q.x) + (P.y * Q.y)) + (P.z * Q.z).)
//   ps.1.4 texld r(m), src / texcrd r(m), src: v = src after swizzle (t(n) reads TC(n), r(n)
//                     the register); _dz: d = v.z, _dw: d = v.w;
//                     IsZero(d) ? (v.x = 1, v.y = 1) : (v.x = v.x / d, v.y = v.y / d); z, w keep
//                     their values. texld: F = Sample(m, v) (projection is ignored in 1.4).
//                     texcrd: result = v, Quantize if quantize_texcoords (no clamp to [0,1]).
//   texdepth r5     : depth = IsZero(r5.g) ? 1.0f : Saturate(r5.r / r5.g), +0 where that is
//                     a denormal (DepthRatio)
//   Sample replaces each denormal coordinate component by +0 first (SampleCoordinate).
//   Sampling an unbound stage gives F = (0, 0, 0, 1). The coordinate's meaning follows the
//   bound texture: 1d reads x, 2d x y, 3d x y z, cube the direction x y z (sampler.h).
//
// OUTPUT
//   colour = r0 after the last instruction; RGBA8_i = Round_even(Saturate(r0_i) * 255.0f)
//   (the shader writes Dequantize(code) with 255's step, the float nearest to code / 255,
//   which a UNORM conversion that rounds to nearest turns back into the code). Depth, when texdepth
//   or texm3x2depth ran, is the value above; a discarded pixel keeps the clear colour.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"

namespace ps1x::sem {

inline float Max(float a, float b) {
  return a > b ? a : b;
}
inline float Min(float a, float b) {
  return a < b ? a : b;
}
inline float Clamp(float x, float lo, float hi) {
  return Min(Max(x, lo), hi);
}
inline float Saturate(float x) {
  return Clamp(x, 0.0f, 1.0f);
}

/// Round half to even for every float32 (inf and NaN pass through).
inline float RoundEven(float v) {
  constexpr float kTwo23 = 8388608.0f;
  float a = std::fabs(v);
  float r = std::copysign((a + kTwo23) - kTwo23, v);
  return a < kTwo23 ? r : v;  // a select, so batch loops vectorize
}

inline float Round(float v, Rounding r) {
  switch (r) {
    case Rounding::kNearestEven:
      return RoundEven(v);
    case Rounding::kNearestUp:
      return std::floor(v + 0.5f);
    case Rounding::kTowardZero:
      return std::trunc(v);
    case Rounding::kFloor:
      return std::floor(v);
  }
  return RoundEven(v);
}

/// The two parts of the quantization step 1/scale (see Quantize above): `hi` has at most 12
/// significant bits, so k * hi is exact for |k| <= 4096, and `lo` = 1/scale - hi rounded.
struct QuantizeStep {
  float hi = 0;
  float lo = 0;
};

inline QuantizeStep QuantizeStepOf(float scale) {
  if (!(scale > 0)) return {};
  const double inv = 1.0 / double(scale);
  const int e = std::ilogb(inv);
  const double hi = std::ldexp(std::nearbyint(std::ldexp(inv, 11 - e)), e - 11);
  return {float(hi), float(inv - hi)};
}

/// Round(x * scale) turned back into a value: (k * hi) + (k * lo), two correctly rounded
/// products and a correctly rounded sum (-0 stays -0, inf and NaN pass through).
inline float Dequantize(float k, QuantizeStep s) {
  return (k * s.hi) + (k * s.lo);
}

/// The largest K such that k * s.hi is exact for every whole number |k| <= K (k * hi is then
/// the product of two integers below 2^24, scaled by a power of two). For such codes
/// fma(k, hi, k * lo) equals Dequantize(k) whether or not a device fuses it: the sum's first
/// term needs no rounding. 0 when the step is a power of two (lo = 0: one multiply is exact).
inline double ExactHiProductLimit(QuantizeStep s) {
  if (s.lo == 0.0f || !(s.hi >= 1.17549435e-38f)) return 0;
  uint32_t m = (std::bit_cast<uint32_t>(s.hi) & 0x7FFFFFu) | 0x800000u;
  while ((m & 1u) == 0) m >>= 1;
  return std::floor(16777216.0 / double(m));
}

inline float Quantize(float x, const NumericModel& m) {
  return Dequantize(Round(x * m.scale, m.rounding), QuantizeStepOf(m.scale));
}

/// A register write: range clamp, then quantization, each when the model enables it.
inline float Store(float x, const NumericModel& m) {
  if (m.clamp_range) x = Clamp(x, m.range_min, m.range_max);
  if (m.quantize_register_writes && m.quantizes()) x = Quantize(x, m);
  return x;
}

inline float LoadConstant(float c, const NumericModel& m) {
  c = Clamp(c, -1.0f, 1.0f);
  return m.quantize_constants && m.quantizes() ? Quantize(c, m) : c;
}

inline float LoadColor(float v, const NumericModel& m) {
  v = Saturate(v);
  return m.quantize_color_inputs && m.quantizes() ? Quantize(v, m) : v;
}

inline float Fetched(float f, const NumericModel& m) {
  return m.quantize_texture_fetches && m.quantizes() ? Quantize(f, m) : f;
}

inline float TexcoordValue(float t, const NumericModel& m) {
  return m.quantize_texcoords && m.quantizes() ? Quantize(t, m) : t;
}

inline float ApplySrcMod(float x, ir::SrcMod mod) {
  switch (mod) {
    case ir::SrcMod::kNone:
    case ir::SrcMod::kDz:
    case ir::SrcMod::kDw:
      return x;
    case ir::SrcMod::kNeg:
      return -x;
    case ir::SrcMod::kBias:
      return x - 0.5f;
    case ir::SrcMod::kBiasNeg:
      return -(x - 0.5f);
    case ir::SrcMod::kBx2:
      return 2.0f * (x - 0.5f);
    case ir::SrcMod::kBx2Neg:
      return -(2.0f * (x - 0.5f));
    case ir::SrcMod::kComp:
      return 1.0f - x;
    case ir::SrcMod::kX2:
      return 2.0f * x;
    case ir::SrcMod::kX2Neg:
      return -(2.0f * x);
  }
  return x;
}

/// The factor 2^shift for shift -3..3 (exact powers of two).
inline float ShiftFactor(int shift) {
  constexpr float kFactors[7] = {0.125f, 0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f};
  return kFactors[shift < -3 ? 0 : shift > 3 ? 6 : shift + 3];
}

/// Result shift then _sat (the Store comes after).
inline float ApplyShiftSat(float x, int shift, bool saturate) {
  if (shift != 0) x = x * ShiftFactor(shift);
  return saturate ? Saturate(x) : x;
}

inline float Mad(float a, float b, float c) {
  return (a * b) + c;
}
inline float Lrp(float f, float a, float b) {
  return (f * a) + ((1.0f - f) * b);
}
inline float Dp3(const float* a, const float* b) {
  return ((a[0] * b[0]) + (a[1] * b[1])) + (a[2] * b[2]);
}
inline float Dp4(const float* a, const float* b) {
  return (((a[0] * b[0]) + (a[1] * b[1])) + (a[2] * b[2])) + (a[3] * b[3]);
}
inline float Cnd(float s0, float s1, float s2) {
  return s0 > 0.5f ? s1 : s2;
}
/// The smallest normal float32, 2^-126: magnitudes below it are denormals, which count as zero
/// in every comparison with zero (see -0, DENORMALS AND NaN above).
inline constexpr float kMinNormal = 1.17549435e-38f;

/// x == 0 with -0 and denormals counting as zero (false for NaN).
inline bool IsZero(float x) {
  return std::fabs(x) < kMinNormal;
}

/// A texture coordinate component as the sampler receives it: a denormal (or -0) becomes +0,
/// so that addressing (border, wrap, texel selection) does not depend on whether the device
/// flushes denormals; every other value, NaN included, passes unchanged.
inline float SampleCoordinate(float x) {
  return IsZero(x) ? 0.0f : x;
}

inline float Cmp(float s0, float s1, float s2) {
  return s0 > -kMinNormal ? s1 : s2;
}

/// bem / texbem displacement: base + ((m_du * du) + (m_dv * dv)).
inline float BumpOffset(float base, float m_du, float du, float m_dv, float dv) {
  return base + ((m_du * du) + (m_dv * dv));
}

/// texm3x2depth / texdepth: numerator / denominator, 1.0 for a zero denominator, in [0, 1];
/// a denormal result is written as +0, so that a device that flushes denormals and one that
/// keeps them write the same depth.
inline float DepthRatio(float num, float den) {
  const float r = IsZero(den) ? 1.0f : Saturate(num / den);
  return r < kMinNormal ? 0.0f : r;
}

/// ps.1.0-1.3 D3DTTFF_PROJECTED: divides x, y and z by q in place. A zero q makes all three
/// 1.0, the rule of _dz/_dw below (the reference leaves this case undefined; ps1x's choice
/// keeps both backends finite and equal).
inline void ProjectedDivide(float* v, float q) {
  if (IsZero(q)) {
    v[0] = 1.0f;
    v[1] = 1.0f;
    v[2] = 1.0f;
  } else {
    v[0] = v[0] / q;
    v[1] = v[1] / q;
    v[2] = v[2] / q;
  }
}

/// ps.1.4 _dz / _dw: divides x and y by d in place, both 1.0 when d is zero.
inline void ProjectiveDivide(float* v, float d) {
  if (IsZero(d)) {
    v[0] = 1.0f;
    v[1] = 1.0f;
  } else {
    v[0] = v[0] / d;
    v[1] = v[1] / d;
  }
}

/// texm3x3spec / vspec: R = (k * N) - E with k = (2 * (N.E)) / (N.N), and k = 0 (R = -E) for
/// a zero normal, where the reference's formula divides 0 by 0 (ps1x's choice: both backends
/// then sample the same finite vector instead of a NaN).
inline void Reflect(const float* n, const float* e, float* r) {
  float ne = Dp3(n, e);
  float nn = Dp3(n, n);
  float k = nn >= kMinNormal ? (2.0f * ne) / nn : 0.0f;
  for (int i = 0; i < 3; ++i) r[i] = (k * n[i]) - e[i];
}

inline bool Killed(const float* v) {
  return v[0] <= -kMinNormal || v[1] <= -kMinNormal || v[2] <= -kMinNormal;
}

/// The UNORM8 output code of a final r0 channel.
inline uint8_t OutputUnorm8(float x) {
  return static_cast<uint8_t>(RoundEven(Saturate(x) * 255.0f));
}

}  // namespace ps1x::sem
