// "alpha_test" and "fog" of a scene file: the steps after the shader (backend/post_shader.h).
//
//   "alpha_test": {"func": "greater", "ref": 128}
//       func: never, less, equal, lessequal, greater, notequal, greaterequal, always;
//       ref: D3DRS_ALPHAREF, an integer 0 to 255 (needed by the functions that compare).
//   "fog": {"mode": "linear", "color": [R, G, B], "start": 0.25, "end": 0.75,
//           "density": 2, "input": [d] or {top_left, top_right, bottom_left}}
//       mode: linear, exp, exp2 or factor (the input is the fog factor); color: D3DRS_FOGCOLOR
//       as three codes 0 to 255 (default black); start and end (linear, different), density
//       (exp, exp2): numbers; input: the fog input d as an input (its x component), required.
#include <cmath>
#include <string>

#include "runtime/scene/scene_reader.h"

namespace ps1x::scene::detail {

void ParseAlphaTest(Reader& r, const Json& j, Scene& s) {
  const std::string path = "alpha_test";
  if (!r.Object(j, path)) return;
  r.CheckKeys(j, path, {"func", "ref", "comment"});
  if (!j.contains("func")) {
    r.Error(path, kMissingKey,
            "missing key 'func' (never, less, equal, lessequal, greater, notequal, "
            "greaterequal or always)");
    return;
  }
  auto func = r.Choice(
      j["func"], Join(path, "func"),
      {"never", "less", "equal", "lessequal", "greater", "notequal", "greaterequal", "always"});
  if (!func) return;
  s.post.alpha = backend::AlphaFunc(*func + 1);
  if (j.contains("ref")) {
    auto ref = r.Integer(j["ref"], Join(path, "ref"), 0, 255);
    if (ref) s.post_values.alpha_ref = int(*ref);
  } else if (s.post.ReadsAlphaRef()) {
    r.Error(path, kMissingKey,
            "missing key 'ref' (D3DRS_ALPHAREF, 0 to 255) of the '" +
                std::string(backend::AlphaFuncName(s.post.alpha)) + "' test");
  }
}

void ParseFog(Reader& r, const Json& j, Scene& s) {
  const std::string path = "fog";
  if (!r.Object(j, path)) return;
  r.CheckKeys(j, path, {"mode", "color", "start", "end", "density", "input", "comment"});
  if (!j.contains("mode")) {
    r.Error(path, kMissingKey, "missing key 'mode' (linear, exp, exp2 or factor)");
    return;
  }
  auto mode = r.Choice(j["mode"], Join(path, "mode"), {"exp", "exp2", "linear", "factor"});
  if (!mode) return;
  s.post.fog = backend::FogMode(*mode + 1);
  if (j.contains("color")) {
    const Json& c = j["color"];
    const std::string cp = Join(path, "color");
    if (!c.is_array() || c.size() != 3) {
      r.Error(cp, kWrongType, "expected [R, G, B], three codes 0 to 255, got " + TypeName(c));
    } else {
      for (size_t i = 0; i < 3; ++i)
        if (auto v = r.Integer(c[i], Join(cp, std::to_string(i)), 0, 255))
          s.post_values.fog_color[i] = uint8_t(*v);
    }
  }
  auto number = [&](const char* key, float* out, const char* what) {
    if (!j.contains(key)) {
      if (what) r.Error(path, kMissingKey, std::string("missing key '") + key + "' (" + what + ")");
      return;
    }
    if (auto v = r.Float(j[key], Join(path, key))) *out = *v;
  };
  const bool linear = s.post.fog == backend::FogMode::kLinear;
  const bool exp = s.post.fog == backend::FogMode::kExp || s.post.fog == backend::FogMode::kExp2;
  number("start", &s.post_values.fog_start, linear ? "D3DRS_FOGSTART of linear fog" : nullptr);
  number("end", &s.post_values.fog_end, linear ? "D3DRS_FOGEND of linear fog" : nullptr);
  number("density", &s.post_values.fog_density, exp ? "D3DRS_FOGDENSITY" : nullptr);
  if (linear && j.contains("start") && j.contains("end") &&
      s.post_values.fog_start == s.post_values.fog_end)
    r.Error(Join(path, "end"), kBadValue, "linear fog needs an end that differs from the start");
  if (!j.contains("input")) {
    r.Error(path, kMissingKey,
            "missing key 'input' (the fog input d: [d] or a gradient of its x component)");
    return;
  }
  if (auto in = ParseInput(r, j["input"], Join(path, "input"))) {
    if (in->gradient && s.geometry)
      r.Error(Join(path, "input"), kBadValue,
              "a scene with geometry takes a constant fog input, not a gradient");
    else
      s.fog_input = *in;
  }
}

}  // namespace ps1x::scene::detail
