// The CPU texture sampler: Vulkan's addressing and filtering for 1d, 2d, 3d and cube textures
// without mipmaps, over the decoded float texels of a Texture, with the linear filter's
// arithmetic chosen by the numeric model (FilterModel). docs/texture-filtering.md derives
// every formula below from llvmpipe's sampling code and from measurements on lavapipe.
//
// All arithmetic is float32, each operation rounded, except where `fma` is written. floor(),
// roundeven() and int() are exact; int(f) of a value outside the int32 range (or NaN) is
// INT32_MIN, as x86's conversion gives. For an axis of n texels and normalized coordinate s:
//
// Point, FilterMath::kLavapipe (llvmpipe's lp_build_sample_wrap_nearest), per axis:
//   wrap, n a power of two: i = int(floor(s*n)) & (n - 1)
//   wrap, other n:        f = s - floor(s); f = f < 1 ? f : 1 - 2^-24 (NaN too);
//                         i = min(int(f*n), n - 1)   (int truncates; the fract comes first,
//                         so s = -4/3 with n = 3 gives 1, where floor(s*n) mod n gives 2)
//   clamp (to edge):      i = clamp(int(s*n), 0, n - 1)   (truncation; INT32_MIN gives 0)
//   border:               i = int(floor(s*n)); outside [0, n-1] reads the border colour
//   mirror:               m as for the linear mirror below; i = min(int(m*n), n - 1)
//
// Point, FilterMath::kFloat and kFixed (Direct3D's and Vulkan's texel selection):
//   i = wrap(int(floor(s * n))), wrap being the address mode on an integer texel index: wrap
//   i mod n, clamp to [0, n-1], mirror t = i mod 2n, t < n ? t : 2n-1-t, border: outside
//   [0, n-1] reads the border colour (s*n clamped to [-2^24, 2^24], NaN as 0).
//
// Linear, FilterMath::kLavapipe (llvmpipe's float32 datapath, lp_build_sample_wrap_linear).
// Each axis gives two texel indices i0, i1 and the weight w of i1:
//   wrap, n a power of two: x = s*n - 0.5; i0 = int(floor(x)); w = x - floor(x);
//                         i1 = i0 + 1; both & (n - 1)
//   wrap, other n:        f = s - floor(s); x = f*n - 0.5; i0 = int(floor(x)); w = x - floor(x);
//                         if !(x >= 0): i0 = n - 1;  i1 = i0 == n-1 ? 0 : i0 + 1
//   clamp (to edge):      x = min(s*n, n) (NaN: n); x = max(x - 0.5, 0); i0 = int(floor(x));
//                         w = x - floor(x); i1 = min(i0 + 1, n - 1)
//   border:               x = s*n - 0.5; i0 = int(floor(x)); w = x - floor(x); i1 = i0 + 1
//                         (indices outside [0, n-1] read the border colour)
//   mirror:               h = s*0.5; m = |(h - roundeven(h)) + (h - roundeven(h))| (NaN: 0);
//                         x = m*n - 0.5; i0 = max(int(floor(x)), 0); w = x - floor(x);
//                         i1 = min(int(floor(x)) + 1, n - 1)
//   and the taps are blended by lerp(w, a, b) = fma(w, b - a, a), first along x, then y,
//   then z: 1d lerp(wx, T0, T1); 2d lerp(wy, lerp(wx, T00, T10), lerp(wx, T01, T11)) (Tij =
//   texel (xi, yj)); 3d lerp(wz, <2d of slice z0>, <2d of slice z1>).
//
// Linear, FilterMath::kFixed with b = subtexel_bits: X = floor(s*n * 2^b) - 2^(b-1) as an
//   integer; i0 = floor(X / 2^b), w = (X mod 2^b) / 2^b, i1 = i0 + 1, both wrapped as for
//   point sampling; then the kLavapipe lerps.
//
// Linear, FilterMath::kFloat: x = s*n - 0.5; i0 = floor(x); a = x - floor(x); i1 = i0 + 1,
//   both wrapped as for point sampling; 2d weights w00 = (1-a)*(1-b), w10 = a*(1-b),
//   w01 = (1-a)*b, w11 = a*b summed as (((w00*T00) + (w10*T10)) + (w01*T01)) + (w11*T11);
//   1d and 3d alike (3d: weight (wi*wj)*wk, i fastest, then j, then k).
//
// Cube maps. The face (llvmpipe's lp_build_cube_lookup, the Vulkan specification's "Cube Map
// Face Selection"): CubeTieRule::kZYX takes Z when |z| >= max(|x|, |y|), else X when
// |x| > |y|, else Y; kXYZ takes X when |x| >= |y| and |x| >= |z|, else Y when |y| >= |z|,
// else Z. The sign BIT of the major component picks the face (-0 selects the negative face).
//   +X: sc = -z, tc = -y   -X: sc = +z, tc = -y   +Y: sc = +x, tc = +z
//   -Y: sc = +x, tc = -z   +Z: sc = +x, tc = -y   -Z: sc = -x, tc = -y
//   k = |ma| > 0 ? 0.5 / |ma| : 0;  s = (sc * k) + 0.5,  t = (tc * k) + 0.5
// Point sampling clamps to the face's edge (the point clamp formula of the FilterMath). Linear
// kLavapipe filtering is seamless, as Vulkan requires: x = max(s, 0)*n - 0.5 (NaN: -0.5), i0 =
// int(floor(x)), i1 = i0 + 1, w = x - floor(x) (the same for t), and a tap that falls off an edge
// is read from the adjacent face (the table in sampler.cc). At a corner (a tap off two edges) the
// four weights are (1-wx)*(1-wy), wx*(1-wy), (1-wx)*wy, wx*wy, the missing tap's weight times 1/3
// is added to each of the three others and the taps are summed in the order T00, T10, T01, T11.
// kFloat and kFixed filter within the face with clamp-to-edge addressing (no seamless
// filtering, as Direct3D 8 hardware).
#pragma once

#include "frontend/semantics/numeric_model.h"
#include "runtime/texture/texture.h"

namespace ps1x::tex {

/// Samples a stage at `coord` (x, y, z, w; meaning per texture type, see semantics.h).
/// An unbound stage gives (0, 0, 0, 1).
Float4 Sample(const StageState& stage, const float* coord, const FilterModel& filter = {});

/// Samples `texture` with `sampler` at `coord`.
Float4 SampleTexture(const Texture& texture, const SamplerState& sampler, const float* coord,
                     const FilterModel& filter = {});

struct CubeFaceCoord {
  int face = 0;  ///< 0..5: +X, -X, +Y, -Y, +Z, -Z
  float s = 0;
  float t = 0;
};
/// Cube face selection and face coordinates for direction (x, y, z).
CubeFaceCoord SelectCubeFace(float x, float y, float z, CubeTieRule rule = CubeTieRule::kZYX);

/// Whether the largest magnitude of (x, y, z) is shared by two or three components, so the
/// face depends on the tie rule.
bool OnCubeTie(float x, float y, float z);

}  // namespace ps1x::tex
