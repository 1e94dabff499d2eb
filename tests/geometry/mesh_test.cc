#include <gtest/gtest.h>

#include <cmath>

#include "runtime/geometry/mesh.h"

namespace ps1x::geometry {
namespace {

double Dot(const Vec3& a, const Vec3& b) {
  return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
}
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

GeometrySpec Sphere(int segments, int rings) {
  GeometrySpec s;
  s.shape = Shape::kSphere;
  s.tessellation = {segments, rings};
  s.radius = 2.0f;
  return s;
}

TEST(MeshTest, SphereCounts) {
  // (segments + 1) * (rings + 1) vertices (seam duplicated); 2 triangles per quad except one
  // at each of the 2 * segments pole quads: 2 * 8 * 4 - 2 * 8 = 48 triangles.
  Mesh m = BuildMesh(Sphere(8, 4));
  EXPECT_EQ(m.positions.size(), 9u * 5u);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  EXPECT_EQ(m.uvs.size(), m.positions.size());
  EXPECT_EQ(m.indices.size(), 48u * 3u);
}

TEST(MeshTest, SphereFramesAreOrthonormalAndPositionsOnTheSurface) {
  Mesh m = BuildMesh(Sphere(12, 7));
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3 &n = m.normals[v], &t = m.tangents[v], &b = m.bitangents[v];
    EXPECT_NEAR(Dot(n, n), 1.0, 1e-6) << v;
    EXPECT_NEAR(Dot(t, t), 1.0, 1e-6) << v;
    EXPECT_NEAR(Dot(b, b), 1.0, 1e-6) << v;
    EXPECT_NEAR(Dot(n, t), 0.0, 1e-6) << v;
    EXPECT_NEAR(Dot(n, b), 0.0, 1e-6) << v;
    EXPECT_NEAR(Dot(t, b), 0.0, 1e-6) << v;
    // T along +u, B along +v (downwards in the texture): T x B = -N (the D3D frame).
    Vec3 c = Cross(t, b);
    EXPECT_NEAR(Dot(c, n), -1.0, 1e-6) << v;
    // P = r N with r = 2.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.positions[v][k], 2.0f * n[k], 1e-6) << v;
  }
  // Vertex (i = 0, j): the north pole; (rings, j): the south pole; uv of (3, 4) is (4/12, 3/7).
  EXPECT_NEAR(m.positions[0][1], 2.0f, 1e-6);
  EXPECT_NEAR(m.positions[m.positions.size() - 1][1], -2.0f, 1e-6);
  EXPECT_FLOAT_EQ(m.uvs[3 * 13 + 4][0], 4.0f / 12.0f);
  EXPECT_FLOAT_EQ(m.uvs[3 * 13 + 4][1], 3.0f / 7.0f);
}

TEST(MeshTest, SphereTrianglesFaceOutwards) {
  // Counter-clockwise seen from outside: (b - a) x (c - a) points along the outward normal.
  Mesh m = BuildMesh(Sphere(10, 6));
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3 &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]],
               &c = m.positions[m.indices[t + 2]];
    Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n = Cross(ab, ac);
    Vec3 centre{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    EXPECT_GT(Dot(n, n), 0.0) << "triangle " << t / 3 << " has zero area";
    EXPECT_GT(Dot(n, centre), 0.0) << "triangle " << t / 3 << " faces inwards";
  }
}

TEST(MeshTest, PlaneCountsAndFrame) {
  GeometrySpec s;
  s.shape = Shape::kPlane;
  s.tessellation = {3, 2};
  s.size = {4.0f, 2.0f};
  Mesh m = BuildMesh(s);
  EXPECT_EQ(m.positions.size(), 4u * 3u);
  EXPECT_EQ(m.indices.size(), 3u * 2u * 2u * 3u);
  // Vertex 0 is uv (0, 0) at (-sx/2, +sy/2); the last is uv (1, 1) at (+sx/2, -sy/2).
  EXPECT_EQ(m.positions[0], (Vec3{-2.0f, 1.0f, 0.0f}));
  EXPECT_EQ(m.positions.back(), (Vec3{2.0f, -1.0f, 0.0f}));
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3 &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]],
               &c = m.positions[m.indices[t + 2]];
    Vec3 n = Cross({b[0] - a[0], b[1] - a[1], 0}, {c[0] - a[0], c[1] - a[1], 0});
    EXPECT_GT(n[2], 0.0f) << "triangle " << t / 3 << " must face +z";
  }
}

TEST(MeshTest, OutputNames) {
  auto o = ParseOutputName("tangent_half_biased");
  ASSERT_TRUE(o);
  EXPECT_EQ(o->quantity, Quantity::kTangentHalf);
  EXPECT_TRUE(o->biased);
  o = ParseOutputName("uv");
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->biased);
  EXPECT_FALSE(ParseOutputName("tangent"));
  EXPECT_FALSE(ParseOutputName("_biased"));
}

TEST(MeshTest, TangentSpaceVectorsOnThePlane) {
  // Plane vertex 0 at P = (-1, 1, 0) (size 2 x 2), frame T = +x, B = -y, N = +z.
  // Light (-1, 1, 2): L = (0, 0, 1) in world and in tangent space; biased (0.5, 0.5, 1).
  // Eye (-1, 4, 4): P->eye = (0, 3, 4) / 5, tangent space (0, -0.6, 0.8).
  // H = normalize((0, 0, 1) + (0, 0.6, 0.8) [world]) = (0, 0.6, 1.8) / sqrt(3.6):
  // world (0, 0.316228, 0.948683), tangent (0, -0.316228, 0.948683).
  GeometrySpec s;
  s.shape = Shape::kPlane;
  s.tessellation = {1, 1};
  s.light = {-1, 1, 2};
  s.camera.eye = {-1, 4, 4};
  s.light_radius = 4.0f;
  Mesh m = BuildMesh(s);
  auto out = [&](const char* name) { return VertexOutput(s, m, 0, *ParseOutputName(name)); };
  Vec4 l = out("tangent_light");
  EXPECT_NEAR(l[0], 0.0f, 1e-6);
  EXPECT_NEAR(l[1], 0.0f, 1e-6);
  EXPECT_NEAR(l[2], 1.0f, 1e-6);
  EXPECT_EQ(l[3], 1.0f);
  Vec4 lb = out("tangent_light_biased");
  EXPECT_NEAR(lb[0], 0.5f, 1e-6);
  EXPECT_NEAR(lb[2], 1.0f, 1e-6);
  Vec4 e = out("tangent_eye");
  EXPECT_NEAR(e[1], -0.6f, 1e-6);
  EXPECT_NEAR(e[2], 0.8f, 1e-6);
  Vec4 h = out("tangent_half");
  EXPECT_NEAR(h[0], 0.0f, 1e-6);
  EXPECT_NEAR(h[1], -0.316228f, 1e-5);
  EXPECT_NEAR(h[2], 0.948683f, 1e-5);
  // Raw light vector: light - P = (0, 0, 2); light volume: (P - light) / 4 = (0, 0, -0.5).
  EXPECT_NEAR(out("tangent_light_raw")[2], 2.0f, 1e-6);
  EXPECT_NEAR(out("light_volume")[2], -0.5f, 1e-6);
  EXPECT_EQ(out("uv"), (Vec4{0, 0, 0, 1}));
}

TEST(MeshTest, PrepareRejectsMeshBehindTheCamera) {
  GeometrySpec s;  // unit sphere, eye at z = 3 by default
  s.camera.eye = {0, 0, 0.5f};
  Mesh m = BuildMesh(s);
  Result<DrawableMesh> behind = Prepare(s, m, 16, 16);
  ASSERT_FALSE(behind);
  EXPECT_EQ(behind.error().kind, ErrorKind::kInvalidInput);
  EXPECT_NE(behind.error().message.find("depth range"), std::string::npos)
      << behind.error().message;
  s.camera.eye = {0, 0, 3};
  auto d = Prepare(s, m, 16, 16);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->clip.size(), m.positions.size());
  // The front point (i = rings / 2, j = segments / 2: theta = pi / 2, phi = 0) at (0, 0, 1)
  // projects to the image centre.
  const size_t front =
      size_t(s.tessellation[1] / 2) * size_t(s.tessellation[0] + 1) + size_t(s.tessellation[0] / 2);
  EXPECT_NEAR(d->clip[front][0] / d->clip[front][3], 0.0f, 1e-6);
  EXPECT_NEAR(d->clip[front][1] / d->clip[front][3], 0.0f, 1e-6);
}

}  // namespace
}  // namespace ps1x::geometry
