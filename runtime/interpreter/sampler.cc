#include "runtime/interpreter/sampler.h"

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

namespace ps1x::interp {
namespace {

constexpr float kMaxUnnormalized = 16777216.0f;  // 2^24

// x = s * n, made safe to convert to an integer (sampler.h).
float Unnormalize(float s, int n) {
  float x = s * static_cast<float>(n);
  if (std::isnan(x)) return 0.0f;
  if (x < -kMaxUnnormalized) return -kMaxUnnormalized;
  if (x > kMaxUnnormalized) return kMaxUnnormalized;
  return x;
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

// One axis of a lookup: up to two texel indices (-1 = border) and their weights.
struct Axis {
  int i0 = 0;
  int i1 = 0;
  float w0 = 1.0f;  // weight of i0
  float w1 = 0.0f;  // weight of i1
};

Axis MakeAxis(float s, int n, Filter filter, AddressMode mode, int weight_bits) {
  float x = Unnormalize(s, n);
  Axis axis;
  if (filter == Filter::kPoint) {
    axis.i0 = axis.i1 = Wrap(static_cast<int64_t>(std::floor(x)), n, mode);
    return axis;
  }
  float xs = x - 0.5f;
  float f = std::floor(xs);
  float a = xs - f;
  if (weight_bits > 0) {
    float scale = std::ldexp(1.0f, weight_bits);
    a = std::floor(a * scale) / scale;
  }
  int64_t i = static_cast<int64_t>(f);
  axis.i0 = Wrap(i, n, mode);
  axis.i1 = Wrap(i + 1, n, mode);
  axis.w0 = 1.0f - a;
  axis.w1 = a;
  return axis;
}

const Float4& Texel(const Texture& t, const SamplerState& s, int x, int y, int z, int face) {
  if (x < 0 || y < 0 || z < 0) return s.border;
  return t.At(x, y, z, face);
}

void Accumulate(Float4& acc, float w, const Float4& texel, bool first) {
  for (int c = 0; c < 4; ++c) acc[c] = first ? w * texel[c] : acc[c] + (w * texel[c]);
}

// Samples a 1d/2d/3d image (or one cube face) with per-axis state; `dims` is 1, 2 or 3.
Float4 SampleImage(const Texture& t, const SamplerState& s, const float* coord, int dims, int face,
                   const AddressMode* modes) {
  const int sizes[3] = {t.width, t.height, t.depth};
  Axis axes[3];
  for (int d = 0; d < 3; ++d) {
    if (d < dims) axes[d] = MakeAxis(coord[d], sizes[d], s.filter, modes[d], s.weight_bits);
  }
  if (s.filter == Filter::kPoint) return Texel(t, s, axes[0].i0, axes[1].i0, axes[2].i0, face);
  Float4 acc{};
  if (dims == 1) {
    Accumulate(acc, axes[0].w0, Texel(t, s, axes[0].i0, 0, 0, face), true);
    Accumulate(acc, axes[0].w1, Texel(t, s, axes[0].i1, 0, 0, face), false);
    return acc;
  }
  if (dims == 2) {
    const Axis& a = axes[0];
    const Axis& b = axes[1];
    Accumulate(acc, a.w0 * b.w0, Texel(t, s, a.i0, b.i0, 0, face), true);
    Accumulate(acc, a.w1 * b.w0, Texel(t, s, a.i1, b.i0, 0, face), false);
    Accumulate(acc, a.w0 * b.w1, Texel(t, s, a.i0, b.i1, 0, face), false);
    Accumulate(acc, a.w1 * b.w1, Texel(t, s, a.i1, b.i1, 0, face), false);
    return acc;
  }
  bool first = true;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        float wi = i ? axes[0].w1 : axes[0].w0;
        float wj = j ? axes[1].w1 : axes[1].w0;
        float wk = k ? axes[2].w1 : axes[2].w0;
        int x = i ? axes[0].i1 : axes[0].i0;
        int y = j ? axes[1].i1 : axes[1].i0;
        int z = k ? axes[2].i1 : axes[2].i0;
        Accumulate(acc, (wi * wj) * wk, Texel(t, s, x, y, z, face), first);
        first = false;
      }
    }
  }
  return acc;
}

}  // namespace

CubeFaceCoord SelectCubeFace(float x, float y, float z) {
  const glm::vec3 dir(x, y, z);
  const glm::vec3 mag = glm::abs(dir);
  CubeFaceCoord out;
  float sc, tc, ma;
  if (mag.x >= mag.y && mag.x >= mag.z) {
    ma = mag.x;
    if (dir.x >= 0) {
      out.face = 0, sc = -dir.z, tc = -dir.y;
    } else {
      out.face = 1, sc = dir.z, tc = -dir.y;
    }
  } else if (mag.y >= mag.z) {
    ma = mag.y;
    if (dir.y >= 0) {
      out.face = 2, sc = dir.x, tc = dir.z;
    } else {
      out.face = 3, sc = dir.x, tc = -dir.z;
    }
  } else {
    ma = mag.z;
    if (dir.z >= 0) {
      out.face = 4, sc = dir.x, tc = -dir.y;
    } else {
      out.face = 5, sc = -dir.x, tc = -dir.y;
    }
  }
  out.s = (0.5f * (sc / ma)) + 0.5f;
  out.t = (0.5f * (tc / ma)) + 0.5f;
  return out;
}

Float4 SampleTexture(const Texture& texture, const SamplerState& sampler, const float* coord) {
  switch (texture.type) {
    case TextureType::k1D:
      return SampleImage(texture, sampler, coord, 1, 0, sampler.address.data());
    case TextureType::k2D:
      return SampleImage(texture, sampler, coord, 2, 0, sampler.address.data());
    case TextureType::k3D:
      return SampleImage(texture, sampler, coord, 3, 0, sampler.address.data());
    case TextureType::kCube: {
      CubeFaceCoord fc = SelectCubeFace(coord[0], coord[1], coord[2]);
      const float st[2] = {fc.s, fc.t};
      constexpr AddressMode kEdge[3] = {AddressMode::kClamp, AddressMode::kClamp,
                                        AddressMode::kClamp};
      return SampleImage(texture, sampler, st, 2, fc.face, kEdge);
    }
  }
  return {0, 0, 0, 1};
}

Float4 Sample(const StageState& stage, const float* coord) {
  if (!stage.texture || !stage.texture->Valid()) return {0, 0, 0, 1};
  return SampleTexture(*stage.texture, stage.sampler, coord);
}

}  // namespace ps1x::interp
