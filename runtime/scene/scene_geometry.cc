// "geometry" of a scene file: the mesh drawn instead of the full-screen quad, its camera and
// light, and the per-vertex value each input register receives.
#include <string>
#include <utility>

#include "runtime/scene/scene_reader.h"

namespace ps1x::scene::detail {
namespace {

std::optional<geometry::Vec3> ParseVec3(Reader& r, const Json& j, const std::string& path) {
  auto v = r.Floats(j, path, 3, 3);
  if (!v) return std::nullopt;
  return geometry::Vec3{(*v)[0], (*v)[1], (*v)[2]};
}

}  // namespace

// "geometry": {"type", "tessellation", "radius" | "size", "camera", "light", "light_radius",
// "outputs"}; see runtime/geometry/mesh.h for the conventions.
std::optional<geometry::GeometrySpec> ParseGeometry(Reader& r, const Json& j,
                                                    const std::string& path) {
  if (!r.Object(j, path)) return std::nullopt;
  r.CheckKeys(j, path,
              {"type", "tessellation", "radius", "size", "camera", "light", "light_radius",
               "outputs", "comment"});
  geometry::GeometrySpec g;
  bool ok = true;
  auto positive = [&](const Json& v, const std::string& p, float* out) {
    auto f = r.Float(v, p);
    if (f && *f > 0.0f && *f < 1e6f) {
      *out = *f;
      return;
    }
    if (f) r.Error(p, kBadValue, "expected a positive number below 1e6");
    ok = false;
  };
  if (!j.contains("type")) {
    r.Error(path, kMissingKey, "missing key 'type' (\"sphere\" or \"plane\")");
    return std::nullopt;
  }
  auto type = r.Choice(j["type"], Join(path, "type"), {"sphere", "plane"});
  if (!type) return std::nullopt;
  g.shape = *type == 0 ? geometry::Shape::kSphere : geometry::Shape::kPlane;
  if (g.shape == geometry::Shape::kPlane) g.tessellation = {8, 8};
  if (j.contains("tessellation")) {
    const std::string p = Join(path, "tessellation");
    const Json& t = j["tessellation"];
    if (!t.is_array() || t.size() != 2) {
      r.Error(p, kWrongType, "expected [a, b], got " + TypeName(t));
      ok = false;
    } else {
      const bool sphere = g.shape == geometry::Shape::kSphere;
      auto a = r.Integer(t[0], Join(p, "0"), sphere ? 3 : 1, geometry::kMaxTessellation);
      auto b = r.Integer(t[1], Join(p, "1"), sphere ? 2 : 1, geometry::kMaxTessellation);
      if (a && b)
        g.tessellation = {int(*a), int(*b)};
      else
        ok = false;
    }
  }
  if (j.contains("radius")) positive(j["radius"], Join(path, "radius"), &g.radius);
  if (j.contains("size")) {
    const std::string p = Join(path, "size");
    const Json& sz = j["size"];
    if (!sz.is_array() || sz.size() != 2) {
      r.Error(p, kWrongType, "expected [width, height], got " + TypeName(sz));
      ok = false;
    } else {
      positive(sz[0], Join(p, "0"), &g.size[0]);
      positive(sz[1], Join(p, "1"), &g.size[1]);
    }
  }
  if (j.contains("camera")) {
    const std::string p = Join(path, "camera");
    const Json& c = j["camera"];
    if (!r.Object(c, p)) return std::nullopt;
    r.CheckKeys(c, p, {"eye", "target", "up", "fov_y", "near", "far"});
    for (auto [key, out] :
         {std::pair{"eye", &g.camera.eye}, {"target", &g.camera.target}, {"up", &g.camera.up}}) {
      if (!c.contains(key)) continue;
      auto v = ParseVec3(r, c[key], Join(p, key));
      if (v)
        *out = *v;
      else
        ok = false;
    }
    if (c.contains("fov_y")) {
      auto f = r.Float(c["fov_y"], Join(p, "fov_y"));
      if (f && *f > 0.0f && *f < 180.0f)
        g.camera.fov_y = *f;
      else {
        if (f) r.Error(Join(p, "fov_y"), kBadValue, "the field of view takes 0 < fov_y < 180");
        ok = false;
      }
    }
    if (c.contains("near")) positive(c["near"], Join(p, "near"), &g.camera.near_plane);
    if (c.contains("far")) positive(c["far"], Join(p, "far"), &g.camera.far_plane);
    if (ok && !(g.camera.near_plane < g.camera.far_plane)) {
      r.Error(p, kBadValue, "the near plane must be closer than the far plane");
      ok = false;
    }
  }
  if (j.contains("light")) {
    auto v = ParseVec3(r, j["light"], Join(path, "light"));
    if (v)
      g.light = *v;
    else
      ok = false;
  }
  if (j.contains("light_radius"))
    positive(j["light_radius"], Join(path, "light_radius"), &g.light_radius);
  if (!j.contains("outputs")) {
    r.Error(path, kMissingKey,
            "missing key 'outputs' (the per-vertex value of each input register, e.g. "
            "{\"t0\": \"uv\"})");
    return std::nullopt;
  }
  const std::string op = Join(path, "outputs");
  if (!r.Object(j["outputs"], op)) return std::nullopt;
  for (auto it = j["outputs"].begin(); it != j["outputs"].end(); ++it) {
    const std::string p = Join(op, it.key());
    auto v = RegisterIndex(it.key(), 'v', 2);
    auto t = RegisterIndex(it.key(), 't', 6);
    if (!v && !t) {
      r.Error(p, kBadValue, "expected an input register name v0, v1 or t0 to t5");
      ok = false;
      continue;
    }
    auto name = r.String(it.value(), p);
    if (!name) {
      ok = false;
      continue;
    }
    auto out = geometry::ParseOutputName(*name);
    if (!out) {
      r.Error(p, kBadValue,
              "unknown output '" + *name + "' (expected one of " + geometry::OutputNameList() +
                  ", each also with the suffix _biased)");
      ok = false;
      continue;
    }
    g.outputs[size_t(v ? *v : 2 + *t)] = *out;
  }
  if (!ok) return std::nullopt;
  return g;
}

}  // namespace ps1x::scene::detail
