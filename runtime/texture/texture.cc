#include "runtime/texture/texture.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace ps1x::tex {
namespace {

struct FormatRow {
  TexelFormat format;
  std::string_view name;
  int components;
  // Per component: bits and signedness; bits 0 = float32.
  int bits[4];
  bool is_signed[4];
};

constexpr FormatRow kFormats[] = {
    {TexelFormat::kRgba8, "rgba8", 4, {8, 8, 8, 8}, {false, false, false, false}},
    {TexelFormat::kV8u8, "v8u8", 2, {8, 8, 0, 0}, {true, true, false, false}},
    {TexelFormat::kQ8w8v8u8, "q8w8v8u8", 4, {8, 8, 8, 8}, {true, true, true, true}},
    {TexelFormat::kX8l8v8u8, "x8l8v8u8", 4, {8, 8, 8, 8}, {true, true, false, false}},
    {TexelFormat::kL6v5u5, "l6v5u5", 3, {5, 5, 6, 0}, {true, true, false, false}},
    {TexelFormat::kV16u16, "v16u16", 2, {16, 16, 0, 0}, {true, true, false, false}},
    {TexelFormat::kR16, "r16", 1, {16, 0, 0, 0}, {false, false, false, false}},
    {TexelFormat::kL16, "l16", 1, {16, 0, 0, 0}, {false, false, false, false}},
    {TexelFormat::kRgba32f, "rgba32f", 4, {0, 0, 0, 0}, {false, false, false, false}},
};

const FormatRow& Row(TexelFormat f) {
  for (const FormatRow& r : kFormats)
    if (r.format == f) return r;
  return kFormats[0];
}

int64_t ClampCode(double c, const CodeRange& r) {
  if (!(c >= r.min)) c = r.min;  // NaN reads as the minimum
  if (c > r.max) c = r.max;
  return static_cast<int64_t>(c);
}

}  // namespace

int ComponentCount(TexelFormat format) {
  return Row(format).components;
}

CodeRange ComponentRange(TexelFormat format, int i) {
  const FormatRow& row = Row(format);
  int bits = row.bits[i];
  if (bits == 0) return {-FLT_MAX, FLT_MAX};
  if (row.is_signed[i]) return {-std::ldexp(1.0, bits - 1), std::ldexp(1.0, bits - 1) - 1};
  return {0, std::ldexp(1.0, bits) - 1};
}

std::string_view FormatName(TexelFormat format) {
  return Row(format).name;
}

std::optional<TexelFormat> FormatFromName(std::string_view name) {
  for (const FormatRow& r : kFormats)
    if (r.name == name) return r.format;
  return std::nullopt;
}

float DecodeUnorm(int64_t code, int bits) {
  const float max = static_cast<float>((int64_t{1} << bits) - 1);
  return static_cast<float>(code) * (1.0f / max);
}

float DecodeSnorm(int64_t code, int bits) {
  const int64_t half = int64_t{1} << (bits - 1);
  if (code <= -half) return -1.0f;
  const float max = static_cast<float>(half - 1);
  return static_cast<float>(code) * (1.0f / max);
}

Float4 DecodeTexel(TexelFormat format, const double* codes) {
  const FormatRow& row = Row(format);
  float c[4] = {0, 0, 0, 0};
  for (int i = 0; i < row.components; ++i) {
    if (row.bits[i] == 0) {
      double v = codes[i];
      c[i] = std::isnan(v) ? 0.0f
                           : static_cast<float>(std::clamp(v, -double(FLT_MAX), double(FLT_MAX)));
      continue;
    }
    int64_t code = ClampCode(codes[i], ComponentRange(format, i));
    c[i] = row.is_signed[i] ? DecodeSnorm(code, row.bits[i]) : DecodeUnorm(code, row.bits[i]);
  }
  switch (format) {
    case TexelFormat::kRgba8:
    case TexelFormat::kQ8w8v8u8:
    case TexelFormat::kRgba32f:
      return {c[0], c[1], c[2], c[3]};
    case TexelFormat::kV8u8:
    case TexelFormat::kV16u16:
      return {c[0], c[1], 1.0f, 1.0f};
    case TexelFormat::kX8l8v8u8:
    case TexelFormat::kL6v5u5:
      return {c[0], c[1], c[2], 1.0f};
    case TexelFormat::kR16:
      return {c[0], 0.0f, 0.0f, 1.0f};
    case TexelFormat::kL16:
      return {c[0], c[0], c[0], 1.0f};
  }
  return {c[0], c[1], c[2], c[3]};
}

bool Texture::Valid() const {
  constexpr int kMaxSize = 1 << 14;  // Vulkan's maxImageDimension2D on common devices
  auto ok = [](int v) { return v >= 1 && v <= kMaxSize; };
  if (!ok(width) || !ok(height) || !ok(depth)) return false;
  switch (type) {
    case TextureType::k1d:
      if (height != 1 || depth != 1 || faces != 1) return false;
      break;
    case TextureType::k2d:
      if (depth != 1 || faces != 1) return false;
      break;
    case TextureType::k3d:
      if (faces != 1) return false;
      break;
    case TextureType::kCube:
      if (faces != 6 || depth != 1 || width != height) return false;
      break;
  }
  if (texels.size() != TexelCount()) return false;
  if (!codes.empty() && codes.size() != TexelCount() * ComponentCount(format)) return false;
  return true;
}

namespace {

Texture Shape(TextureType type, int width, int height, int depth) {
  Texture t;
  t.type = type;
  t.width = width;
  t.height = type == TextureType::k1d ? 1 : height;
  t.depth = type == TextureType::k3d ? depth : 1;
  t.faces = type == TextureType::kCube ? 6 : 1;
  return t;
}

}  // namespace

std::optional<Texture> MakeTexture(TextureType type, int width, int height, int depth,
                                   TexelFormat format, std::vector<double> codes) {
  Texture t = Shape(type, width, height, depth);
  t.format = format;
  int n = ComponentCount(format);
  constexpr int kMaxSize = 1 << 14;
  if (width < 1 || height < 1 || depth < 1 || width > kMaxSize || height > kMaxSize ||
      depth > kMaxSize || codes.size() != t.TexelCount() * n)
    return std::nullopt;
  t.texels.resize(t.TexelCount());
  for (size_t i = 0; i < t.texels.size(); ++i) t.texels[i] = DecodeTexel(format, &codes[i * n]);
  t.codes = std::move(codes);
  if (!t.Valid()) return std::nullopt;
  return t;
}

std::optional<Texture> MakeFloatTexture(TextureType type, int width, int height, int depth,
                                        std::vector<Float4> texels) {
  Texture t = Shape(type, width, height, depth);
  t.format = TexelFormat::kRgba32f;
  t.texels = std::move(texels);
  if (!t.Valid()) return std::nullopt;
  return t;
}

}  // namespace ps1x::tex
