#include "runtime/texture/sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace ps1x::tex {
namespace {

constexpr float kMaxUnnormalized = 16777216.0f;  // 2^24

// s * n for the kFloat/kFixed paths, made safe to convert to an integer.
float Unnormalize(float s, int n) {
  float x = s * static_cast<float>(n);
  if (std::isnan(x)) return 0.0f;
  if (x < -kMaxUnnormalized) return -kMaxUnnormalized;
  if (x > kMaxUnnormalized) return kMaxUnnormalized;
  return x;
}

// x86's float-to-int32 conversion: out of range and NaN give INT32_MIN.
int32_t ToInt(float f) {
  if (!(f >= -2147483648.0f && f < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(f);
}

// The wrapped texel index, or -1 for a border texel.
int Wrap(int64_t i, int n, AddressMode mode) {
  switch (mode) {
    case AddressMode::kWrap: {
      int64_t r = i % n;
      return static_cast<int>(r < 0 ? r + n : r);
    }
    case AddressMode::kClamp:
      return static_cast<int>(i < 0 ? 0 : i >= n ? n - 1 : i);
    case AddressMode::kMirror: {
      int64_t two_n = int64_t{2} * n;
      int64_t t = i % two_n;
      if (t < 0) t += two_n;
      return static_cast<int>(t < n ? t : two_n - 1 - t);
    }
    case AddressMode::kBorder:
      return i < 0 || i >= n ? -1 : static_cast<int>(i);
  }
  return 0;
}

int Border(int64_t i, int n) {
  return i < 0 || i >= n ? -1 : static_cast<int>(i);
}

// One axis of a linear lookup: two texel indices (-1 = border) and the weight of i1.
struct Axis {
  int i0 = 0;
  int i1 = 0;
  float w = 0.0f;
};

// llvmpipe's lp_build_coord_mirror: the mirrored coordinate in [0, 1] (NaN gives 0).
float LavapipeMirror(float s) {
  const float h = s * 0.5f;
  const float d = h - std::nearbyint(h);
  const float m = std::fabs(d + d);
  return std::isnan(m) ? 0.0f : m;
}

// llvmpipe's lp_build_sample_wrap_linear (sampler.h).
Axis LavapipeAxis(float s, int n, AddressMode mode) {
  const float nf = static_cast<float>(n);
  Axis a;
  switch (mode) {
    case AddressMode::kWrap: {
      if ((n & (n - 1)) == 0) {
        const float x = (s * nf) - 0.5f;
        const float fl = std::floor(x);
        const int32_t i0 = ToInt(fl);
        a.w = x - fl;
        a.i0 = static_cast<int>(i0 & (n - 1));
        a.i1 = static_cast<int>(static_cast<int32_t>(static_cast<uint32_t>(i0) + 1u) & (n - 1));
      } else {
        const float f = s - std::floor(s);
        const float x = (f * nf) - 0.5f;
        const float fl = std::floor(x);
        int32_t i0 = ToInt(fl);
        a.w = x - fl;
        if (!(x >= 0.0f)) i0 = n - 1;
        a.i0 = static_cast<int>(std::clamp<int32_t>(i0, 0, n - 1));
        a.i1 = i0 == n - 1 ? 0 : std::clamp<int32_t>(i0 + 1, 0, n - 1);
      }
      return a;
    }
    case AddressMode::kClamp: {
      float x = s * nf;
      x = std::isnan(x) ? nf : std::min(x, nf);
      x = std::max(x - 0.5f, 0.0f);
      const float fl = std::floor(x);
      const int32_t i0 = ToInt(fl);
      a.w = x - fl;
      a.i0 = static_cast<int>(std::clamp<int32_t>(i0, 0, n - 1));
      a.i1 = static_cast<int>(std::min<int64_t>(int64_t{i0} + 1, n - 1));
      return a;
    }
    case AddressMode::kBorder: {
      const float x = (s * nf) - 0.5f;
      const float fl = std::floor(x);
      const int32_t i0 = ToInt(fl);
      a.w = x - fl;
      a.i0 = Border(i0, n);
      a.i1 = Border(int64_t{i0} + 1, n);
      return a;
    }
    case AddressMode::kMirror: {
      const float x = (LavapipeMirror(s) * nf) - 0.5f;
      const float fl = std::floor(x);
      const int32_t i0 = ToInt(fl);
      a.w = x - fl;
      a.i0 = static_cast<int>(std::clamp<int32_t>(i0, 0, n - 1));
      a.i1 = static_cast<int>(std::clamp<int64_t>(int64_t{i0} + 1, 0, n - 1));
      return a;
    }
  }
  return a;
}

// llvmpipe's lp_build_sample_wrap_nearest (sampler.h): the texel index of a point lookup,
// or -1 for a border texel.
int LavapipeNearest(float s, int n, AddressMode mode) {
  const float nf = static_cast<float>(n);
  switch (mode) {
    case AddressMode::kWrap: {
      if ((n & (n - 1)) == 0) return static_cast<int>(ToInt(std::floor(s * nf)) & (n - 1));
      // fract, kept below 1 (NaN gives the largest float below 1).
      constexpr float kBelowOne = 1.0f - 0x1p-24f;
      const float f = s - std::floor(s);
      const float fs = f < kBelowOne ? f : kBelowOne;
      return std::clamp<int32_t>(ToInt(fs * nf), 0, n - 1);
    }
    case AddressMode::kClamp:
      return std::clamp<int32_t>(ToInt(s * nf), 0, n - 1);
    case AddressMode::kBorder:
      return Border(ToInt(std::floor(s * nf)), n);
    case AddressMode::kMirror:
      return std::clamp<int32_t>(ToInt(LavapipeMirror(s) * nf), 0, n - 1);
  }
  return 0;
}

// Fixed-point sub-texel weights (sampler.h).
Axis FixedAxis(float s, int n, AddressMode mode, int bits) {
  const float scaled = Unnormalize(s, n) * std::ldexp(1.0f, bits);  // exact: a power of two
  const int64_t x = static_cast<int64_t>(std::floor(scaled)) - (int64_t{1} << (bits - 1));
  const int64_t i0 = x >> bits;  // floor division
  const int64_t frac = x & ((int64_t{1} << bits) - 1);
  Axis a;
  a.i0 = Wrap(i0, n, mode);
  a.i1 = Wrap(i0 + 1, n, mode);
  a.w = std::ldexp(static_cast<float>(frac), -bits);
  return a;
}

// Plain float32 weights (sampler.h, kFloat).
Axis FloatAxis(float s, int n, AddressMode mode) {
  const float x = Unnormalize(s, n) - 0.5f;
  const float fl = std::floor(x);
  Axis a;
  a.i0 = Wrap(static_cast<int64_t>(fl), n, mode);
  a.i1 = Wrap(static_cast<int64_t>(fl) + 1, n, mode);
  a.w = x - fl;
  return a;
}

Axis LinearAxis(float s, int n, AddressMode mode, const FilterModel& fm) {
  switch (fm.math) {
    case FilterMath::kLavapipe:
      return LavapipeAxis(s, n, mode);
    case FilterMath::kFixed:
      return FixedAxis(s, n, mode, std::clamp(fm.subtexel_bits, 1, 16));
    case FilterMath::kFloat:
      break;
  }
  return FloatAxis(s, n, mode);
}

const Float4& Texel(const Texture& t, const SamplerState& s, int x, int y, int z, int face) {
  if (x < 0 || y < 0 || z < 0) return s.border;
  return t.At(x, y, z, face);
}

// llvmpipe's float lerp: v0 + w * (v1 - v0) with the multiply-add fused.
Float4 Lerp(float w, const Float4& a, const Float4& b) {
  Float4 r;
  for (int c = 0; c < 4; ++c) r[c] = std::fma(w, b[c] - a[c], a[c]);
  return r;
}

void Accumulate(Float4& acc, float w, const Float4& texel, bool first) {
  for (int c = 0; c < 4; ++c) acc[c] = first ? w * texel[c] : acc[c] + (w * texel[c]);
}

// The kFloat blend of 2^dims taps; `ax` holds the axes, taps are fetched by `fetch(i, j, k)`.
template <typename Fetch>
Float4 WeightedSum(const Axis* ax, int dims, Fetch fetch) {
  Float4 acc{};
  bool first = true;
  for (int k = 0; k < (dims > 2 ? 2 : 1); ++k) {
    for (int j = 0; j < (dims > 1 ? 2 : 1); ++j) {
      for (int i = 0; i < 2; ++i) {
        float w = i ? ax[0].w : 1.0f - ax[0].w;
        if (dims > 1) w = w * (j ? ax[1].w : 1.0f - ax[1].w);
        if (dims > 2) w = w * (k ? ax[2].w : 1.0f - ax[2].w);
        Accumulate(acc, w, fetch(i, j, k), first);
        first = false;
      }
    }
  }
  return acc;
}

// The lerp blend (kLavapipe, kFixed): x first, then y, then z.
template <typename Fetch>
Float4 LerpBlend(const Axis* ax, int dims, Fetch fetch) {
  auto row = [&](int j, int k) { return Lerp(ax[0].w, fetch(0, j, k), fetch(1, j, k)); };
  if (dims == 1) return row(0, 0);
  auto slice = [&](int k) { return Lerp(ax[1].w, row(0, k), row(1, k)); };
  if (dims == 2) return slice(0);
  return Lerp(ax[2].w, slice(0), slice(1));
}

// Samples a 1d/2d/3d image (or one cube face) with per-axis state; `dims` is 1, 2 or 3.
Float4 SampleImage(const Texture& t, const SamplerState& s, const float* coord, int dims, int face,
                   const AddressMode* modes, const FilterModel& fm) {
  const int sizes[3] = {t.width, t.height, t.depth};
  if (s.filter == Filter::kPoint) {
    int idx[3] = {0, 0, 0};
    for (int d = 0; d < dims; ++d)
      idx[d] = fm.math == FilterMath::kLavapipe
                   ? LavapipeNearest(coord[d], sizes[d], modes[d])
                   : Wrap(static_cast<int64_t>(std::floor(Unnormalize(coord[d], sizes[d]))),
                          sizes[d], modes[d]);
    return Texel(t, s, idx[0], idx[1], idx[2], face);
  }
  Axis ax[3];
  for (int d = 0; d < dims; ++d) ax[d] = LinearAxis(coord[d], sizes[d], modes[d], fm);
  auto fetch = [&](int i, int j, int k) -> const Float4& {
    return Texel(t, s, i ? ax[0].i1 : ax[0].i0, dims > 1 ? (j ? ax[1].i1 : ax[1].i0) : 0,
                 dims > 2 ? (k ? ax[2].i1 : ax[2].i0) : 0, face);
  };
  if (fm.math == FilterMath::kFloat) return WeightedSum(ax, dims, fetch);
  return LerpBlend(ax, dims, fetch);
}

// One tap of a seamless cube lookup: face and texel.
struct CubeTap {
  int face = 0;
  int x = 0;
  int y = 0;
};

// The tap (x, y) of `face` that falls off the face's edge, read from the adjacent face
// (llvmpipe's lp_build_cube_new_coords; Vulkan "Cube Map Edge Handling"). `edge` is 0 for
// x < 0, 1 for x > max, 2 for y < 0, 3 for y > max; `x` and `y` are the tap's coordinates
// (for an x edge `y` is within [0, max], for a y edge `x` is).
// Coordinates reach here as llvmpipe computes them, in 32-bit integers that wrap (a
// coordinate too large to convert is INT32_MIN, and the tap next to it INT32_MIN + 1, which
// is not flagged as off the face); the differences below wrap as they do, without overflow.
CubeTap AcrossEdge(int face, int edge, int x, int y, int max) {
  auto minus = [](int a, int b) { return int(uint32_t(a) - uint32_t(b)); };
  // Faces 0..5: +X, -X, +Y, -Y, +Z, -Z.
  static constexpr int kNext[6][4] = {
      {4, 5, 2, 3}, {5, 4, 2, 3}, {1, 0, 5, 4}, {1, 0, 4, 5}, {1, 0, 2, 3}, {0, 1, 2, 3},
  };
  CubeTap tap;
  tap.face = kNext[face][edge];
  const int f = face;
  switch (edge) {
    case 0:    // x < 0
    case 1: {  // x > max
      const bool yface = f == 2 || f == 3;
      int nx1 = yface ? (f == 2 ? minus(max, y) : y) : 0;  // the x > max column
      tap.x = edge == 1 ? nx1 : minus(max, nx1);
      tap.y = yface ? (f == 2 ? 0 : max) : y;
      break;
    }
    case 2:    // y < 0
    case 3: {  // y > max
      const bool odd = (f & 1) != 0;
      const bool yface = f == 2 || f == 3;
      const int nx3 = f > 1 ? (odd ? minus(max, x) : x) : (odd ? 0 : max);
      const int ny3 = f > 1 ? (odd ? max : 0) : (odd ? minus(max, x) : x);
      tap.x = edge == 3 ? nx3 : (yface ? minus(max, nx3) : nx3);
      tap.y = edge == 3 ? ny3 : (yface ? ny3 : minus(max, ny3));
      break;
    }
  }
  return tap;
}

// llvmpipe's seamless bilinear cube lookup (sampler.h).
Float4 SampleCubeSeamless(const Texture& t, float s, float tc, int face) {
  const int n = t.width;
  const int max = n - 1;
  const float nf = static_cast<float>(n);
  auto axis = [&](float c, int* i0, float* w) {
    const float cm = std::isnan(c) ? 0.0f : std::max(c, 0.0f);
    const float x = (cm * nf) - 0.5f;
    const float fl = std::floor(x);
    *i0 = ToInt(fl);
    *w = x - fl;
  };
  int x0, y0;
  float wx, wy;
  axis(s, &x0, &wx);
  axis(tc, &y0, &wy);
  const int x1 = x0 + 1, y1 = y0 + 1;
  const bool off[4] = {x0<0, x1> max, y0<0, y1> max};
  const int y0c = std::max(y0, 0), y1c = std::min(y1, max);
  // Taps T00 = (x0, y0), T10 = (x1, y0), T01 = (x0, y1), T11 = (x1, y1).
  CubeTap tap[2][2];
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const int x = i ? x1 : x0;
      const int y = j ? y1 : y0;
      const int yc = j ? y1c : y0c;
      CubeTap& tp = tap[i][j];
      if (off[i]) {
        tp = AcrossEdge(face, i, x, yc, max);
      } else if (off[2 + j]) {
        tp = AcrossEdge(face, 2 + j, x, y, max);
      } else {
        tp = {face, x, yc};
      }
    }
  }
  auto fetch = [&](int i, int j) -> const Float4& {
    const CubeTap& tp = tap[i][j];
    return t.At(std::clamp(tp.x, 0, max), std::clamp(tp.y, 0, max), 0, tp.face);
  };
  const bool corner = (off[0] || off[1]) && (off[2] || off[3]);
  if (!corner) {
    const Float4 r0 = Lerp(wx, fetch(0, 0), fetch(1, 0));
    const Float4 r1 = Lerp(wx, fetch(0, 1), fetch(1, 1));
    return Lerp(wy, r0, r1);
  }
  const float wx0 = 1.0f - wx, wy0 = 1.0f - wy;
  float w[2][2] = {{wx0 * wy0, wx0 * wy}, {wx * wy0, wx * wy}};  // w[i][j]
  const int ci = off[0] ? 0 : 1, cj = off[2] ? 0 : 1;
  const float third = w[ci][cj] * (1.0f / 3.0f);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) w[i][j] = (i == ci && j == cj) ? 0.0f : w[i][j] + third;
  Float4 acc;
  const int order[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  for (int k = 0; k < 4; ++k) {
    const int i = order[k][0], j = order[k][1];
    for (int c = 0; c < 4; ++c) {
      const float term = w[i][j] * fetch(i, j)[c];
      acc[c] = k == 0 ? term : term + acc[c];
    }
  }
  return acc;
}

bool SignBit(float v) {
  return std::signbit(v);
}

}  // namespace

CubeFaceCoord SelectCubeFace(float x, float y, float z, CubeTieRule rule) {
  const float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  int axis;  // 0 x, 1 y, 2 z
  if (rule == CubeTieRule::kZYX) {
    // llvmpipe: z when |z| >= max(|x|, |y|), else x when |x| > |y|, else y.
    const float mxy = std::isnan(ax) ? ay : std::isnan(ay) ? ax : std::max(ax, ay);
    if (az >= mxy)
      axis = 2;
    else
      axis = ax > ay ? 0 : 1;
  } else {
    axis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
  }
  CubeFaceCoord out;
  float ma, sc, tc;
  switch (axis) {
    case 0:
      ma = x;
      out.face = SignBit(x) ? 1 : 0;
      sc = SignBit(x) ? z : -z;
      tc = -y;
      break;
    case 1:
      ma = y;
      out.face = SignBit(y) ? 3 : 2;
      sc = x;
      tc = SignBit(y) ? -z : z;
      break;
    default:
      ma = z;
      out.face = SignBit(z) ? 5 : 4;
      sc = SignBit(z) ? -x : x;
      tc = -y;
      break;
  }
  const float am = std::fabs(ma);
  const float k = am > 0.0f ? 0.5f / am : 0.0f;
  out.s = (sc * k) + 0.5f;
  out.t = (tc * k) + 0.5f;
  return out;
}

bool OnCubeTie(float x, float y, float z) {
  const float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  const float m = std::max({ax, ay, az});
  if (!(m > 0.0f)) return false;  // zero or NaN: no face is better defined
  return (ax == m) + (ay == m) + (az == m) >= 2;
}

Float4 SampleTexture(const Texture& texture, const SamplerState& sampler, const float* coord,
                     const FilterModel& filter) {
  switch (texture.type) {
    case TextureType::k1d:
      return SampleImage(texture, sampler, coord, 1, 0, sampler.address.data(), filter);
    case TextureType::k2d:
      return SampleImage(texture, sampler, coord, 2, 0, sampler.address.data(), filter);
    case TextureType::k3d:
      return SampleImage(texture, sampler, coord, 3, 0, sampler.address.data(), filter);
    case TextureType::kCube: {
      CubeFaceCoord fc = SelectCubeFace(coord[0], coord[1], coord[2], filter.cube_ties);
      if (sampler.filter == Filter::kLinear && filter.math == FilterMath::kLavapipe)
        return SampleCubeSeamless(texture, fc.s, fc.t, fc.face);
      const float st[2] = {fc.s, fc.t};
      constexpr AddressMode kEdge[3] = {AddressMode::kClamp, AddressMode::kClamp,
                                        AddressMode::kClamp};
      return SampleImage(texture, sampler, st, 2, fc.face, kEdge, filter);
    }
  }
  return {0, 0, 0, 1};
}

Float4 Sample(const StageState& stage, const float* coord, const FilterModel& filter) {
  if (!stage.texture || !stage.texture->Valid()) return {0, 0, 0, 1};
  return SampleTexture(*stage.texture, stage.sampler, coord, filter);
}

}  // namespace ps1x::tex
