// The CPU texture sampler: Vulkan's addressing and filtering formulas for 1d, 2d, 3d and cube
// textures without mipmaps, over the decoded float texels of a Texture.
//
// For each axis of size n and normalized coordinate s (float32):
//   x = s * n   (a NaN reads as 0; x is clamped to [-2^24, 2^24] so it always converts to an
//               integer)
//   point : i = floor(x)
//   linear: x' = x - 0.5f; i0 = floor(x'); a = x' - i0; i1 = i0 + 1; with weight_bits n > 0,
//           a = floor(a * 2^n) / 2^n
//   Each integer texel coordinate is then wrapped: wrap i mod n (non-negative), clamp to
//   [0, n-1], mirror t = i mod 2n, t < n ? t : 2n - 1 - t, border: outside [0, n-1] reads the
//   border colour.
// Linear weights and sums, float32 in this order:
//   1d: ((1 - a) * T0) + (a * T1)
//   2d: w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
//       (((w00 * T00) + (w10 * T10)) + (w01 * T01)) + (w11 * T11)
//   3d: weight of (i, j, k) = (wi * wj) * wk, summed left to right in the order k, then j,
//       then i (i fastest): T000, T100, T010, T110, T001, T101, T011, T111.
// The filter weights are full float32 by default. lavapipe's own filtering precision is
// driver internal (llvmpipe filters 8-bit UNORM textures with 8-bit fractional weights);
// SamplerState::weight_bits = 8 reproduces that path when a cross-check needs it.
//
// Cube maps (Vulkan "Cube Map Face Selection"): with the direction (x, y, z), the major axis
// is X when |x| >= |y| and |x| >= |z|, else Y when |y| >= |z|, else Z (ties prefer X, then Y).
// Its sign picks the face (>= 0: positive). With ma = |major component|:
//   +X: sc = -z, tc = -y   -X: sc = +z, tc = -y   +Y: sc = +x, tc = +z
//   -Y: sc = +x, tc = -z   +Z: sc = +x, tc = -y   -Z: sc = -x, tc = -y
//   s = (0.5f * (sc / ma)) + 0.5f,  t = (0.5f * (tc / ma)) + 0.5f
// and the face is sampled as a 2d image with clamp-to-edge addressing. Linear filtering does
// not cross face edges (Vulkan's seamless filtering does): texels within half a texel of a face
// edge can differ from a GPU.
#pragma once

#include "runtime/interpreter/texture.h"

namespace ps1x::interp {

/// Samples a stage at `coord` (x, y, z, w; meaning per texture type, see semantics.h).
/// An unbound stage gives (0, 0, 0, 1).
Float4 Sample(const StageState& stage, const float* coord);

/// Samples `texture` with `sampler` at `coord`.
Float4 SampleTexture(const Texture& texture, const SamplerState& sampler, const float* coord);

struct CubeFaceCoord {
  int face = 0;  ///< 0..5: +X, -X, +Y, -Y, +Z, -Z
  float s = 0;
  float t = 0;
};
/// Vulkan cube face selection and face coordinates for direction (x, y, z).
CubeFaceCoord SelectCubeFace(float x, float y, float z);

}  // namespace ps1x::interp
