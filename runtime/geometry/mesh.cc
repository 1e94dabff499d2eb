#include "runtime/geometry/mesh.h"

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace ps1x::geometry {
namespace {

struct Name {
  std::string_view name;
  Quantity quantity;
};
constexpr Name kNames[] = {
    {"uv", Quantity::kUv},
    {"position", Quantity::kPosition},
    {"light_volume", Quantity::kLightVolume},
    {"normal", Quantity::kNormal},
    {"tangent_light", Quantity::kTangentLight},
    {"tangent_light_raw", Quantity::kTangentLightRaw},
    {"tangent_eye", Quantity::kTangentEye},
    {"tangent_half", Quantity::kTangentHalf},
};

glm::vec3 G(const Vec3& v) {
  return {v[0], v[1], v[2]};
}
Vec3 A(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

void AddQuad(std::vector<uint32_t>& idx, uint32_t a, uint32_t b, uint32_t c, uint32_t d, bool first,
             bool second) {
  if (first) idx.insert(idx.end(), {a, b, c});
  if (second) idx.insert(idx.end(), {a, c, d});
}

}  // namespace

std::optional<Output> ParseOutputName(std::string_view name) {
  Output out;
  constexpr std::string_view kSuffix = "_biased";
  if (name.size() > kSuffix.size() && name.substr(name.size() - kSuffix.size()) == kSuffix) {
    out.biased = true;
    name.remove_suffix(kSuffix.size());
  }
  for (const Name& n : kNames) {
    if (n.name != name) continue;
    out.quantity = n.quantity;
    return out;
  }
  return std::nullopt;
}

std::string OutputNameList() {
  std::string list;
  for (const Name& n : kNames) list += (list.empty() ? "" : ", ") + std::string(n.name);
  return list;
}

std::string RegisterName(int index) {
  return index < 2 ? "v" + std::to_string(index) : "t" + std::to_string(index - 2);
}

Mesh BuildMesh(const GeometrySpec& spec) {
  Mesh m;
  if (spec.shape == Shape::kSphere) {
    const int segments = spec.tessellation[0], rings = spec.tessellation[1];
    const float pi = glm::pi<float>();
    for (int i = 0; i <= rings; ++i) {
      const float theta = pi * float(i) / float(rings);
      const float st = std::sin(theta), ct = std::cos(theta);
      for (int j = 0; j <= segments; ++j) {
        const float phi = 2.0f * pi * (float(j) / float(segments) - 0.5f);
        const float sp = std::sin(phi), cp = std::cos(phi);
        const glm::vec3 n(st * sp, ct, st * cp);
        m.normals.push_back(A(n));
        m.positions.push_back(A(spec.radius * n));
        m.tangents.push_back({cp, 0.0f, -sp});
        m.bitangents.push_back({ct * sp, -st, ct * cp});
        m.uvs.push_back({float(j) / float(segments), float(i) / float(rings)});
      }
    }
    const uint32_t row = uint32_t(segments) + 1;
    for (int i = 0; i < rings; ++i) {
      for (int j = 0; j < segments; ++j) {
        const uint32_t a = uint32_t(i) * row + uint32_t(j), b = a + row, c = b + 1, d = a + 1;
        // (a, b, c) has zero area at the north pole (a and d coincide there, not a and b):
        // there the triangle (a, c, d) is the degenerate one; at the south pole b and c
        // coincide, which makes (a, b, c) degenerate.
        AddQuad(m.indices, a, b, c, d, i != rings - 1, i != 0);
      }
    }
  } else {
    const int nx = spec.tessellation[0], ny = spec.tessellation[1];
    for (int i = 0; i <= ny; ++i) {
      const float v = float(i) / float(ny);
      for (int j = 0; j <= nx; ++j) {
        const float u = float(j) / float(nx);
        m.positions.push_back({(u - 0.5f) * spec.size[0], (0.5f - v) * spec.size[1], 0.0f});
        m.normals.push_back({0, 0, 1});
        m.tangents.push_back({1, 0, 0});
        m.bitangents.push_back({0, -1, 0});
        m.uvs.push_back({u, v});
      }
    }
    const uint32_t row = uint32_t(nx) + 1;
    for (int i = 0; i < ny; ++i)
      for (int j = 0; j < nx; ++j) {
        const uint32_t a = uint32_t(i) * row + uint32_t(j), b = a + row, c = b + 1, d = a + 1;
        AddQuad(m.indices, a, b, c, d, true, true);
      }
  }
  return m;
}

Vec4 VertexOutput(const GeometrySpec& spec, const Mesh& mesh, size_t v, const Output& output) {
  const glm::vec3 p = G(mesh.positions[v]);
  const glm::vec3 t = G(mesh.tangents[v]), b = G(mesh.bitangents[v]), n = G(mesh.normals[v]);
  auto tangent = [&](const glm::vec3& x) {
    return glm::vec3(glm::dot(x, t), glm::dot(x, b), glm::dot(x, n));
  };
  const glm::vec3 to_light = G(spec.light) - p;
  const glm::vec3 l = glm::normalize(to_light);
  const glm::vec3 e = glm::normalize(G(spec.camera.eye) - p);
  glm::vec3 x(0.0f);
  switch (output.quantity) {
    case Quantity::kUv:
      x = glm::vec3(mesh.uvs[v][0], mesh.uvs[v][1], 0.0f);
      break;
    case Quantity::kPosition:
      x = p;
      break;
    case Quantity::kLightVolume:
      x = (p - G(spec.light)) / spec.light_radius;
      break;
    case Quantity::kNormal:
      x = n;
      break;
    case Quantity::kTangentLight:
      x = tangent(l);
      break;
    case Quantity::kTangentLightRaw:
      x = tangent(to_light);
      break;
    case Quantity::kTangentEye:
      x = tangent(e);
      break;
    case Quantity::kTangentHalf:
      x = tangent(glm::normalize(l + e));
      break;
  }
  if (output.biased) x = x * 0.5f + glm::vec3(0.5f);
  return {x.x, x.y, x.z, 1.0f};
}

Result<DrawableMesh> Prepare(const GeometrySpec& spec, const Mesh& mesh, int width, int height) {
  const Camera& cam = spec.camera;
  const glm::vec3 eye = G(cam.eye), target = G(cam.target), up = G(cam.up);
  const glm::vec3 forward = target - eye;
  if (glm::length(forward) == 0.0f || glm::length(glm::cross(forward, up)) == 0.0f) {
    return Error{ErrorKind::kInvalidInput,
                 "the camera's eye and target coincide or its up vector is parallel to the view"};
  }
  const glm::mat4 view = glm::lookAt(eye, target, up);
  const glm::mat4 proj = glm::perspectiveRH_ZO(
      glm::radians(cam.fov_y), float(width) / float(height), cam.near_plane, cam.far_plane);
  const glm::mat4 vp = proj * view;
  DrawableMesh d;
  d.indices = mesh.indices;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    glm::vec4 c = vp * glm::vec4(G(mesh.positions[v]), 1.0f);
    c.y = -c.y;
    if (!(c.w > 0.0f) || !(c.z >= 0.0f) || !(c.z <= c.w)) {
      return Error{ErrorKind::kInvalidInput,
                   "the mesh reaches outside the camera's depth range (near " +
                       std::to_string(cam.near_plane) + ", far " + std::to_string(cam.far_plane) +
                       "); move the eye away from the mesh or widen the range"};
    }
    d.clip.push_back({c.x, c.y, c.z, c.w});
  }
  for (size_t r = 0; r < spec.outputs.size(); ++r) {
    if (!spec.outputs[r]) continue;
    d.attributes[r].reserve(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v)
      d.attributes[r].push_back(VertexOutput(spec, mesh, v, *spec.outputs[r]));
  }
  return d;
}

}  // namespace ps1x::geometry
