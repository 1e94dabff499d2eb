#include "runtime/geometry/raster.h"

#include <algorithm>
#include <cmath>

namespace ps1x::geometry {
namespace {

struct ScreenVertex {
  float x, y, z, w;
};

// Edge a -> b: positive on the interior side once the triangle has e > 0.
double Edge(const ScreenVertex& a, const ScreenVertex& b, double px, double py) {
  return (double(b.x) - a.x) * (py - a.y) - (double(b.y) - a.y) * (px - a.x);
}

bool TopLeft(const ScreenVertex& a, const ScreenVertex& b) {
  const bool top = b.y == a.y && b.x > a.x;
  const bool left = b.y < a.y;
  return top || left;
}

bool Inside(double f, bool top_left) {
  return f > 0.0 || (f == 0.0 && top_left);
}

}  // namespace

RasterResult Rasterize(const std::vector<Vec4>& clip, const std::vector<uint32_t>& indices,
                       const std::vector<const std::vector<Vec4>*>& attributes, int width,
                       int height) {
  RasterResult r;
  r.width = width;
  r.height = height;
  const size_t pixels = size_t(width) * size_t(height);
  r.covered.assign(pixels, 0);
  r.depth.assign(pixels, 1.0f);
  r.triangle.assign(pixels, -1);
  r.attributes.resize(attributes.size());
  for (size_t k = 0; k < attributes.size(); ++k)
    if (attributes[k] && !attributes[k]->empty()) r.attributes[k].assign(pixels, Vec4{0, 0, 0, 0});

  const float hw = float(width) * 0.5f, hh = float(height) * 0.5f;
  std::vector<ScreenVertex> sv(clip.size());
  for (size_t i = 0; i < clip.size(); ++i) {
    const Vec4& c = clip[i];
    const float xd = c[0] / c[3], yd = c[1] / c[3], zd = c[2] / c[3];
    sv[i] = {hw * xd + hw, hh * yd + hh, zd, c[3]};
  }

  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    uint32_t id[3] = {indices[t], indices[t + 1], indices[t + 2]};
    if (id[0] >= clip.size() || id[1] >= clip.size() || id[2] >= clip.size()) continue;
    if (!(clip[id[0]][3] > 0.0f && clip[id[1]][3] > 0.0f && clip[id[2]][3] > 0.0f)) continue;
    ScreenVertex v[3] = {sv[id[0]], sv[id[1]], sv[id[2]]};
    double e = (double(v[1].x) - v[0].x) * (double(v[2].y) - v[0].y) -
               (double(v[2].x) - v[0].x) * (double(v[1].y) - v[0].y);
    if (!(e < 0.0)) continue;  // back face, zero area or NaN
    // Reorder to e > 0 (swapping two vertices flips the sign); barycentrics follow.
    std::swap(v[1], v[2]);
    std::swap(id[1], id[2]);
    e = -e;
    const bool tl12 = TopLeft(v[1], v[2]), tl20 = TopLeft(v[2], v[0]), tl01 = TopLeft(v[0], v[1]);
    const float min_x = std::min({v[0].x, v[1].x, v[2].x});
    const float max_x = std::max({v[0].x, v[1].x, v[2].x});
    const float min_y = std::min({v[0].y, v[1].y, v[2].y});
    const float max_y = std::max({v[0].y, v[1].y, v[2].y});
    // Pixel centres x + 0.5 in [min_x, max_x].
    const int x0 = std::max(0, int(std::floor(double(min_x) - 0.5)));
    const int x1 = std::min(width - 1, int(std::ceil(double(max_x) - 0.5)));
    const int y0 = std::max(0, int(std::floor(double(min_y) - 0.5)));
    const int y1 = std::min(height - 1, int(std::ceil(double(max_y) - 0.5)));
    for (int py = y0; py <= y1; ++py) {
      for (int px = x0; px <= x1; ++px) {
        const double cx = px + 0.5, cy = py + 0.5;
        const double f0 = Edge(v[1], v[2], cx, cy);
        const double f1 = Edge(v[2], v[0], cx, cy);
        const double f2 = Edge(v[0], v[1], cx, cy);
        if (!Inside(f0, tl12) || !Inside(f1, tl20) || !Inside(f2, tl01)) continue;
        const float l0 = float(f0 / e), l1 = float(f1 / e), l2 = float(f2 / e);
        const float z = (l0 * v[0].z + l1 * v[1].z) + l2 * v[2].z;
        const size_t i = size_t(py) * size_t(width) + size_t(px);
        if (!(z < r.depth[i])) continue;
        r.depth[i] = z;
        r.covered[i] = 1;
        r.triangle[i] = int32_t(t / 3);
        const float q0 = l0 / v[0].w, q1 = l1 / v[1].w, q2 = l2 / v[2].w;
        const float s = (q0 + q1) + q2;
        const float b0 = q0 / s, b1 = q1 / s, b2 = q2 / s;
        for (size_t k = 0; k < attributes.size(); ++k) {
          if (r.attributes[k].empty()) continue;
          const std::vector<Vec4>& a = *attributes[k];
          if (a.size() < clip.size()) continue;
          Vec4 out;
          for (int c = 0; c < 4; ++c) {
            const float s0 = b0 * a[id[0]][c];
            const float s1 = b1 * a[id[1]][c];
            const float s2 = b2 * a[id[2]][c];
            out[c] = (s0 + s1) + s2;
          }
          r.attributes[k][i] = out;
        }
      }
    }
  }
  return r;
}

RasterResult Rasterize(const DrawableMesh& mesh, int width, int height) {
  std::vector<const std::vector<Vec4>*> attrs;
  for (const auto& a : mesh.attributes) attrs.push_back(&a);
  return Rasterize(mesh.clip, mesh.indices, attrs, width, height);
}

}  // namespace ps1x::geometry
