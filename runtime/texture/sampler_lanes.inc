// The specialized loops of the batched sampler (sampler_lanes.h), compiled once per
// instruction set: the including file defines PS1X_LANES_NS (the namespace of this variant),
// PS1X_LANES_ATTR (its target attribute, empty for the baseline) and, where the variant has
// FMA, PS1X_LANES_FMA. Every formula is sampler.cc's (sampler.h documents them), written for
// one address mode per axis; the library is compiled without contraction, so each separate
// multiply and add stays rounded on its own.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "runtime/texture/sampler_lanes.h"

#if defined(PS1X_LANES_FMA)
#include <immintrin.h>
#endif

namespace ps1x::tex::lanes::PS1X_LANES_NS {
namespace {

// The address mode of one axis, with wrap split by whether the size is a power of two.
enum Mode : int { kWrapPow2, kWrapOther, kClamp, kBorder, kMirror };

// The texels and the border colour of one lookup.
struct Image {
  const Float4* texels;
  const float* border;
  int width;
  int height;
  float wf;
  float hf;
};

#if !defined(PS1X_LANES_FMA)
// The baseline: lane by lane.

// The lanes are processed in blocks: first the texel indices and weights of a block, then
// its taps and blends.
constexpr int kBlock = 64;

// x86's float-to-int32 conversion: out of range and NaN give INT32_MIN.
PS1X_LANES_ATTR inline int32_t ToInt(float f) {
  if (!(f >= -2147483648.0f && f < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(f);
}

PS1X_LANES_ATTR inline int32_t Border(int64_t i, int n) {
  return i < 0 || i >= n ? -1 : static_cast<int32_t>(i);
}

// llvmpipe's lp_build_coord_mirror: the mirrored coordinate in [0, 1] (NaN gives 0).
PS1X_LANES_ATTR inline float LavapipeMirror(float s) {
  const float h = s * 0.5f;
  const float d = h - std::nearbyint(h);
  const float m = std::fabs(d + d);
  return std::isnan(m) ? 0.0f : m;
}

// lp_build_sample_wrap_linear for mode M: texel indices i0, i1 (-1: border) and the weight w.
template <int M>
PS1X_LANES_ATTR inline void LinearAxis(float s, int n, float nf, int32_t* i0_out, int32_t* i1_out,
                                       float* w_out) {
  if constexpr (M == kWrapPow2) {
    const float x = (s * nf) - 0.5f;
    const float fl = std::floor(x);
    const int32_t i0 = ToInt(fl);
    *w_out = x - fl;
    *i0_out = i0 & (n - 1);
    *i1_out = static_cast<int32_t>(static_cast<uint32_t>(i0) + 1u) & (n - 1);
  } else if constexpr (M == kWrapOther) {
    const float f = s - std::floor(s);
    const float x = (f * nf) - 0.5f;
    const float fl = std::floor(x);
    int32_t i0 = ToInt(fl);
    *w_out = x - fl;
    if (!(x >= 0.0f)) i0 = n - 1;
    *i0_out = std::clamp<int32_t>(i0, 0, n - 1);
    *i1_out = i0 == n - 1 ? 0 : std::clamp<int32_t>(i0 + 1, 0, n - 1);
  } else if constexpr (M == kClamp) {
    float x = s * nf;
    x = std::isnan(x) ? nf : std::min(x, nf);
    x = std::max(x - 0.5f, 0.0f);
    const float fl = std::floor(x);
    const int32_t i0 = ToInt(fl);
    *w_out = x - fl;
    *i0_out = std::clamp<int32_t>(i0, 0, n - 1);
    *i1_out = static_cast<int32_t>(std::min<int64_t>(int64_t{i0} + 1, n - 1));
  } else if constexpr (M == kBorder) {
    const float x = (s * nf) - 0.5f;
    const float fl = std::floor(x);
    const int32_t i0 = ToInt(fl);
    *w_out = x - fl;
    *i0_out = Border(i0, n);
    *i1_out = Border(int64_t{i0} + 1, n);
  } else {
    const float x = (LavapipeMirror(s) * nf) - 0.5f;
    const float fl = std::floor(x);
    const int32_t i0 = ToInt(fl);
    *w_out = x - fl;
    *i0_out = std::clamp<int32_t>(i0, 0, n - 1);
    *i1_out = static_cast<int32_t>(std::clamp<int64_t>(int64_t{i0} + 1, 0, n - 1));
  }
}

// lp_build_sample_wrap_nearest for mode M: the texel index (-1: border).
template <int M>
PS1X_LANES_ATTR inline int32_t NearestAxis(float s, int n, float nf) {
  if constexpr (M == kWrapPow2) {
    return ToInt(std::floor(s * nf)) & (n - 1);
  } else if constexpr (M == kWrapOther) {
    constexpr float kBelowOne = 1.0f - 0x1p-24f;
    const float f = s - std::floor(s);
    const float fs = f < kBelowOne ? f : kBelowOne;
    return std::clamp<int32_t>(ToInt(fs * nf), 0, n - 1);
  } else if constexpr (M == kClamp) {
    return std::clamp<int32_t>(ToInt(s * nf), 0, n - 1);
  } else if constexpr (M == kBorder) {
    return Border(ToInt(std::floor(s * nf)), n);
  } else {
    return std::clamp<int32_t>(ToInt(LavapipeMirror(s) * nf), 0, n - 1);
  }
}

// r = lerp(w, a, b) = fma(w, b - a, a) per component.
PS1X_LANES_ATTR inline void Lerp(float w, const float* a, const float* b, float* r) {
  for (int c = 0; c < 4; ++c) r[c] = std::fma(w, b[c] - a[c], a[c]);
}

// Texel (x, y); with a border axis, a negative index reads the border colour. The other modes
// give indices within the image.
template <bool kAnyBorder>
PS1X_LANES_ATTR inline const float* Tap(const Image& im, int32_t x, int32_t y) {
  if constexpr (kAnyBorder) {
    if (x < 0 || y < 0) return im.border;
  }
  return im.texels[size_t(y) * size_t(im.width) + size_t(x)].data();
}

template <int MX, int MY>
PS1X_LANES_ATTR void Linear2d(const Image& im, const float* const coord[4], int n,
                              float* const out[4]) {
  constexpr bool kAnyBorder = MX == kBorder || MY == kBorder;
  int32_t x0[kBlock], x1[kBlock], y0[kBlock], y1[kBlock];
  float wx[kBlock], wy[kBlock];
  for (int b = 0; b < n; b += kBlock) {
    const int m = std::min(kBlock, n - b);
    const float* s = coord[0] + b;
    const float* t = coord[1] + b;
    for (int i = 0; i < m; ++i) LinearAxis<MX>(s[i], im.width, im.wf, &x0[i], &x1[i], &wx[i]);
    for (int i = 0; i < m; ++i) LinearAxis<MY>(t[i], im.height, im.hf, &y0[i], &y1[i], &wy[i]);
    for (int i = 0; i < m; ++i) {
      alignas(16) float r0[4], r1[4], r[4];
      Lerp(wx[i], Tap<kAnyBorder>(im, x0[i], y0[i]), Tap<kAnyBorder>(im, x1[i], y0[i]), r0);
      Lerp(wx[i], Tap<kAnyBorder>(im, x0[i], y1[i]), Tap<kAnyBorder>(im, x1[i], y1[i]), r1);
      Lerp(wy[i], r0, r1, r);
      for (int c = 0; c < 4; ++c) out[c][b + i] = r[c];
    }
  }
}

template <int MX, int MY>
PS1X_LANES_ATTR void Point2d(const Image& im, const float* const coord[4], int n,
                             float* const out[4]) {
  constexpr bool kAnyBorder = MX == kBorder || MY == kBorder;
  int32_t x[kBlock], y[kBlock];
  for (int b = 0; b < n; b += kBlock) {
    const int m = std::min(kBlock, n - b);
    const float* s = coord[0] + b;
    const float* t = coord[1] + b;
    for (int i = 0; i < m; ++i) x[i] = NearestAxis<MX>(s[i], im.width, im.wf);
    for (int i = 0; i < m; ++i) y[i] = NearestAxis<MY>(t[i], im.height, im.hf);
    for (int i = 0; i < m; ++i) {
      const float* p = Tap<kAnyBorder>(im, x[i], y[i]);
      for (int c = 0; c < 4; ++c) out[c][b + i] = p[c];
    }
  }
}

#else
// AVX2 and FMA: the indices and weights of 8 lanes at a time (each vector operation is the
// scalar one of sampler.cc on every lane), then the taps of each lane, whose 4-component lerp
// is one FMA (two lanes to an 8-wide one in the linear lookups), and the results transposed
// back to structure of arrays.
using V = __m256;
using VI = __m256i;

PS1X_LANES_ATTR inline V Floor(V x) {
  return _mm256_round_ps(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
// cvttps2dq is x86's conversion: out of range and NaN give INT32_MIN, as ToInt in sampler.cc.
PS1X_LANES_ATTR inline VI ToInt(V f) {
  return _mm256_cvttps_epi32(f);
}
// a < b ? x : y per lane (false where either is NaN).
PS1X_LANES_ATTR inline V SelectLess(V a, V b, V x, V y) {
  return _mm256_blendv_ps(y, x, _mm256_cmp_ps(a, b, _CMP_LT_OQ));
}
// std::clamp(i, 0, hi).
PS1X_LANES_ATTR inline VI Clamp(VI i, VI hi) {
  return _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()), hi);
}
// i outside [0, n - 1] gives -1.
PS1X_LANES_ATTR inline VI Border(VI i, VI n) {
  const VI ones = _mm256_set1_epi32(-1);
  const VI inside = _mm256_and_si256(_mm256_cmpgt_epi32(n, i), _mm256_cmpgt_epi32(i, ones));
  return _mm256_or_si256(_mm256_and_si256(inside, i), _mm256_xor_si256(inside, ones));
}
// llvmpipe's lp_build_coord_mirror (NaN gives 0); nearbyint rounds in the current mode.
PS1X_LANES_ATTR inline V LavapipeMirror(V s) {
  const V h = _mm256_mul_ps(s, _mm256_set1_ps(0.5f));
  const V d = _mm256_sub_ps(h, _mm256_round_ps(h, _MM_FROUND_CUR_DIRECTION | _MM_FROUND_NO_EXC));
  const V m =
      _mm256_and_ps(_mm256_add_ps(d, d), _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)));
  return _mm256_blendv_ps(m, _mm256_setzero_ps(), _mm256_cmp_ps(m, m, _CMP_UNORD_Q));
}

// The size of one axis, in the forms the formulas use.
struct Size {
  VI n;
  VI max;  // n - 1
  V nf;
};

struct AxisLanes {
  VI i0;
  VI i1;
  V w;
};

// LinearAxis of sampler.cc for mode M on 8 lanes. i0 + 1 cannot overflow: a converted value
// is at most 2^31 - 128 or INT32_MIN.
template <int M>
PS1X_LANES_ATTR inline AxisLanes LinearAxis(V s, const Size& z) {
  const V half = _mm256_set1_ps(0.5f);
  const VI one = _mm256_set1_epi32(1);
  AxisLanes a;
  V x;
  if constexpr (M == kWrapPow2 || M == kBorder) {
    x = _mm256_sub_ps(_mm256_mul_ps(s, z.nf), half);
  } else if constexpr (M == kWrapOther) {
    const V f = _mm256_sub_ps(s, Floor(s));
    x = _mm256_sub_ps(_mm256_mul_ps(f, z.nf), half);
  } else if constexpr (M == kClamp) {
    const V sn = _mm256_mul_ps(s, z.nf);
    V c = SelectLess(z.nf, sn, z.nf, sn);                                // min(x, n)
    c = _mm256_blendv_ps(c, z.nf, _mm256_cmp_ps(sn, sn, _CMP_UNORD_Q));  // NaN: n
    const V c5 = _mm256_sub_ps(c, half);
    x = SelectLess(c5, _mm256_setzero_ps(), _mm256_setzero_ps(), c5);  // max(x - .5, 0)
  } else {
    x = _mm256_sub_ps(_mm256_mul_ps(LavapipeMirror(s), z.nf), half);
  }
  const V fl = Floor(x);
  VI i0 = ToInt(fl);
  a.w = _mm256_sub_ps(x, fl);
  if constexpr (M == kWrapPow2) {
    a.i0 = _mm256_and_si256(i0, z.max);
    a.i1 = _mm256_and_si256(_mm256_add_epi32(i0, one), z.max);
  } else if constexpr (M == kWrapOther) {
    const V ge = _mm256_cmp_ps(x, _mm256_setzero_ps(), _CMP_GE_OQ);
    i0 = _mm256_castps_si256(
        _mm256_blendv_ps(_mm256_castsi256_ps(z.max), _mm256_castsi256_ps(i0), ge));
    a.i0 = Clamp(i0, z.max);
    a.i1 =
        _mm256_andnot_si256(_mm256_cmpeq_epi32(i0, z.max), Clamp(_mm256_add_epi32(i0, one), z.max));
  } else if constexpr (M == kClamp) {
    a.i0 = Clamp(i0, z.max);
    a.i1 = _mm256_min_epi32(_mm256_add_epi32(i0, one), z.max);
  } else if constexpr (M == kBorder) {
    a.i0 = Border(i0, z.n);
    a.i1 = Border(_mm256_add_epi32(i0, one), z.n);
  } else {
    a.i0 = Clamp(i0, z.max);
    a.i1 = Clamp(_mm256_add_epi32(i0, one), z.max);
  }
  return a;
}

// NearestAxis of sampler.cc for mode M on 8 lanes.
template <int M>
PS1X_LANES_ATTR inline VI NearestAxis(V s, const Size& z) {
  if constexpr (M == kWrapPow2) {
    return _mm256_and_si256(ToInt(Floor(_mm256_mul_ps(s, z.nf))), z.max);
  } else if constexpr (M == kWrapOther) {
    const V below_one = _mm256_set1_ps(1.0f - 0x1p-24f);
    const V f = _mm256_sub_ps(s, Floor(s));
    const V fs = SelectLess(f, below_one, f, below_one);
    return Clamp(ToInt(_mm256_mul_ps(fs, z.nf)), z.max);
  } else if constexpr (M == kClamp) {
    return Clamp(ToInt(_mm256_mul_ps(s, z.nf)), z.max);
  } else if constexpr (M == kBorder) {
    return Border(ToInt(Floor(_mm256_mul_ps(s, z.nf))), z.n);
  } else {
    return Clamp(ToInt(_mm256_mul_ps(LavapipeMirror(s), z.nf)), z.max);
  }
}

// The element of texel (x, y), or -1 (the border colour) where a border axis gave -1.
template <bool kAnyBorder>
PS1X_LANES_ATTR inline VI Element(VI x, VI y, VI width) {
  const VI e = _mm256_add_epi32(_mm256_mullo_epi32(y, width), x);
  if constexpr (!kAnyBorder) return e;
  const VI off = _mm256_or_si256(_mm256_srai_epi32(x, 31), _mm256_srai_epi32(y, 31));
  return _mm256_or_si256(e, off);
}

template <bool kAnyBorder>
PS1X_LANES_ATTR inline __m128 Load(const Image& im, int32_t e) {
  if constexpr (kAnyBorder) {
    if (e < 0) return _mm_loadu_ps(im.border);
  }
  return _mm_loadu_ps(im.texels[size_t(e)].data());
}

// Lanes [at, at + count) of out from the results r[0..3] of 4 lanes (count <= 4).
PS1X_LANES_ATTR inline void Store(__m128 r0, __m128 r1, __m128 r2, __m128 r3, float* const out[4],
                                  int at, int count) {
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  if (count == 4) {
    _mm_storeu_ps(out[0] + at, r0);
    _mm_storeu_ps(out[1] + at, r1);
    _mm_storeu_ps(out[2] + at, r2);
    _mm_storeu_ps(out[3] + at, r3);
    return;
  }
  alignas(16) float t[4][4];
  _mm_store_ps(t[0], r0);
  _mm_store_ps(t[1], r1);
  _mm_store_ps(t[2], r2);
  _mm_store_ps(t[3], r3);
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < count; ++i) out[c][at + i] = t[c][i];
}

// Coordinates of lanes [b, b + 8), zero past n.
PS1X_LANES_ATTR inline V LoadCoord(const float* c, int b, int n) {
  if (b + 8 <= n) return _mm256_loadu_ps(c + b);
  alignas(32) float t[8] = {};
  for (int i = b; i < n; ++i) t[i - b] = c[i];
  return _mm256_load_ps(t);
}

PS1X_LANES_ATTR inline Size SizeOf(int n) {
  return {_mm256_set1_epi32(n), _mm256_set1_epi32(n - 1), _mm256_set1_ps(static_cast<float>(n))};
}

PS1X_LANES_ATTR inline V Lerp8(V w, V a, V b) {
  return _mm256_fmadd_ps(w, _mm256_sub_ps(b, a), a);
}

// The 4-component results of lanes 2p and 2p + 1 in the halves of pair[p], p = 0..3, as four
// 8-lane channel vectors: the halves regrouped as (0, 4), (1, 5), (2, 6), (3, 7), then each
// 128-bit half transposed as _MM_TRANSPOSE4_PS does.
PS1X_LANES_ATTR inline void TransposePairs(const V pair[4], V channel[4]) {
  const V q0 = _mm256_permute2f128_ps(pair[0], pair[2], 0x20);  // lanes 0 | 4
  const V q1 = _mm256_permute2f128_ps(pair[0], pair[2], 0x31);  // lanes 1 | 5
  const V q2 = _mm256_permute2f128_ps(pair[1], pair[3], 0x20);  // lanes 2 | 6
  const V q3 = _mm256_permute2f128_ps(pair[1], pair[3], 0x31);  // lanes 3 | 7
  const V t0 = _mm256_unpacklo_ps(q0, q1);
  const V t1 = _mm256_unpackhi_ps(q0, q1);
  const V t2 = _mm256_unpacklo_ps(q2, q3);
  const V t3 = _mm256_unpackhi_ps(q2, q3);
  channel[0] = _mm256_shuffle_ps(t0, t2, 0x44);
  channel[1] = _mm256_shuffle_ps(t0, t2, 0xEE);
  channel[2] = _mm256_shuffle_ps(t1, t3, 0x44);
  channel[3] = _mm256_shuffle_ps(t1, t3, 0xEE);
}

// Two lanes' texels (lane a in the low half, lane b in the high half).
template <bool kAnyBorder>
PS1X_LANES_ATTR inline V LoadPair(const Image& im, int32_t a, int32_t b) {
  return _mm256_set_m128(Load<kAnyBorder>(im, b), Load<kAnyBorder>(im, a));
}

// Every lane of a block of 8 is computed (a lane past n has coordinate 0, whose texel indices
// are valid like any other's) and only the lanes below n are stored. Two lanes share each
// 8-wide lerp, one in each 128-bit half: the same fma(w, b - a, a) per component.
template <int MX, int MY>
PS1X_LANES_ATTR void Linear2d(const Image& im, const float* const coord[4], int n,
                              float* const out[4]) {
  constexpr bool kAnyBorder = MX == kBorder || MY == kBorder;
  const Size sx = SizeOf(im.width), sy = SizeOf(im.height);
  const VI width = _mm256_set1_epi32(im.width);
  alignas(32) int32_t e[4][8];
  for (int b = 0; b < n; b += 8) {
    const AxisLanes ax = LinearAxis<MX>(LoadCoord(coord[0], b, n), sx);
    const AxisLanes ay = LinearAxis<MY>(LoadCoord(coord[1], b, n), sy);
    _mm256_store_si256(reinterpret_cast<VI*>(e[0]), Element<kAnyBorder>(ax.i0, ay.i0, width));
    _mm256_store_si256(reinterpret_cast<VI*>(e[1]), Element<kAnyBorder>(ax.i1, ay.i0, width));
    _mm256_store_si256(reinterpret_cast<VI*>(e[2]), Element<kAnyBorder>(ax.i0, ay.i1, width));
    _mm256_store_si256(reinterpret_cast<VI*>(e[3]), Element<kAnyBorder>(ax.i1, ay.i1, width));
    V pair[4];
    for (int p = 0; p < 4; ++p) {
      const int i = 2 * p;
      const VI spread = _mm256_setr_epi32(i, i, i, i, i + 1, i + 1, i + 1, i + 1);
      const V vx = _mm256_permutevar8x32_ps(ax.w, spread);
      const V vy = _mm256_permutevar8x32_ps(ay.w, spread);
      const V r0 = Lerp8(vx, LoadPair<kAnyBorder>(im, e[0][i], e[0][i + 1]),
                         LoadPair<kAnyBorder>(im, e[1][i], e[1][i + 1]));
      const V r1 = Lerp8(vx, LoadPair<kAnyBorder>(im, e[2][i], e[2][i + 1]),
                         LoadPair<kAnyBorder>(im, e[3][i], e[3][i + 1]));
      pair[p] = Lerp8(vy, r0, r1);
    }
    V channel[4];
    TransposePairs(pair, channel);
    if (b + 8 <= n) {
      for (int c = 0; c < 4; ++c) _mm256_storeu_ps(out[c] + b, channel[c]);
    } else {
      alignas(32) float t[8];
      for (int c = 0; c < 4; ++c) {
        _mm256_store_ps(t, channel[c]);
        for (int i = b; i < n; ++i) out[c][i] = t[i - b];
      }
    }
  }
}

template <int MX, int MY>
PS1X_LANES_ATTR void Point2d(const Image& im, const float* const coord[4], int n,
                             float* const out[4]) {
  constexpr bool kAnyBorder = MX == kBorder || MY == kBorder;
  const Size sx = SizeOf(im.width), sy = SizeOf(im.height);
  const VI width = _mm256_set1_epi32(im.width);
  alignas(32) int32_t e[8];
  for (int b = 0; b < n; b += 8) {
    const VI x = NearestAxis<MX>(LoadCoord(coord[0], b, n), sx);
    const VI y = NearestAxis<MY>(LoadCoord(coord[1], b, n), sy);
    _mm256_store_si256(reinterpret_cast<VI*>(e), Element<kAnyBorder>(x, y, width));
    const int m = std::min(8, n - b);
    for (int q = 0; q < m; q += 4)
      Store(Load<kAnyBorder>(im, e[q]), Load<kAnyBorder>(im, e[q + 1]),
            Load<kAnyBorder>(im, e[q + 2]), Load<kAnyBorder>(im, e[q + 3]), out, b + q,
            std::min(4, m - q));
  }
}
#endif

template <bool kLinear, int MX, int MY>
PS1X_LANES_ATTR void Run(const Image& im, const float* const coord[4], int n, float* const out[4]) {
  if constexpr (kLinear) {
    Linear2d<MX, MY>(im, coord, n, out);
  } else {
    Point2d<MX, MY>(im, coord, n, out);
  }
}

template <bool kLinear, int MX>
PS1X_LANES_ATTR void RunY(int my, const Image& im, const float* const coord[4], int n,
                          float* const out[4]) {
  switch (my) {
    case kWrapPow2:
      return Run<kLinear, MX, kWrapPow2>(im, coord, n, out);
    case kWrapOther:
      return Run<kLinear, MX, kWrapOther>(im, coord, n, out);
    case kClamp:
      return Run<kLinear, MX, kClamp>(im, coord, n, out);
    case kBorder:
      return Run<kLinear, MX, kBorder>(im, coord, n, out);
    default:
      return Run<kLinear, MX, kMirror>(im, coord, n, out);
  }
}

template <bool kLinear>
PS1X_LANES_ATTR void RunXY(int mx, int my, const Image& im, const float* const coord[4], int n,
                           float* const out[4]) {
  switch (mx) {
    case kWrapPow2:
      return RunY<kLinear, kWrapPow2>(my, im, coord, n, out);
    case kWrapOther:
      return RunY<kLinear, kWrapOther>(my, im, coord, n, out);
    case kClamp:
      return RunY<kLinear, kClamp>(my, im, coord, n, out);
    case kBorder:
      return RunY<kLinear, kBorder>(my, im, coord, n, out);
    default:
      return RunY<kLinear, kMirror>(my, im, coord, n, out);
  }
}

int ModeOf(AddressMode mode, int size) {
  switch (mode) {
    case AddressMode::kWrap:
      return (size & (size - 1)) == 0 ? kWrapPow2 : kWrapOther;
    case AddressMode::kClamp:
      return kClamp;
    case AddressMode::kBorder:
      return kBorder;
    case AddressMode::kMirror:
      break;
  }
  return kMirror;
}

}  // namespace

// A valid 2d texture sampled with FilterMath::kLavapipe.
PS1X_LANES_ATTR void Lavapipe2d(const Texture& texture, const SamplerState& sampler,
                                const float* const coord[4], int n, float* const out[4]) {
  const Image im{texture.texels.data(),
                 sampler.border.data(),
                 texture.width,
                 texture.height,
                 static_cast<float>(texture.width),
                 static_cast<float>(texture.height)};
  const int mx = ModeOf(sampler.address[0], texture.width);
  const int my = ModeOf(sampler.address[1], texture.height);
  if (sampler.filter == Filter::kLinear) {
    RunXY<true>(mx, my, im, coord, n, out);
  } else {
    RunXY<false>(mx, my, im, coord, n, out);
  }
}

}  // namespace ps1x::tex::lanes::PS1X_LANES_NS
