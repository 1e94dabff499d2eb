// A mesh drawn on the Vulkan device against the reference rasterizer: coverage may differ only
// on silhouette pixels, the interpolated inputs must agree where both cover a pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/geometry/mesh.h"
#include "runtime/geometry/raster.h"
#include "tests/vulkan/vulkan_test_env.h"

namespace ps1x::geometry {
namespace {

using vulkan::testing::VulkanTest;

class MeshDrawTest : public VulkanTest {
 protected:
  struct Compared {
    vulkan::DrawResult gpu;
    RasterResult cpu;
    int coverage_differences = 0;
    int silhouette = 0;  ///< CPU-covered pixels with an uncovered 8-neighbour
    int both = 0;
    double max_input_diff = 0;
  };

  Compared DrawAndCompare(const GeometrySpec& spec, int w, int h, const std::string& fragment,
                          bool discards) {
    Compared c;
    Mesh mesh = BuildMesh(spec);
    auto d = Prepare(spec, mesh, w, h);
    EXPECT_TRUE(d) << (d ? "" : d.error().message);
    if (!d) return c;
    c.cpu = Rasterize(*d, w, h);
    vulkan::DrawRequest req;
    req.width = uint32_t(w);
    req.height = uint32_t(h);
    req.fragment_spirv = Fragment(fragment);
    req.varyings.push_back(vulkan::Varying::Constant("t0", 2, {0, 0, 0, 1}));
    req.clear_color = {0.25f, 0, 0, 1};
    req.capture_inputs = true;
    req.discards = discards;
    vulkan::Mesh m;
    for (const Vec4& p : d->clip) m.positions.push_back(p);
    m.indices = d->indices;
    m.varyings.emplace_back(d->attributes[2].begin(), d->attributes[2].end());
    req.mesh = std::move(m);
    c.gpu = MustDraw(req);
    if (c.gpu.covered.size() != size_t(w) * h || c.gpu.inputs.size() != 1) {
      ADD_FAILURE() << "no coverage or capture read back";
      return c;
    }
    auto cpu_at = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < w && y < h && c.cpu.covered[size_t(y) * w + x] != 0;
    };
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const size_t i = size_t(y) * w + x;
        bool edge = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (cpu_at(x + dx, y + dy) != cpu_at(x, y)) edge = true;
        if (edge && cpu_at(x, y)) ++c.silhouette;
        if ((c.gpu.covered[i] != 0) != cpu_at(x, y)) {
          ++c.coverage_differences;
          EXPECT_TRUE(edge) << "coverage differs away from the silhouette at " << x << ", " << y;
        }
        if (c.gpu.covered[i] && cpu_at(x, y)) {
          ++c.both;
          for (int k = 0; k < 4; ++k)
            c.max_input_diff = std::max(
                c.max_input_diff,
                std::fabs(double(c.gpu.inputs[0].values[i][k]) - c.cpu.attributes[2][i][k]));
        }
        if (!c.gpu.covered[i]) {
          // Uncovered pixels keep the clear colour (0.25 -> 64 in UNORM8) and are not discarded.
          EXPECT_EQ(c.gpu.rgba8[i * 4 + 0], 64) << x << ", " << y;
          EXPECT_EQ(c.gpu.rgba8[i * 4 + 3], 255) << x << ", " << y;
          if (discards) {
            EXPECT_EQ(c.gpu.discarded[i], 0);
          }
        }
      }
    }
    return c;
  }
};

constexpr const char* kPassThrough =
    "#version 450\n"
    "layout(location = 2) in vec4 t0;\n"
    "layout(location = 0) out vec4 color;\n"
    "void main() { color = t0; }\n";

TEST_F(MeshDrawTest, SphereCoverageAndUvMatchTheReference) {
  GeometrySpec s;
  s.tessellation = {24, 12};
  s.outputs[2] = Output{Quantity::kUv, false};
  Compared c = DrawAndCompare(s, 64, 64, kPassThrough, false);
  // The disc has radius ~27.3 pixels (raster_test): about 2340 pixels, ~170 on the silhouette.
  EXPECT_GT(c.both, 2000);
  EXPECT_GT(c.silhouette, 100);
  // Only a few silhouette pixels may flip (centres within rounding of an edge).
  EXPECT_LE(c.coverage_differences, c.silhouette / 10);
  std::printf(
      "sphere: %d covered by both, %d coverage differences, %d silhouette pixels, "
      "max |uv difference| %.3g\n",
      c.both, c.coverage_differences, c.silhouette, c.max_input_diff);
  // uv interpolation agrees to float rounding (values in [0, 1]).
  EXPECT_LT(c.max_input_diff, 1e-4);
  // The centre pixel shows uv (0.5, 0.5) of the front of the sphere (phi = 0, theta = pi / 2):
  // rgba8 (128, 128, 0, 255) within one unit (the centre of pixel (32, 32) is half a pixel
  // off the image centre, about 0.003 in u and v).
  const size_t centre = (32 * 64 + 32) * 4;
  EXPECT_NEAR(c.gpu.rgba8[centre + 0], 128, 1);
  EXPECT_NEAR(c.gpu.rgba8[centre + 1], 128, 1);
  EXPECT_EQ(c.gpu.rgba8[centre + 3], 255);
}

TEST_F(MeshDrawTest, TiltedPlaneIsPerspectiveCorrect) {
  GeometrySpec s;
  s.shape = Shape::kPlane;
  s.tessellation = {2, 2};
  s.size = {2.0f, 2.0f};
  s.camera.eye = {0, -2.5f, 1.5f};  // looking up the plane at a grazing angle
  s.outputs[2] = Output{Quantity::kUv, false};
  Compared c = DrawAndCompare(s, 48, 32, kPassThrough, false);
  EXPECT_GT(c.both, 300);
  EXPECT_LE(c.coverage_differences, c.silhouette / 10 + 1);
  EXPECT_LT(c.max_input_diff, 1e-4);
}

TEST_F(MeshDrawTest, DiscardOnlyInsideTheMesh) {
  GeometrySpec s;
  s.tessellation = {16, 8};
  s.outputs[2] = Output{Quantity::kUv, false};
  const char* fs =
      "#version 450\n"
      "layout(location = 2) in vec4 t0;\n"
      "layout(location = 0) out vec4 color;\n"
      "void main() { if (t0.x > 0.5) discard; color = t0; }\n";
  Compared c = DrawAndCompare(s, 32, 32, fs, true);
  ASSERT_EQ(c.gpu.discarded.size(), 32u * 32u);
  int discarded = 0;
  for (int i = 0; i < 32 * 32; ++i) {
    if (!c.gpu.discarded[size_t(i)]) continue;
    ++discarded;
    EXPECT_TRUE(c.gpu.covered[size_t(i)]);
    EXPECT_GT(c.gpu.inputs[0].values[size_t(i)][0], 0.5f);
  }
  // u > 0.5 is phi > 0, x = sin(theta) sin(phi) > 0: the right half of the visible disc.
  EXPECT_GT(discarded, c.both * 4 / 10);
  EXPECT_LT(discarded, c.both * 6 / 10);
}

TEST_F(MeshDrawTest, RejectsBadMeshes) {
  vulkan::DrawRequest req;
  req.width = 4;
  req.height = 4;
  req.fragment_spirv = Fragment(kPassThrough);
  req.varyings.push_back(vulkan::Varying::Constant("t0", 2, {0, 0, 0, 1}));
  vulkan::Mesh m;
  m.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
  m.indices = {0, 1, 3};
  req.mesh = m;
  auto r = vulkan::Draw(ctx(), req);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, vulkan::ErrorKind::kInvalidRequest);
  m.indices = {0, 1, 2};
  m.varyings = {{{0, 0, 0, 1}}};  // one value for three vertices
  req.mesh = m;
  r = vulkan::Draw(ctx(), req);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, vulkan::ErrorKind::kInvalidRequest);
}

}  // namespace
}  // namespace ps1x::geometry
