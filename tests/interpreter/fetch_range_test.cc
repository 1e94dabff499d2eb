// tex::SampledRange (runtime/texture/fetch_range.h), which the value analysis takes as the
// interval of a fetch, holds every value a lookup returns: random textures at the extremes of
// each fixed-point format, every texture type, filter arithmetic (lavapipe's, float weights,
// fixed-point weights of 1 to 16 bits) and address mode, border colours up to 8 in magnitude,
// at random coordinates and at texel edges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "frontend/semantics/semantics.h"
#include "runtime/texture/fetch_range.h"
#include "runtime/texture/sampler.h"

namespace ps1x::tex {
namespace {

constexpr TexelFormat kFixedFormats[] = {
    TexelFormat::kRgba8,  TexelFormat::kV8u8,   TexelFormat::kQ8w8v8u8, TexelFormat::kX8l8v8u8,
    TexelFormat::kL6v5u5, TexelFormat::kV16u16, TexelFormat::kR16,      TexelFormat::kL16};

// A border colour: the bounds of the formats, values near 1 and near 8 a few ULPs either side,
// or a random one in [-8, 8].
float Border(std::mt19937& rng) {
  const float picks[] = {0.0f,
                         1.0f,
                         -1.0f,
                         8.0f,
                         -8.0f,
                         0.5f,
                         4.0f,
                         std::nextafter(1.0f, 2.0f),
                         std::nextafter(8.0f, 0.0f) - 0x1p-19f,
                         -std::nextafter(8.0f, 0.0f)};
  std::uniform_int_distribution<int> pick(0, int(std::size(picks)));
  const int i = pick(rng);
  return i < int(std::size(picks)) ? picks[i] : std::uniform_real_distribution<float>(-8, 8)(rng);
}

// A coordinate: random in [-2, 3], on a texel edge or centre of an axis of `n` texels (nudged
// by an ULP or not), or one of the extremes (zeros, a denormal, NaN, infinities, huge values).
float Coordinate(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> kind(0, 3);
  const int k = kind(rng);
  if (k == 0) return std::uniform_real_distribution<float>(-2.0f, 3.0f)(rng);
  if (k == 3) {
    const float odd[] = {0.0f,
                         -0.0f,
                         1e-40f,
                         std::numeric_limits<float>::quiet_NaN(),
                         std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity(),
                         3e38f,
                         -3e38f,
                         16777216.5f};
    return odd[rng() % std::size(odd)];
  }
  const float at = float(std::uniform_int_distribution<int>(-n, 2 * n)(rng)) / float(n) +
                   (k == 2 ? 0.5f / float(n) : 0.0f);
  const int nudge = std::uniform_int_distribution<int>(-1, 1)(rng);
  return nudge == 0 ? at : std::nextafter(at, nudge > 0 ? 10.0f : -10.0f);
}

TEST(FetchRangeTest, HoldsEveryLookup) {
  std::mt19937 rng(2026);
  size_t checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const TexelFormat format = kFixedFormats[rng() % std::size(kFixedFormats)];
    const TextureType type = TextureType(rng() % 4);
    const int w = 1 + int(rng() % 4);
    const int h = type == TextureType::k1d     ? 1
                  : type == TextureType::kCube ? w
                                               : 1 + int(rng() % 4);
    const int d = type == TextureType::k3d ? 1 + int(rng() % 3) : 1;
    const int faces = type == TextureType::kCube ? 6 : 1;
    const int n = ComponentCount(format);
    std::vector<double> codes;
    for (int t = 0; t < w * h * d * faces; ++t)
      for (int c = 0; c < n; ++c) {
        const CodeRange r = ComponentRange(format, c);
        const int kind = int(rng() % 3);
        codes.push_back(kind == 0   ? r.min
                        : kind == 1 ? r.max
                                    : std::floor(std::uniform_real_distribution<double>(
                                          r.min, r.max + 1)(rng)));
        if (codes.back() > r.max) codes.back() = r.max;
      }
    std::optional<Texture> tex = MakeTexture(type, w, h, d, format, codes);
    ASSERT_TRUE(tex.has_value());
    SamplerState sampler;
    sampler.filter = rng() % 4 == 0 ? Filter::kPoint : Filter::kLinear;
    for (AddressMode& a : sampler.address) a = AddressMode(rng() % 4);
    for (float& c : sampler.border) c = Border(rng);
    FilterModel filter;
    filter.math = FilterMath(rng() % 3);
    filter.subtexel_bits = 1 + int(rng() % 16);
    filter.cube_ties = CubeTieRule(rng() % 2);
    const sem::DrawFacts::Range range = SampledRange(&format, sampler);
    ASSERT_TRUE(std::isfinite(range.lo) && std::isfinite(range.hi));
    for (int i = 0; i < 48; ++i) {
      // As the executors sample: each coordinate through SampleCoordinate first.
      const float coord[4] = {sem::SampleCoordinate(Coordinate(rng, w)),
                              sem::SampleCoordinate(Coordinate(rng, h)),
                              sem::SampleCoordinate(Coordinate(rng, d)), 1.0f};
      const Float4 v = SampleTexture(*tex, sampler, coord, filter);
      for (int c = 0; c < 4; ++c) {
        ++checked;
        const float x = v[size_t(c)];
        ASSERT_TRUE((x >= range.lo && x <= range.hi) || (std::isnan(x) && range.maybe_nan))
            << "channel " << c << " = " << x << " outside [" << range.lo << ", " << range.hi
            << "]: format " << int(format) << ", type " << int(type) << ", " << w << "x" << h << "x"
            << d << ", filter " << int(sampler.filter) << ", math " << int(filter.math) << "/"
            << filter.subtexel_bits << ", coordinate (" << coord[0] << ", " << coord[1] << ", "
            << coord[2] << ")";
      }
    }
  }
  EXPECT_GT(checked, 700000u);
}

// What bounds nothing: a float texture, a border colour that is not finite (on a border axis).
TEST(FetchRangeTest, FloatTexturesAndInfiniteBordersAreUnknown) {
  SamplerState sampler;
  const TexelFormat f32 = TexelFormat::kRgba32f, rgba8 = TexelFormat::kRgba8;
  EXPECT_TRUE(std::isinf(SampledRange(&f32, sampler).hi));
  sampler.border[2] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(std::isinf(SampledRange(&rgba8, sampler).hi));  // no border axis
  sampler.address[1] = AddressMode::kBorder;
  EXPECT_TRUE(std::isinf(SampledRange(&rgba8, sampler).hi));
  // Point sampling never returns NaN; a linear filter may (a NaN weight).
  sampler = SamplerState{};
  EXPECT_FALSE(SampledRange(&rgba8, sampler).maybe_nan);
  sampler.filter = Filter::kLinear;
  EXPECT_TRUE(SampledRange(&rgba8, sampler).maybe_nan);
  const Texture t = *MakeTexture(TextureType::k2d, 2, 2, 1, rgba8, std::vector<double>(16, 255.0));
  const float at_infinity[4] = {std::numeric_limits<float>::infinity(), 0.5f, 0, 1};
  EXPECT_TRUE(std::isnan(SampleTexture(t, sampler, at_infinity)[0]));
  // No texture: (0, 0, 0, 1).
  const sem::DrawFacts::Range none = SampledRange(nullptr, SamplerState{});
  EXPECT_EQ(none.lo, 0.0f);
  EXPECT_EQ(none.hi, 1.0f);
}

}  // namespace
}  // namespace ps1x::tex
