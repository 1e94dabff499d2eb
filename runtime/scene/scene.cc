// The top level of a scene file: the JSON text, the shader, preprocessor settings, size,
// precisions, constants and inputs; textures, geometry and expectations are parsed by
// scene_texture.cc, scene_geometry.cc and scene_expect.cc.
#include "runtime/scene/scene.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "runtime/scene/json_locator.h"
#include "runtime/scene/scene_reader.h"

namespace ps1x::scene {

using detail::Join;
using detail::Json;
using detail::Reader;
using detail::RegisterIndex;
using detail::TypeName;

std::optional<Input> detail::ParseInput(Reader& r, const Json& j, const std::string& path) {
  Input in;
  if (j.is_array()) {
    auto v = r.Vector(j, path);
    if (!v) return std::nullopt;
    in.top_left = in.top_right = in.bottom_left = *v;
    return in;
  }
  if (!j.is_object()) {
    r.Error(path, kWrongType,
            "expected an array of 1 to 4 numbers or an object with top_left, top_right and "
            "bottom_left, got " +
                TypeName(j));
    return std::nullopt;
  }
  r.CheckKeys(j, path, {"top_left", "top_right", "bottom_left", "comment"});
  bool ok = true;
  auto corner = [&](const char* key, Vec4* out) {
    if (!j.contains(key)) {
      r.Error(path, kMissingKey, std::string("missing key '") + key + "' of the gradient");
      ok = false;
      return;
    }
    auto v = r.Vector(j[key], Join(path, key));
    if (v)
      *out = *v;
    else
      ok = false;
  };
  corner("top_left", &in.top_left);
  corner("top_right", &in.top_right);
  corner("bottom_left", &in.bottom_left);
  if (!ok) return std::nullopt;
  in.gradient = true;
  return in;
}

namespace {

// The JSON DOM of the scene text, or nothing after reporting a syntax error.
std::optional<Json> ParseJson(const SourceFile& file, Diagnostics& diags) {
  // No scene key nests deeper than a few levels; a limit keeps pathological input linear.
  constexpr int kMaxNesting = 32;
  if (std::optional<uint32_t> at = FindNestingBeyond(file.text(), kMaxNesting)) {
    diags.AddError({*at, *at + 1}, kJsonSyntax,
                   "the scene nests arrays and objects more than " + std::to_string(kMaxNesting) +
                       " deep here; no scene key needs more than a few levels");
    return std::nullopt;
  }
  try {
    return Json::parse(file.text(), nullptr, /*allow_exceptions=*/true,
                       /*ignore_comments=*/false);
  } catch (const Json::out_of_range& e) {
    // A number beyond the range of double (e.g. 1e400); the DOM parser gives no position.
    const uint32_t at = JsonErrorOffset(file.text());
    std::string what = e.what();
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    diags.AddError({at, at + 1}, kJsonSyntax,
                   "the scene is not valid JSON: " + what + " (numbers must fit a double)");
    return std::nullopt;
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based (the offending character); the message after "syntax error " is
    // nlohmann's description ("while parsing object - unexpected ...").
    uint32_t at = e.byte > 0 ? uint32_t(e.byte - 1) : 0;
    at = std::min<uint32_t>(at, uint32_t(file.text().size()));
    std::string what = e.what();
    auto pos = what.find("syntax error ");
    if (pos != std::string::npos)
      what = what.substr(pos + 13);
    else if ((pos = what.find("] ")) != std::string::npos)
      what = what.substr(pos + 2);
    diags.AddError({at, at + 1}, kJsonSyntax, "the scene is not valid JSON: " + what);
    return std::nullopt;
  }
}

// "shader" (a path relative to the scene) or "shader_source" (the text).
void ParseShader(Reader& r, const Json& root, const std::filesystem::path& base, Scene& s) {
  bool has_path = root.contains("shader"), has_text = root.contains("shader_source");
  if (has_path == has_text) {
    r.Error("", kShaderChoice,
            has_path ? "give either 'shader' or 'shader_source', not both"
                     : "missing key 'shader' (a shader path relative to the scene: text, a .pso "
                       "token stream or a hex token list) or "
                       "'shader_source' (the shader text)");
  } else if (has_path) {
    auto p = r.String(root["shader"], "shader");
    if (p && p->empty())
      r.Error("shader", kBadValue, "the shader path is empty");
    else if (p) {
      std::filesystem::path sp(*p);
      s.shader_path = (sp.is_absolute() ? sp : base / sp).lexically_normal().string();
    }
  } else {
    auto t = r.String(root["shader_source"], "shader_source");
    if (t) {
      s.shader_source = *t;
      s.has_shader_source = true;
    }
  }
}

// "defines": preprocessor macros.
void ParseDefines(Reader& r, const Json& d, Scene& s) {
  if (!d.is_object()) {
    r.Error("defines", kWrongType,
            "expected an object of macros such as {\"NAME\": \"VALUE\"}, got " + TypeName(d));
    return;
  }
  for (auto it = d.begin(); it != d.end(); ++it) {
    std::string key = Join("defines", it.key());
    bool identifier = !it.key().empty() && !std::isdigit(static_cast<unsigned char>(it.key()[0]));
    for (char c : it.key())
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') identifier = false;
    if (!identifier) {
      r.Error(key, kBadValue, "'" + it.key() + "' is not a macro name");
      continue;
    }
    const Json& v = it.value();
    if (v.is_string())
      s.defines.emplace_back(it.key(), v.get<std::string>());
    else if (v.is_number_integer())
      s.defines.emplace_back(it.key(), std::to_string(v.get<int64_t>()));
    else if (v.is_number())
      s.defines.emplace_back(it.key(), v.dump());
    else if (v.is_boolean() && v.get<bool>())
      s.defines.emplace_back(it.key(), "1");
    else
      r.Error(key, kWrongType,
              "expected the macro's text (a string or a number), got " + TypeName(v));
  }
}

// "include_dirs": folders searched by #include, relative to the scene.
void ParseIncludeDirs(Reader& r, const Json& d, const std::filesystem::path& base, Scene& s) {
  if (!d.is_array()) {
    r.Error("include_dirs", kWrongType, "expected an array of folders, got " + TypeName(d));
    return;
  }
  for (size_t i = 0; i < d.size(); ++i) {
    auto p = r.String(d[i], Join("include_dirs", std::to_string(i)));
    if (!p) continue;
    std::filesystem::path dp(*p);
    s.include_dirs.push_back((dp.is_absolute() ? dp : base / dp).lexically_normal().string());
  }
}

// "size": [width, height] of the framebuffer.
void ParseSize(Reader& r, const Json& root, Scene& s) {
  if (!root.contains("size")) {
    r.Error("", kMissingKey, "missing key 'size' ([width, height] of the framebuffer)");
    return;
  }
  const Json& sz = root["size"];
  if (!sz.is_array() || sz.size() != 2) {
    r.Error("size", kWrongType, "expected [width, height], got " + TypeName(sz));
    return;
  }
  auto w = r.Integer(sz[0], "size.0", 1, detail::kMaxFramebufferEdge);
  auto h = r.Integer(sz[1], "size.1", 1, detail::kMaxFramebufferEdge);
  if (w && h) s.width = int(*w), s.height = int(*h);
}

// "precision" and "precisions": the profiles the scene runs in, each named once.
void ParsePrecisions(Reader& r, const Json& root, Scene& s) {
  for (const char* k : {"precision", "precisions"}) {
    if (!root.contains(k)) continue;
    auto names = r.Names(root[k], k);
    if (!names) continue;
    for (const std::string& n : *names)
      if (std::find(s.precisions.begin(), s.precisions.end(), n) == s.precisions.end())
        s.precisions.push_back(n);
  }
}

// "constants": c0 to c7.
void ParseConstants(Reader& r, const Json& c, Scene& s) {
  for (auto it = c.begin(); it != c.end(); ++it) {
    std::string p = Join("constants", it.key());
    auto idx = RegisterIndex(it.key(), 'c', 8);
    if (!idx) {
      r.Error(p, kBadValue, "expected a constant register name c0 to c7");
      continue;
    }
    auto v = r.Floats(it.value(), p, 4, 4, /*specials=*/true);
    if (v) s.constants[*idx] = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }
}

// "inputs": v0, v1 and t0 to t5.
void ParseInputs(Reader& r, const Json& inputs, Scene& s) {
  for (auto it = inputs.begin(); it != inputs.end(); ++it) {
    std::string p = Join("inputs", it.key());
    auto v = RegisterIndex(it.key(), 'v', 2);
    auto t = RegisterIndex(it.key(), 't', 6);
    if (!v && !t) {
      r.Error(p, kBadValue,
              "expected an input register name v0, v1 (colours) or t0 to t5 (texture "
              "coordinates)");
      continue;
    }
    auto in = detail::ParseInput(r, it.value(), p);
    if (!in) continue;
    (v ? s.colors[*v] : s.texcoords[*t]) = *in;
  }
}

// "textures": stages 0 to 5.
void ParseTextures(Reader& r, const Json& textures, const std::filesystem::path& base, Scene& s) {
  for (auto it = textures.begin(); it != textures.end(); ++it) {
    std::string p = Join("textures", it.key());
    const std::string& k = it.key();
    if (k.size() != 1 || k[0] < '0' || k[0] > '5') {
      r.Error(p, kBadValue, "expected a texture stage number 0 to 5");
      continue;
    }
    auto t = detail::ParseTexture(r, it.value(), p, k[0] - '0', base);
    if (t) s.textures[t->stage] = std::move(*t);
  }
}

// "geometry", and the inputs its outputs supply.
void ParseSceneGeometry(Reader& r, const Json& g, Scene& s) {
  s.geometry = detail::ParseGeometry(r, g, "geometry");
  if (!s.geometry) return;
  for (int reg = 0; reg < 8; ++reg) {
    if (!s.geometry->outputs[size_t(reg)]) continue;
    auto& map = reg < 2 ? s.colors : s.texcoords;
    const int index = reg < 2 ? reg : reg - 2;
    const std::string name = geometry::RegisterName(reg);
    if (map.count(index)) {
      r.Error("inputs." + name, kBadValue,
              "input " + name + " is also a geometry output; give it in one place only");
      continue;
    }
    Input in;
    in.gradient = true;
    in.from_geometry = true;
    map[index] = in;
  }
}

// "expect": the list of expectations.
void ParseExpectations(Reader& r, const Json& ex, Scene& s) {
  if (!ex.is_array()) {
    r.Error("expect", kWrongType, "expected an array of expectations, got " + TypeName(ex));
    return;
  }
  for (size_t i = 0; i < ex.size(); ++i) {
    auto e = detail::ParseExpect(r, ex[i], Join("expect", std::to_string(i)), s.width, s.height);
    if (e) s.expect.push_back(std::move(*e));
  }
}

}  // namespace

Vec4 Input::At(int x, int y, int width, int height) const {
  // float32 throughout, in the documented order (this file is built without contraction).
  float u = (float(x) + 0.5f) / float(width);
  float v = (float(y) + 0.5f) / float(height);
  Vec4 out;
  for (int c = 0; c < 4; ++c) {
    float dx = top_right[c] - top_left[c];
    float dy = bottom_left[c] - top_left[c];
    float a = u * dx;
    float b = v * dy;
    float s = top_left[c] + a;
    out[c] = s + b;
  }
  return out;
}

bool Expect::AppliesTo(const std::string& profile) const {
  return precisions.empty() ||
         std::find(precisions.begin(), precisions.end(), profile) != precisions.end();
}

std::optional<Scene> ParseScene(const SourceFile& file, Diagnostics& diags) {
  std::optional<Json> parsed = ParseJson(file, diags);
  if (!parsed) return std::nullopt;
  const Json& root = *parsed;

  Reader r(file, diags);
  if (!r.NoDuplicateKeys()) return std::nullopt;
  if (!r.Object(root, "")) return std::nullopt;
  r.CheckKeys(root, "",
              {"shader", "shader_source", "size", "precision", "precisions", "constants", "inputs",
               "textures", "clear", "expect", "comment", "geometry", "defines", "include_dirs",
               "alpha_test", "fog"});
  Scene s;
  s.path = file.name();
  std::filesystem::path base = std::filesystem::path(file.name()).parent_path();
  size_t errors_before = diags.error_count();

  ParseShader(r, root, base, s);
  if (root.contains("defines")) ParseDefines(r, root["defines"], s);
  if (root.contains("include_dirs")) ParseIncludeDirs(r, root["include_dirs"], base, s);
  ParseSize(r, root, s);
  ParsePrecisions(r, root, s);
  if (root.contains("constants") && r.Object(root["constants"], "constants"))
    ParseConstants(r, root["constants"], s);
  if (root.contains("inputs") && r.Object(root["inputs"], "inputs"))
    ParseInputs(r, root["inputs"], s);
  if (root.contains("textures") && r.Object(root["textures"], "textures"))
    ParseTextures(r, root["textures"], base, s);
  if (root.contains("geometry")) ParseSceneGeometry(r, root["geometry"], s);
  if (root.contains("alpha_test")) detail::ParseAlphaTest(r, root["alpha_test"], s);
  if (root.contains("fog")) detail::ParseFog(r, root["fog"], s);
  if (root.contains("clear")) {
    auto v = r.Floats(root["clear"], "clear", 4, 4);
    if (v) s.clear = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }
  if (root.contains("expect") && s.width > 0) ParseExpectations(r, root["expect"], s);

  if (diags.error_count() > errors_before) return std::nullopt;
  return s;
}

}  // namespace ps1x::scene
