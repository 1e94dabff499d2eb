// The texture data model shared by the scene loader, the reference interpreter and the Vulkan
// runtime: texture shapes, texel formats and how raw texel codes decode to float RGBA, sampler
// state, and the per-stage state of the ps.1.x texture pipeline.
//
// A Texture stores its texels twice: the raw integer codes as the scene wrote them (so the
// Vulkan runtime can upload the native format) and the same texels ALREADY DECODED to float
// RGBA (what both executors sample). Layout of both arrays:
//   - row-major, row 0 first (row 0 covers v in [0, 1/height));
//   - 3d: x varies fastest, then y, then the slice z;
//   - cube: six faces of width x height (square) in Vulkan layer order +X, -X, +Y, -Y, +Z, -Z.
// Texel (x, y, z, face) is element ((face * depth + z) * height + y) * width + x.
//
// Decoding rules (DecodeTexel), component by component:
//   - UNORM with n bits (rgba8, the L of x8l8v8u8 and l6v5u5, r16, l16): c * (1.0f / (2^n - 1)),
//     a float32 multiply by the rounded reciprocal. This is what lavapipe computes for
//     R8G8B8A8_UNORM (toolchain.md: 1 ulp off c / 255.0f for 126 of the 256 codes), and the
//     same rule is used for every width so one formula covers all UNORM channels.
//   - SNORM with n bits (U, V, W, Q of the bump formats): the most negative code (-2^(n-1))
//     reads -1.0f exactly; every other code c reads c * (1.0f / (2^(n-1) - 1)), so 127 and
//     -127 read +1 and -1. This is D3D's and Vulkan's SNORM convention (max(c / 127, -1)).
//   - Missing channels follow Direct3D 9 (which Wine's format fixups reproduce): a missing
//     colour channel reads 1.0 and a missing alpha reads 1.0. So v8u8 and v16u16 read
//     (U, V, 1, 1), l6v5u5 and x8l8v8u8 read (U, V, L, 1) (X is ignored), q8w8v8u8 reads
//     (U, V, W, Q). r16 reads (R, 0, 0, 1) as Vulkan's R16_UNORM; l16 reads (L, L, L, 1) as
//     D3DFMT_L16. rgba32f texels are the floats themselves.
//   - Codes outside a component's range are a scene error; DecodeTexel clamps them into range
//     (the scene loader reports them before decoding).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "runtime/include/ps1x/texture_type.h"

namespace ps1x::tex {

using Float4 = std::array<float, 4>;

/// Texel formats. Component order of the raw codes is "lowest bits first", as in Vulkan and
/// the scene file's `texels` lists.
enum class TexelFormat : uint8_t {
  kRgba8,     ///< [R, G, B, A] unsigned 0..255
  kV8u8,      ///< [U, V] signed -128..127
  kQ8w8v8u8,  ///< [U, V, W, Q] signed -128..127
  kX8l8v8u8,  ///< [U, V, L, X]: U, V signed -128..127; L, X unsigned 0..255
  kL6v5u5,    ///< [U, V, L]: U, V signed -16..15; L unsigned 0..63
  kV16u16,    ///< [U, V] signed -32768..32767
  kR16,       ///< [R] unsigned 0..65535 (16-bit lookup tables, Vulkan R16_UNORM)
  kL16,       ///< [L] unsigned 0..65535 (16-bit lookup tables, D3DFMT_L16: L replicated)
  kRgba32f,   ///< [R, G, B, A] float32 (procedural and image textures)
};

/// Number of raw components a texel of `format` lists (1..4).
int ComponentCount(TexelFormat format);
/// Inclusive range of the raw code of component `i` of `format` (float formats: +-FLT_MAX).
struct CodeRange {
  double min = 0;
  double max = 0;
};
CodeRange ComponentRange(TexelFormat format, int i);
/// Scene-file name of a format (`rgba8`, `v8u8`, ...), and its inverse.
std::string_view FormatName(TexelFormat format);
std::optional<TexelFormat> FormatFromName(std::string_view name);

/// Decodes one texel's raw components (ComponentCount(format) of them) to float RGBA by the
/// rules at the top of this file.
Float4 DecodeTexel(TexelFormat format, const double* codes);

/// UNORM decode of an n-bit code, c * (1.0f / (2^n - 1)).
float DecodeUnorm(int64_t code, int bits);
/// SNORM decode of an n-bit code: the most negative code reads -1.0f, others
/// c * (1.0f / (2^(n-1) - 1)).
float DecodeSnorm(int64_t code, int bits);

struct Texture {
  TextureType type = TextureType::k2d;
  int width = 1;
  int height = 1;  ///< 1 for 1d
  int depth = 1;   ///< slices for 3d, else 1
  int faces = 1;   ///< 6 for cube, else 1
  TexelFormat format = TexelFormat::kRgba8;
  /// Raw codes, ComponentCount(format) per texel, in the layout above (empty for textures
  /// that were built from floats directly).
  std::vector<double> codes;
  /// Decoded float RGBA, one per texel, in the layout above. This is what is sampled.
  std::vector<Float4> texels;

  size_t TexelCount() const { return size_t(width) * height * depth * faces; }
  /// Index into `texels` of texel (x, y, z) of `face`.
  size_t Index(int x, int y, int z = 0, int face = 0) const {
    return ((size_t(face) * depth + z) * height + y) * width + x;
  }
  const Float4& At(int x, int y, int z = 0, int face = 0) const {
    return texels[Index(x, y, z, face)];
  }
  /// Shape is consistent and `texels` (and `codes`, when present) have the right size.
  bool Valid() const;
};

/// Builds a texture from raw codes (ComponentCount(format) per texel) and decodes it.
/// Returns nullopt when the shape is invalid or the code count does not match.
std::optional<Texture> MakeTexture(TextureType type, int width, int height, int depth,
                                   TexelFormat format, std::vector<double> codes);
/// Builds an rgba32f texture from decoded texels.
std::optional<Texture> MakeFloatTexture(TextureType type, int width, int height, int depth,
                                        std::vector<Float4> texels);

enum class Filter : uint8_t { kPoint, kLinear };

/// Vulkan address modes: repeat, clamp-to-edge, mirrored-repeat, clamp-to-border.
enum class AddressMode : uint8_t { kWrap, kClamp, kMirror, kBorder };

struct SamplerState {
  Filter filter = Filter::kPoint;
  /// Address mode per axis (u, v, w). A scene's single `address` sets all three.
  std::array<AddressMode, 3> address{AddressMode::kWrap, AddressMode::kWrap, AddressMode::kWrap};
  Float4 border{0, 0, 0, 0};
  // The filter's arithmetic is the numeric model's (NumericModel::filter), not the scene's.

  void SetAddress(AddressMode m) { address = {m, m, m}; }
};

/// State of one texture stage (D3DTSS_*) as seen by the pixel shader.
struct StageState {
  /// The bound texture, or null: sampling an unbound stage returns (0, 0, 0, 1).
  std::shared_ptr<const Texture> texture;
  SamplerState sampler;
  /// [M00, M01, M10, M11] = D3DTSS_BUMPENVMAT00, 01, 10, 11 of this stage:
  /// u' = u + M00*du + M10*dv, v' = v + M01*du + M11*dv. Defaults are Direct3D's (all 0).
  std::array<float, 4> bumpenv{0, 0, 0, 0};
  float lscale = 0.0f;   ///< D3DTSS_BUMPENVLSCALE (Direct3D default 0)
  float loffset = 0.0f;  ///< D3DTSS_BUMPENVLOFFSET (Direct3D default 0)
  /// D3DTTFF_PROJECTED with its coordinate count: 0 = not projected, else 2, 3 or 4 (the
  /// coordinate is divided by component projected-1). Only ps.1.0-1.3 `tex` and the base
  /// coordinate of `texbem`/`texbeml` honour it; cube maps never do.
  int projected = 0;
};

inline constexpr int kMaxStages = 6;
using StageArray = std::array<StageState, kMaxStages>;

}  // namespace ps1x::tex
