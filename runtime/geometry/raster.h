// The reference rasterizer: triangles in clip space onto a W x H grid of pixel centres, as a
// Vulkan rasterizer does it, in a documented float order.
//
//   1. Viewport: x_f = (W / 2) * (x / w) + W / 2, y_f = (H / 2) * (y / w) + H / 2,
//      z_f = z / w (float32). Row 0 is y_f in [0, 1): the top of the image.
//   2. Culling: the signed area e = (x1 - x0)(y2 - y0) - (x2 - x0)(y1 - y0) (double, in
//      framebuffer coordinates where y points down) must be negative: the triangle is
//      counter-clockwise on screen, Vulkan's VK_FRONT_FACE_COUNTER_CLOCKWISE front face.
//      Back faces and zero-area triangles are skipped.
//   3. Coverage at the pixel centre (x + 0.5, y + 0.5) with the top-left fill rule: with the
//      vertices ordered so that e > 0, every edge function F_ab(p) = (bx - ax)(py - ay) -
//      (by - ay)(px - ax) (double) must be positive, or zero on a top edge (horizontal, the
//      interior below it: by == ay and bx > ax) or a left edge (the interior to its right:
//      by < ay).
//   4. Barycentrics l_i = F_opposite(p) / e (float32), depth z = (l0 z0 + l1 z1) + l2 z2
//      (screen-linear, as Vulkan interpolates depth). Depth test LESS against a buffer
//      cleared to 1.0; triangles are drawn in index order.
//   5. Perspective-correct attributes: q_i = l_i / w_i, s = (q0 + q1) + q2, b_i = q_i / s,
//      a = (b0 a0 + b1 a1) + b2 a2 per component (float32, no fused multiply-add).
//
// No clipping is done: every vertex must have w > 0 and 0 <= z <= w (geometry::Prepare checks
// this), so nothing a Vulkan rasterizer would clip away exists.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/geometry/mesh.h"

namespace ps1x::geometry {

struct RasterResult {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> covered;   ///< W*H, 1 where a front face covers the pixel centre
  std::vector<float> depth;       ///< W*H, 1.0 where not covered
  std::vector<int32_t> triangle;  ///< W*H, index of the visible triangle, -1 where none
  /// Per attribute (the order of the `attributes` argument), W*H values; (0, 0, 0, 0) where
  /// not covered.
  std::vector<std::vector<Vec4>> attributes;
};

/// Rasterizes the triangle list. `attributes[k]` holds one value per vertex (or is empty,
/// giving an empty result array).
RasterResult Rasterize(const std::vector<Vec4>& clip, const std::vector<uint32_t>& indices,
                       const std::vector<const std::vector<Vec4>*>& attributes, int width,
                       int height);

/// Rasterizes a prepared mesh: the result's attributes follow DrawableMesh::attributes (an
/// empty array where the register has no output).
RasterResult Rasterize(const DrawableMesh& mesh, int width, int height);

}  // namespace ps1x::geometry
