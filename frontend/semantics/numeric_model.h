// The NumericModel: one definition of the ps.1.x number format, executed by both the reference
// interpreter (runtime/interpreter) and the generated GLSL (backend/glsl).
//
// Contract shared by both executors (float32 throughout, no contraction):
//
//   Clamp(x)    = min(max(x, range_min), range_max)          (when `clamp_range`)
//   Quantize(x) = Round(x * scale) / scale                    (when scale > 0)
//   Store(x)    = Quantize(Clamp(x))                          (a register write)
//
// where Round is the model's rounding rule applied to a float32 value. `scale` is 1/step, an
// integer, exactly representable; the division is computed as (k * hi) + (k * lo) with only
// correctly rounded operations (semantics.h Quantize; docs/numerics-on-devices.md).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "frontend/support/result.h"

namespace ps1x {

enum class Rounding : uint8_t {
  kNearestEven,  ///< roundEven: ties to even (default)
  kNearestUp,    ///< floor(v + 0.5): ties toward +infinity
  kTowardZero,   ///< trunc(v)
  kFloor,        ///< floor(v)
};

/// The arithmetic of the texture unit: the linear filter's, and the texel selection of point
/// sampling (runtime/texture/sampler.h and docs/texture-filtering.md give every formula).
enum class FilterMath : uint8_t {
  /// llvmpipe's float32 datapath, which lavapipe takes for every ps1x texture (they are
  /// uploaded as R32G32B32A32_SFLOAT): per-axis weight fract(s * n - 0.5) from its own wrap
  /// formulas, lerps v0 + w * (v1 - v0) fused, x first, then y, then z; point sampling with
  /// its own wrap formulas (a repeat axis of other than a power of two wraps s first). The
  /// default.
  kLavapipe,
  /// Float32 weights, each tap weighted by the product of its axis weights and the taps
  /// summed in a fixed order (no rounding of the weights; no device does exactly this).
  kFloat,
  /// Fixed-point sub-texel weights as fixed-function hardware computes them: the texel
  /// coordinate s * n is truncated to a multiple of 1/2^bits of a texel, the weight is the
  /// low `bits` bits of (that - 1/2), then the lavapipe lerps.
  kFixed,
};

/// Which face a cube lookup takes when two or three direction components have the same
/// magnitude.
enum class CubeTieRule : uint8_t {
  kZYX,  ///< z wins over y and x, y over x: the Vulkan specification's rule (lavapipe)
  kXYZ,  ///< x wins over y and z, y over z
};

struct FilterModel {
  FilterMath math = FilterMath::kLavapipe;
  int subtexel_bits = 8;  ///< kFixed: fractional bits of the sub-texel weight (1..16)
  CubeTieRule cube_ties = CubeTieRule::kZYX;

  bool operator==(const FilterModel&) const = default;
};

struct NumericModel {
  std::string name = "float";  ///< profile name, or "custom"

  bool clamp_range = false;
  float range_min = -std::numeric_limits<float>::infinity();
  float range_max = std::numeric_limits<float>::infinity();

  float scale = 0;  ///< 1/step; 0 = no quantization
  Rounding rounding = Rounding::kNearestEven;

  // Which values pass through Store() (or Quantize() for inputs already in range).
  bool quantize_register_writes = false;  ///< every arithmetic and texture-op result
  bool quantize_constants = false;        ///< c# after the [-1, 1] clamp
  bool quantize_color_inputs = false;     ///< v# after the [0, 1] saturate
  bool quantize_texture_fetches = false;  ///< sampled texels
  bool quantize_texcoords = false;        ///< texcoord / texcrd results

  // Quirks, each a documented hardware or runtime behaviour:
  /// ps.1.0-1.3: a co-issued `cnd` with a colour-only mask selects src1 regardless of r0.a
  /// (Wine dlls/d3d8/tests/visual.c cnd_test; §8.3).
  bool quirk_coissued_cnd_selects_src1 = false;
  /// texbeml: clamp the luminance factor (t(n).b * LSCALE + LOFFSET) to [0, 1]
  /// (DXVK dxso/dxbc-spirv; Wine does not clamp; §8.2).
  bool quirk_texbeml_clamp_luminance = false;

  /// The texture filter's arithmetic and the cube-face tie rule.
  FilterModel filter;

  bool quantizes() const { return scale > 0; }
};

/// Resolves a `--precision` value for a shader of the given version (10..14):
/// a profile name (`float`, `clamp`, `fixed8`, `fixed12`), `default` (the per-version
/// hardware-like default), or a custom list such as `range=8,step=1/4096,round=even`.
/// On failure an ErrorKind::kInvalidInput error with a one-sentence message.
Result<NumericModel> ResolveNumericModel(std::string_view spec, int version_code);

/// Canonical text of a model (its profile name, or the custom key list).
std::string Describe(const NumericModel& m);

}  // namespace ps1x
