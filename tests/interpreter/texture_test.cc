// Texel decoding (texture.h): UNORM as lavapipe reads it, SNORM with the most negative code
// reading -1, and the missing channels of each bump format.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/texture/texture.h"

namespace ps1x::tex {
namespace {

Float4 Decode(TexelFormat f, std::vector<double> codes) {
  return DecodeTexel(f, codes.data());
}

TEST(TextureTest, Rgba8DecodesAsLavapipeAndRoundTrips) {
  // Every code c reads c * (1.0f / 255.0f), and floor(v * 255 + 0.5) recovers c
  // (toolchain.md: the UNORM read and the exact code recovery).
  for (int c = 0; c < 256; ++c) {
    Float4 v = Decode(TexelFormat::kRgba8, {double(c), 0, 0, 255});
    EXPECT_EQ(v[0], float(c) * (1.0f / 255.0f));
    EXPECT_EQ(std::floor(v[0] * 255.0f + 0.5f), float(c));
    EXPECT_EQ(v[3], 1.0f);  // 255 * (1/255) rounds to exactly 1
  }
  EXPECT_EQ(Decode(TexelFormat::kRgba8, {0, 0, 0, 0}), (Float4{0, 0, 0, 0}));
}

TEST(TextureTest, SignedFormats) {
  // v8u8 [U, V]: -128 -> -1 (most negative), 127 -> 1, -127 -> -1; missing B, A read 1.
  EXPECT_EQ(Decode(TexelFormat::kV8u8, {-128, 127}), (Float4{-1, 1, 1, 1}));
  EXPECT_EQ(Decode(TexelFormat::kV8u8, {-127, 0}), (Float4{-1, 0, 1, 1}));
  // 64 reads 64/127 to within rounding of the reciprocal.
  EXPECT_FLOAT_EQ(Decode(TexelFormat::kV8u8, {64, 0})[0], 64.0f / 127.0f);
  // q8w8v8u8 [U, V, W, Q]: all four signed.
  EXPECT_EQ(Decode(TexelFormat::kQ8w8v8u8, {-128, 127, 0, -127}), (Float4{-1, 1, 0, -1}));
  // x8l8v8u8 [U, V, L, X]: L unsigned 255 -> 1, X ignored (alpha 1).
  EXPECT_EQ(Decode(TexelFormat::kX8l8v8u8, {127, -128, 255, 0}), (Float4{1, -1, 1, 1}));
  EXPECT_EQ(Decode(TexelFormat::kX8l8v8u8, {0, 0, 0, 255}), (Float4{0, 0, 0, 1}));
  // l6v5u5 [U, V, L]: 5-bit signed (-16 -> -1, 15 -> 1), 6-bit L (63 -> 1).
  EXPECT_EQ(Decode(TexelFormat::kL6v5u5, {-16, 15, 63}), (Float4{-1, 1, 1, 1}));
  EXPECT_FLOAT_EQ(Decode(TexelFormat::kL6v5u5, {-15, 0, 0})[0], -1.0f);
  EXPECT_FLOAT_EQ(Decode(TexelFormat::kL6v5u5, {0, 0, 21})[2], 21.0f / 63.0f);
  // v16u16: -32768 -> -1, 32767 -> 1.
  EXPECT_EQ(Decode(TexelFormat::kV16u16, {-32768, 32767}), (Float4{-1, 1, 1, 1}));
  EXPECT_FLOAT_EQ(Decode(TexelFormat::kV16u16, {16384, 0})[0], 16384.0f / 32767.0f);
}

TEST(TextureTest, SixteenBitLookupTables) {
  EXPECT_EQ(Decode(TexelFormat::kR16, {65535}), (Float4{1, 0, 0, 1}));
  EXPECT_EQ(Decode(TexelFormat::kL16, {65535}), (Float4{1, 1, 1, 1}));
  EXPECT_FLOAT_EQ(Decode(TexelFormat::kL16, {32768})[1], 32768.0f / 65535.0f);
}

TEST(TextureTest, OutOfRangeCodesClampIntoRange) {
  EXPECT_EQ(Decode(TexelFormat::kRgba8, {300, -5, 0, 0})[0], 1.0f);
  EXPECT_EQ(Decode(TexelFormat::kRgba8, {300, -5, 0, 0})[1], 0.0f);
  EXPECT_EQ(Decode(TexelFormat::kV8u8, {-1000, 1000})[0], -1.0f);
}

TEST(TextureTest, CodeRanges) {
  EXPECT_EQ(ComponentRange(TexelFormat::kL6v5u5, 0).min, -16);
  EXPECT_EQ(ComponentRange(TexelFormat::kL6v5u5, 0).max, 15);
  EXPECT_EQ(ComponentRange(TexelFormat::kL6v5u5, 2).max, 63);
  EXPECT_EQ(ComponentRange(TexelFormat::kX8l8v8u8, 3).min, 0);
  EXPECT_EQ(ComponentRange(TexelFormat::kV16u16, 1).min, -32768);
  EXPECT_EQ(ComponentCount(TexelFormat::kL6v5u5), 3);
  EXPECT_EQ(ComponentCount(TexelFormat::kV8u8), 2);
}

TEST(TextureTest, Names) {
  for (auto f : {TexelFormat::kRgba8, TexelFormat::kV8u8, TexelFormat::kQ8w8v8u8,
                 TexelFormat::kX8l8v8u8, TexelFormat::kL6v5u5, TexelFormat::kV16u16,
                 TexelFormat::kR16, TexelFormat::kL16, TexelFormat::kRgba32f})
    EXPECT_EQ(FormatFromName(FormatName(f)), f);
  EXPECT_EQ(FormatFromName("bogus"), std::nullopt);
  EXPECT_EQ(ParseTextureType("cube"), TextureType::kCube);
  EXPECT_EQ(TextureTypeName(TextureType::k3d), "3d");
}

TEST(TextureTest, LayoutAndShapeChecks) {
  // 2x2x2 volume: x fastest, then y, then z.
  std::vector<double> codes;
  for (int i = 0; i < 8; ++i) codes.insert(codes.end(), {double(i), 0, 0, 0});
  auto t = MakeTexture(TextureType::k3d, 2, 2, 2, TexelFormat::kRgba8, codes);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->At(1, 0, 0)[0], 1.0f * (1.0f / 255.0f));
  EXPECT_EQ(t->At(0, 1, 0)[0], 2.0f * (1.0f / 255.0f));
  EXPECT_EQ(t->At(0, 0, 1)[0], 4.0f * (1.0f / 255.0f));
  // Wrong code count, zero size, non-square cube.
  EXPECT_FALSE(MakeTexture(TextureType::k2d, 2, 2, 1, TexelFormat::kRgba8, {0, 0, 0}));
  EXPECT_FALSE(MakeTexture(TextureType::k2d, 0, 2, 1, TexelFormat::kRgba8, {}));
  EXPECT_FALSE(MakeFloatTexture(TextureType::kCube, 2, 1, 1, std::vector<Float4>(12)));
  EXPECT_TRUE(MakeFloatTexture(TextureType::kCube, 2, 2, 1, std::vector<Float4>(24)));
}

}  // namespace
}  // namespace ps1x::tex
