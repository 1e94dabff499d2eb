// The fixed-function steps Direct3D 8 applies after the pixel shader and Vulkan lacks, as
// options of a draw (docs/post-shader.md):
//
//   fog         the shader's RGB blended with a fog colour by a fog factor (D3DRS_FOGENABLE
//               with D3DRS_FOGTABLEMODE, or with the vertex's fog factor), on the 8-bit grid;
//   alpha test  D3DRS_ALPHATESTENABLE / ALPHAFUNC / ALPHAREF: the pixel is discarded unless
//               its 8-bit alpha passes the comparison with the reference.
//
// The modes change the generated code (PostShader, part of every compiled variant); the values
// (PostValues) only parameterise it and reach the shader through the uniform block.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ps1x::backend {

/// D3DCMPFUNC, with the same numbers (D3DCMP_NEVER = 1 ... D3DCMP_ALWAYS = 8); kOff: no test.
enum class AlphaFunc : uint8_t {
  kOff = 0,
  kNever = 1,
  kLess = 2,
  kEqual = 3,
  kLessEqual = 4,
  kGreater = 5,
  kNotEqual = 6,
  kGreaterEqual = 7,
  kAlways = 8,
};

/// D3DFOGMODE (D3DFOG_NONE 0, EXP 1, EXP2 2, LINEAR 3: the fog factor computed from the fog
/// input as a distance), plus kFactor: the fog input is the fog factor itself (vertex fog).
enum class FogMode : uint8_t {
  kOff = 0,
  kExp = 1,
  kExp2 = 2,
  kLinear = 3,
  kFactor = 4,
};

inline constexpr std::array<std::string_view, 9> kAlphaFuncNames = {
    "off", "never", "less", "equal", "lessequal", "greater", "notequal", "greaterequal", "always"};
inline constexpr std::array<std::string_view, 5> kFogModeNames = {"off", "exp", "exp2", "linear",
                                                                  "factor"};

/// "greater", "linear"; "?" for a value outside the enumeration.
constexpr std::string_view AlphaFuncName(AlphaFunc f) {
  return size_t(f) < kAlphaFuncNames.size() ? kAlphaFuncNames[size_t(f)] : "?";
}
constexpr std::string_view FogModeName(FogMode m) {
  return size_t(m) < kFogModeNames.size() ? kFogModeNames[size_t(m)] : "?";
}
inline std::optional<AlphaFunc> ParseAlphaFunc(std::string_view name) {
  for (size_t i = 0; i < kAlphaFuncNames.size(); ++i)
    if (kAlphaFuncNames[i] == name) return AlphaFunc(i);
  return std::nullopt;
}
inline std::optional<FogMode> ParseFogMode(std::string_view name) {
  for (size_t i = 0; i < kFogModeNames.size(); ++i)
    if (kFogModeNames[i] == name) return FogMode(i);
  return std::nullopt;
}

/// What changes the generated code.
struct PostShader {
  AlphaFunc alpha = AlphaFunc::kOff;
  FogMode fog = FogMode::kOff;

  bool operator==(const PostShader&) const = default;
  bool Valid() const {
    return uint8_t(alpha) <= uint8_t(AlphaFunc::kAlways) &&
           uint8_t(fog) <= uint8_t(FogMode::kFactor);
  }
  /// The test compares with ALPHAREF (every function but never and always).
  bool ReadsAlphaRef() const {
    return alpha != AlphaFunc::kOff && alpha != AlphaFunc::kNever && alpha != AlphaFunc::kAlways;
  }
  /// The test can discard a pixel.
  bool AlphaDiscards() const { return alpha != AlphaFunc::kOff && alpha != AlphaFunc::kAlways; }
  /// The fog factor is computed from start, end or density.
  bool ReadsFogParams() const { return fog != FogMode::kOff && fog != FogMode::kFactor; }
};

/// What only parameterises the code (D3DRS_ALPHAREF, FOGCOLOR, FOGSTART, FOGEND, FOGDENSITY).
struct PostValues {
  int alpha_ref = 0;                   ///< 0..255
  std::array<uint8_t, 3> fog_color{};  ///< the D3DCOLOR's R, G, B codes
  float fog_start = 0;                 ///< linear: must differ from fog_end
  float fog_end = 1;
  float fog_density = 1;  ///< exp, exp2
};

/// Whether an 8-bit alpha code passes the test against `ref` (kOff passes everything).
constexpr bool AlphaPasses(AlphaFunc f, int alpha, int ref) {
  switch (f) {
    case AlphaFunc::kOff:
    case AlphaFunc::kAlways:
      return true;
    case AlphaFunc::kNever:
      return false;
    case AlphaFunc::kLess:
      return alpha < ref;
    case AlphaFunc::kEqual:
      return alpha == ref;
    case AlphaFunc::kLessEqual:
      return alpha <= ref;
    case AlphaFunc::kGreater:
      return alpha > ref;
    case AlphaFunc::kNotEqual:
      return alpha != ref;
    case AlphaFunc::kGreaterEqual:
      return alpha >= ref;
  }
  return true;
}

/// The fogged 8-bit code of colour code `c` with fog-colour code `g` and fog-factor code `f`
/// (0 = all fog, 255 = no fog): round(c f / 255 + g (255 - f) / 255), exact in integers (the
/// quotient is never a tie: no integer n makes n + 0.5 = x / 255 for an integer x).
constexpr uint8_t FogBlend(int c, int g, int f) {
  return uint8_t((c * f + g * (255 - f) + 127) / 255);
}

}  // namespace ps1x::backend
