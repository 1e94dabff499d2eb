#include <gtest/gtest.h>

#include "runtime/geometry/raster.h"

namespace ps1x::geometry {
namespace {

// Framebuffer (fx, fy) of an 8 x 8 target to clip space with w: xd = fx / 4 - 1.
Vec4 Clip(float fx, float fy, float z, float w) {
  return {(fx / 4.0f - 1.0f) * w, (fy / 4.0f - 1.0f) * w, z * w, w};
}

TEST(RasterTest, TopLeftRuleOnPixelCentres) {
  // Right triangle (0.5, 0.5), (0.5, 4.5), (4.5, 0.5): counter-clockwise on screen (y down).
  // Its top edge y = 0.5 and left edge x = 0.5 pass through pixel centres and are included;
  // the hypotenuse x + y = 5 passes through the centres with px + py = 4 and is excluded
  // (neither top nor left). Covered: px, py >= 0 with px + py <= 3, i.e. 4 + 3 + 2 + 1 = 10.
  std::vector<Vec4> clip = {Clip(0.5f, 0.5f, 0.5f, 1), Clip(0.5f, 4.5f, 0.5f, 1),
                            Clip(4.5f, 0.5f, 0.5f, 1)};
  RasterResult r = Rasterize(clip, {0, 1, 2}, {}, 8, 8);
  int count = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool want = x + y <= 3;
      EXPECT_EQ(r.covered[size_t(y) * 8 + x] != 0, want) << "pixel " << x << ", " << y;
      count += r.covered[size_t(y) * 8 + x];
    }
  EXPECT_EQ(count, 10);
  EXPECT_EQ(r.triangle[0], 0);
  EXPECT_FLOAT_EQ(r.depth[0], 0.5f);
  EXPECT_FLOAT_EQ(r.depth[63], 1.0f);
}

TEST(RasterTest, SharedEdgeCoversEachPixelOnce) {
  // The square (0.5, 0.5)-(4.5, 4.5) split along its diagonal: the diagonal's centres belong
  // to exactly one of the two triangles, and together they cover the 4 x 4 pixels whose
  // centres lie in [0.5, 4.5) on both axes (right and bottom edges excluded).
  std::vector<Vec4> clip = {Clip(0.5f, 0.5f, 0.5f, 1), Clip(0.5f, 4.5f, 0.5f, 1),
                            Clip(4.5f, 4.5f, 0.5f, 1), Clip(4.5f, 0.5f, 0.5f, 1)};
  RasterResult r = Rasterize(clip, {0, 1, 2, 0, 2, 3}, {}, 8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(r.covered[size_t(y) * 8 + x] != 0, x < 4 && y < 4) << x << ", " << y;
  // Triangle 0 (0, 1, 2) lies below the diagonal (x <= y). Reordered to a positive area it
  // is (0, 2, 1), whose edge 0 -> 2 goes down (dy > 0): not top-left, so the diagonal's
  // centres (k + 0.5, k + 0.5) are not its. Triangle 1 (0, 2, 3) reordered is (0, 3, 2),
  // whose edge 2 -> 0 goes up (dy < 0): a left edge, so it owns the diagonal.
  EXPECT_EQ(r.triangle[1 * 8 + 1], 1);
  EXPECT_EQ(r.triangle[3 * 8 + 0], 0);
  EXPECT_EQ(r.triangle[0 * 8 + 3], 1);
}

TEST(RasterTest, BackFacesAreCulled) {
  std::vector<Vec4> clip = {Clip(0.5f, 0.5f, 0.5f, 1), Clip(4.5f, 0.5f, 0.5f, 1),
                            Clip(0.5f, 4.5f, 0.5f, 1)};
  RasterResult r = Rasterize(clip, {0, 1, 2}, {}, 8, 8);
  for (uint8_t c : r.covered) EXPECT_EQ(c, 0);
}

TEST(RasterTest, PerspectiveCorrectInterpolation) {
  // Screen vertices A (0, 0), B (0, 8), C (8, 0) with w = 1, 1, 4 and attribute 0, 0, 1.
  // At pixel (1, 0), centre (1.5, 0.5): screen barycentrics l_C = 1.5 / 8 = 3/16,
  // l_B = 0.5 / 8 = 1/16, l_A = 12/16. Perspective: q = l / w = (12/16, 1/16, 3/64),
  // a = (3/64) / (48/64 + 4/64 + 3/64) = 3/55 (screen-linear interpolation would give 3/16).
  std::vector<Vec4> clip = {Clip(0, 0, 0.5f, 1), Clip(0, 8, 0.5f, 1), Clip(8, 0, 0.5f, 4)};
  std::vector<Vec4> attr = {{0, 0, 0, 1}, {0, 0, 0, 1}, {1, 2, 0, 1}};
  RasterResult r = Rasterize(clip, {0, 1, 2}, {&attr}, 8, 8);
  ASSERT_TRUE(r.covered[1]);
  ASSERT_EQ(r.attributes.size(), 1u);
  EXPECT_NEAR(r.attributes[0][1][0], 3.0f / 55.0f, 1e-7);
  EXPECT_NEAR(r.attributes[0][1][1], 6.0f / 55.0f, 1e-7);
  EXPECT_NEAR(r.attributes[0][1][3], 1.0f, 1e-7);
  // Depth is screen-linear: all vertices at z = 0.5.
  EXPECT_NEAR(r.depth[1], 0.5f, 1e-7);
}

TEST(RasterTest, DepthTestKeepsTheNearestTriangle) {
  // The same triangle three times at depths 0.5, 0.25, 0.75: the second one wins everywhere.
  std::vector<Vec4> clip;
  for (float z : {0.5f, 0.25f, 0.75f})
    for (auto [x, y] : {std::pair{0.5f, 0.5f}, {0.5f, 4.5f}, {4.5f, 0.5f}})
      clip.push_back(Clip(x, y, z, 1));
  RasterResult r = Rasterize(clip, {0, 1, 2, 3, 4, 5, 6, 7, 8}, {}, 8, 8);
  EXPECT_EQ(r.triangle[0], 1);
  EXPECT_FLOAT_EQ(r.depth[0], 0.25f);
}

TEST(RasterTest, SphereCoverageIsRoundAndCentred) {
  // A unit sphere seen from z = 3 with fov 45: its silhouette's angular radius is
  // asin(1/3) = 19.47 deg, i.e. tan(19.47) / tan(22.5) = 0.8536 of the half-height: a disc of
  // radius 27.3 pixels in a 64 x 64 target. The centre pixel is covered, a corner is not, and
  // pixels 22 from the centre on the axes are in, 31 are out.
  GeometrySpec s;
  Mesh m = BuildMesh(s);
  auto d = Prepare(s, m, 64, 64);
  ASSERT_TRUE(d) << d.error().message;
  RasterResult r = Rasterize(*d, 64, 64);
  auto at = [&](int x, int y) { return r.covered[size_t(y) * 64 + x] != 0; };
  EXPECT_TRUE(at(32, 32));
  EXPECT_FALSE(at(0, 0));
  EXPECT_TRUE(at(32 + 22, 32));
  EXPECT_TRUE(at(32, 32 - 22));
  EXPECT_FALSE(at(32 + 31, 32));
  EXPECT_FALSE(at(32, 32 - 31));
}

}  // namespace
}  // namespace ps1x::geometry
