// Meshes for lit scenes (the scene key "geometry"): a tessellated sphere or a bump-mapped
// plane seen by a perspective camera, with per-vertex attributes that the lit shaders of the
// power-function chapter read (texture coordinates, positions, tangent-space light, half and
// eye vectors, optionally biased to [0, 1] for the colour registers).
//
// Conventions (world space is right-handed, y up; everything is float32, computed with GLM):
//
//   sphere   centre at the origin, `radius` r, tessellation [segments, rings]. Vertex (i, j),
//            ring i = 0..rings from the north pole (+y), segment j = 0..segments (the seam is
//            duplicated so uv is continuous): theta = pi * i / rings,
//            phi = 2 pi * (j / segments - 0.5), N = (sin theta sin phi, cos theta,
//            sin theta cos phi), P = r N, uv = (j / segments, i / rings); u = 0.5 (phi = 0)
//            faces +z, the seam (u = 0 and 1) is at the back. T = dP/du normalized = (cos phi, 0,
//            -sin phi), B = dP/dv normalized = (cos theta sin phi, -sin theta, cos theta cos phi).
//   plane    in z = 0, facing +z, `size` [sx, sy], tessellation [nx, ny] quads. uv (0, 0) is
//            the corner (-sx/2, +sy/2), u grows along +x and v along -y: T = (1, 0, 0),
//            B = (0, -1, 0), N = (0, 0, 1).
//
// The tangent frame follows the texture: T points along +u and B along +v (texture rows go
// down), the Direct3D convention of tangent-space normal maps; a tangent-space vector X is
// (X.T, X.B, X.N).
//
// Triangles are counter-clockwise seen from outside (front faces), listed quad by quad (ring
// by ring, then segment by segment), two per quad as (a, b, c), (a, c, d) with a = (i, j),
// b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1); on the sphere the zero-area triangle of
// each pole quad is left out.
//
// Camera: view = lookAt(eye, target, up), projection = perspectiveRH_ZO(fov_y, W / H, near,
// far) with clip y negated, so that world "up" is the top row of the image (Vulkan's
// framebuffer y points down) and depth runs from 0 (near) to 1 (far).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/support/result.h"

namespace ps1x::geometry {

using Vec4 = std::array<float, 4>;
using Vec3 = std::array<float, 3>;

enum class Shape : uint8_t { kSphere, kPlane };

/// What one output register receives per vertex. Vectors are 3-component with w = 1.
enum class Quantity : uint8_t {
  kUv,               ///< (u, v, 0, 1)
  kPosition,         ///< world-space position P
  kLightVolume,      ///< (P - light) / light_radius: the R of volume-bounded lighting
  kNormal,           ///< world-space unit normal N
  kTangentLight,     ///< tangent-space unit vector towards the light, L
  kTangentLightRaw,  ///< tangent-space light - P, not normalized
  kTangentEye,       ///< tangent-space unit vector towards the eye, V
  kTangentHalf,      ///< tangent-space Blinn half vector H = normalize(L + V)
};

struct Output {
  Quantity quantity = Quantity::kUv;
  bool biased = false;  ///< 0.5 * x + 0.5 on x, y and z (w stays 1)
};

/// The output names, e.g. "tangent_half_biased". Returns nullopt for an unknown name.
std::optional<Output> ParseOutputName(std::string_view name);
/// Every output name without the "_biased" suffix, for messages.
std::string OutputNameList();

struct Camera {
  Vec3 eye{0, 0, 3};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  float fov_y = 45.0f;  ///< degrees
  float near_plane = 0.1f;
  float far_plane = 100.0f;
};

struct GeometrySpec {
  Shape shape = Shape::kSphere;
  std::array<int, 2> tessellation{32, 16};  ///< sphere: [segments, rings]; plane: [nx, ny]
  float radius = 1.0f;                      ///< sphere
  std::array<float, 2> size{2.0f, 2.0f};    ///< plane
  Camera camera;
  Vec3 light{2, 2, 3};
  float light_radius = 1.0f;
  /// Output register -> quantity. Registers 0, 1 are v0, v1; 2 + n is t<n>.
  std::array<std::optional<Output>, 8> outputs{};
};

inline constexpr int kMaxTessellation = 1024;

/// The mesh in object (= world) space.
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec3> tangents;
  std::vector<Vec3> bitangents;
  std::vector<std::array<float, 2>> uvs;
  std::vector<uint32_t> indices;  ///< triangle list, front faces counter-clockwise
};

/// Builds the shape (tessellation is checked by the caller: 1..kMaxTessellation, sphere
/// segments >= 3 and rings >= 2).
Mesh BuildMesh(const GeometrySpec& spec);

/// A mesh ready to draw: clip-space positions and the per-vertex value of every output.
struct DrawableMesh {
  std::vector<Vec4> clip;         ///< per vertex
  std::vector<uint32_t> indices;  ///< triangle list
  /// Per output register (as GeometrySpec::outputs), per vertex; empty where no output.
  std::array<std::vector<Vec4>, 8> attributes;
};

/// Projects the mesh for a width x height target and computes the outputs. Fails (kInvalidInput)
/// when a vertex lies outside the camera's near..far depth range (the reference rasterizer
/// does not clip) or the camera is degenerate.
Result<DrawableMesh> Prepare(const GeometrySpec& spec, const Mesh& mesh, int width, int height);

/// The per-vertex value of `output` at vertex `v` of `mesh`, for the spec's light and eye.
Vec4 VertexOutput(const GeometrySpec& spec, const Mesh& mesh, size_t v, const Output& output);

/// "v0", "v1", "t0".."t5" for an output register index 0..7.
std::string RegisterName(int index);

}  // namespace ps1x::geometry
