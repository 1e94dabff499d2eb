#include "runtime/scene/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "runtime/scene/json_locator.h"

namespace ps1x::scene {
namespace {

using Json = nlohmann::json;

// Largest framebuffer and texture sizes a scene may ask for (bad input never allocates
// gigabytes).
constexpr int kMaxFramebufferEdge = 4096;
constexpr int kMaxTextureEdge = 4096;
constexpr size_t kMaxTexels = size_t(1) << 24;

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string TypeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return "a value";
  }
}

// Reads typed values out of the DOM, reporting errors with the key path and location.
class Reader {
 public:
  Reader(const SourceFile& file, Diagnostics& diags)
      : file_(file), diags_(diags), loc_(file.text()) {}

  Span At(const std::string& path) const {
    uint32_t b = loc_.Find(path);
    return {b, b + 1};
  }
  void Error(const std::string& path, uint16_t code, const std::string& message) {
    diags_.AddError(At(path), code, (path.empty() ? "" : path + ": ") + message);
  }
  void Warning(const std::string& path, uint16_t code, const std::string& message) {
    diags_.AddWarning(At(path), code, (path.empty() ? "" : path + ": ") + message);
  }

  // Warns about keys not in `known`.
  void CheckKeys(const Json& obj, const std::string& path,
                 std::initializer_list<std::string_view> known) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      Warning(Join(path, it.key()), kUnknownKey,
              "unknown key '" + it.key() + "' is ignored (known keys: " + list + ")");
    }
  }

  bool Object(const Json& j, const std::string& path) {
    if (j.is_object()) return true;
    Error(path, kWrongType, "expected an object, got " + TypeName(j));
    return false;
  }

  std::optional<double> Number(const Json& j, const std::string& path) {
    if (!j.is_number()) {
      Error(path, kWrongType, "expected a number, got " + TypeName(j));
      return std::nullopt;
    }
    double d = j.get<double>();
    if (!std::isfinite(d)) {
      Error(path, kBadValue, "expected a finite number");
      return std::nullopt;
    }
    return d;
  }

  // A number that is finite as a float32.
  std::optional<float> Float(const Json& j, const std::string& path) {
    auto d = Number(j, path);
    if (!d) return std::nullopt;
    if (std::fabs(*d) > double(std::numeric_limits<float>::max())) {
      Error(path, kBadValue, "number is too large for a 32-bit float");
      return std::nullopt;
    }
    return float(*d);
  }

  std::optional<int64_t> Integer(const Json& j, const std::string& path, int64_t lo, int64_t hi) {
    if (!j.is_number_integer() &&
        !(j.is_number_float() && std::isfinite(j.get<double>()) &&
          j.get<double>() == std::floor(j.get<double>()) && std::fabs(j.get<double>()) < 1e15)) {
      Error(path, kWrongType, "expected an integer, got " + TypeName(j));
      return std::nullopt;
    }
    int64_t v = j.is_number_unsigned()
                    ? int64_t(std::min<uint64_t>(j.get<uint64_t>(), uint64_t(INT64_MAX)))
                : j.is_number_integer() ? j.get<int64_t>()
                                        : int64_t(j.get<double>());
    if (v < lo || v > hi) {
      Error(path, kBadValue,
            "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                ", got " + std::to_string(v));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> String(const Json& j, const std::string& path) {
    if (!j.is_string()) {
      Error(path, kWrongType, "expected a string, got " + TypeName(j));
      return std::nullopt;
    }
    return j.get<std::string>();
  }

  std::optional<bool> Bool(const Json& j, const std::string& path) {
    if (!j.is_boolean()) {
      Error(path, kWrongType, "expected true or false, got " + TypeName(j));
      return std::nullopt;
    }
    return j.get<bool>();
  }

  // One of `names`; returns its index.
  std::optional<size_t> Choice(const Json& j, const std::string& path,
                               std::initializer_list<std::string_view> names) {
    std::string list;
    size_t i = 0;
    for (std::string_view n : names) list += (i++ ? ", " : "") + std::string(n);
    if (!j.is_string()) {
      Error(path, kWrongType, "expected one of " + list + ", got " + TypeName(j));
      return std::nullopt;
    }
    std::string s = j.get<std::string>();
    i = 0;
    for (std::string_view n : names) {
      if (s == n) return i;
      ++i;
    }
    Error(path, kBadValue, "expected one of " + list + ", got '" + s + "'");
    return std::nullopt;
  }

  // A number, or one of the strings "nan", "inf", "-inf" (constants only: JSON has no such
  // numbers, and D3D's clamp gives them a defined value, see semantics.h).
  std::optional<float> FloatOrSpecial(const Json& j, const std::string& path) {
    if (j.is_string()) {
      const std::string s = j.get<std::string>();
      if (s == "nan") return std::numeric_limits<float>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<float>::infinity();
      if (s == "-inf") return -std::numeric_limits<float>::infinity();
      Error(path, kBadValue, "expected a number, \"nan\", \"inf\" or \"-inf\", got '" + s + "'");
      return std::nullopt;
    }
    return Float(j, path);
  }

  // An array of `min_len`..`max_len` numbers (float32); `specials` also takes "nan", "inf"
  // and "-inf".
  std::optional<std::vector<float>> Floats(const Json& j, const std::string& path, size_t min_len,
                                           size_t max_len, bool specials = false) {
    if (!j.is_array() || j.size() < min_len || j.size() > max_len) {
      std::string want = min_len == max_len
                             ? std::to_string(min_len)
                             : std::to_string(min_len) + " to " + std::to_string(max_len);
      Error(path, kWrongType,
            "expected an array of " + want + " numbers, got " +
                (j.is_array() ? "an array of " + std::to_string(j.size()) : TypeName(j)));
      return std::nullopt;
    }
    std::vector<float> out;
    bool ok = true;
    for (size_t i = 0; i < j.size(); ++i) {
      auto f = specials ? FloatOrSpecial(j[i], Join(path, std::to_string(i)))
                        : Float(j[i], Join(path, std::to_string(i)));
      if (f)
        out.push_back(*f);
      else
        ok = false;
    }
    if (!ok) return std::nullopt;
    return out;
  }

  // 1-4 numbers, the missing ones defaulting as D3D expands vertex elements: (x, 0, 0, 1).
  std::optional<Vec4> Vector(const Json& j, const std::string& path, size_t min_len = 1) {
    auto v = Floats(j, path, min_len, 4);
    if (!v) return std::nullopt;
    Vec4 out{0, 0, 0, 1};
    for (size_t i = 0; i < v->size(); ++i) out[i] = (*v)[i];
    return out;
  }

  // A list of profile names, from a string or an array of strings.
  std::optional<std::vector<std::string>> Names(const Json& j, const std::string& path) {
    std::vector<std::string> out;
    if (j.is_string()) {
      out.push_back(j.get<std::string>());
    } else if (j.is_array() && !j.empty()) {
      for (size_t i = 0; i < j.size(); ++i) {
        auto s = String(j[i], Join(path, std::to_string(i)));
        if (!s) return std::nullopt;
        out.push_back(*s);
      }
    } else {
      Error(path, kWrongType,
            "expected a profile name or a non-empty array of names, got " + TypeName(j));
      return std::nullopt;
    }
    for (size_t i = 0; i < out.size(); ++i) {
      if (out[i].empty()) {
        Error(Join(path, std::to_string(i)), kBadValue, "a profile name cannot be empty");
        return std::nullopt;
      }
    }
    return out;
  }

  const SourceFile& file() const { return file_; }

  // JSON lets a later key silently replace an earlier one; a scene names each key once.
  bool NoDuplicateKeys() {
    const std::optional<JsonLocator::Duplicate>& d = loc_.duplicate();
    if (!d) return true;
    diags_.AddError({d->offset, d->offset + 1}, kDuplicateKey,
                    "duplicate key '" + d->path + "'; each key may appear once in an object");
    return false;
  }

 private:
  const SourceFile& file_;
  Diagnostics& diags_;
  JsonLocator loc_;
};

// "c3" -> 3 when the prefix matches and the number is within [0, limit).
std::optional<int> RegisterIndex(const std::string& name, char prefix, int limit) {
  if (name.size() < 2 || name[0] != prefix) return std::nullopt;
  int n = 0;
  for (size_t i = 1; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || (i == 1 && name[i] == '0' && name.size() > 2))
      return std::nullopt;
    n = n * 10 + (name[i] - '0');
    if (n >= limit) return std::nullopt;
  }
  return n;
}

std::optional<Input> ParseInput(Reader& r, const Json& j, const std::string& path) {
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

// One texel's raw codes, interp::ComponentCount(f) of them, each within its range.
bool ParseCodes(Reader& r, const Json& j, const std::string& path, TexelFormat f,
                std::vector<double>* out) {
  int count = interp::ComponentCount(f);
  bool is_float = f == TexelFormat::kRgba32f;
  if (!j.is_array() || int(j.size()) != count) {
    r.Error(path, kWrongType,
            "expected an array of " + std::to_string(count) +
                (is_float ? " numbers" : " integer codes") + " for " +
                std::string(interp::FormatName(f)) + ", got " +
                (j.is_array() ? "an array of " + std::to_string(j.size()) : TypeName(j)));
    return false;
  }
  for (int c = 0; c < count; ++c) {
    std::string cp = Join(path, std::to_string(c));
    if (is_float) {
      auto v = r.Float(j[c], cp);
      if (!v) return false;
      out->push_back(*v);
    } else {
      interp::CodeRange range = interp::ComponentRange(f, c);
      auto v = r.Integer(j[c], cp, int64_t(range.min), int64_t(range.max));
      if (!v) return false;
      out->push_back(double(*v));
    }
  }
  return true;
}

#define PS1X_FORMAT_NAMES \
  { "rgba8", "v8u8", "q8w8v8u8", "x8l8v8u8", "l6v5u5", "v16u16", "r16", "l16", "rgba32f" }

std::optional<AddressMode> ParseAddress(Reader& r, const Json& j, const std::string& path) {
  auto i = r.Choice(j, path, {"wrap", "clamp", "mirror", "border"});
  if (!i) return std::nullopt;
  constexpr AddressMode kModes[] = {AddressMode::kWrap, AddressMode::kClamp, AddressMode::kMirror,
                                    AddressMode::kBorder};
  return kModes[*i];
}

std::optional<Texture> ParseTexture(Reader& r, const Json& j, const std::string& path, int stage,
                                    const std::filesystem::path& base) {
  if (!r.Object(j, path)) return std::nullopt;
  r.CheckKeys(j, path,
              {"type", "image", "size", "format", "texels", "solid", "generate", "exponent", "bits",
               "cell", "colors", "filter", "address", "border_color", "bumpenv", "lscale",
               "loffset", "projected", "comment"});
  Texture t;
  t.stage = stage;
  bool ok = true;
  auto fail = [&] { ok = false; };

  // Source: at most one of image / texels / solid / generate.
  std::vector<std::string> sources;
  for (const char* k : {"image", "texels", "solid", "generate"})
    if (j.contains(k)) sources.push_back(k);
  if (sources.size() > 1) {
    r.Error(Join(path, sources[1]), kBadValue,
            "a texture takes one of image, texels, solid or generate, not both '" + sources[0] +
                "' and '" + sources[1] + "'");
    return std::nullopt;
  }
  std::string source = sources.empty() ? "" : sources[0];

  if (j.contains("type")) {
    auto i = r.Choice(j["type"], Join(path, "type"), {"1d", "2d", "3d", "cube"});
    constexpr TextureType kTypes[] = {TextureType::k1D, TextureType::k2D, TextureType::k3D,
                                      TextureType::kCube};
    if (i)
      t.type = kTypes[*i];
    else
      fail();
  } else if (!source.empty()) {
    r.Error(path, kMissingKey, "missing key 'type' (1d, 2d, 3d or cube)");
    fail();
  }

  if (j.contains("format")) {
    constexpr std::string_view kNames[] = PS1X_FORMAT_NAMES;
    auto i = r.Choice(j["format"], Join(path, "format"), PS1X_FORMAT_NAMES);
    auto f = i ? interp::FormatFromName(kNames[*i]) : std::nullopt;
    if (f)
      t.format = *f;
    else
      fail();
  }

  // "size": 1d N or [N]; 2d [w, h]; 3d [w, h, d]; cube N or [N, N].
  auto parse_size = [&]() -> bool {
    const std::string sp = Join(path, "size");
    if (!j.contains("size")) {
      r.Error(path, kMissingKey, "missing key 'size'");
      return false;
    }
    const Json& s = j["size"];
    std::vector<int64_t> dims;
    if (s.is_number()) {
      auto v = r.Integer(s, sp, 1, kMaxTextureEdge);
      if (!v) return false;
      dims.push_back(*v);
    } else if (s.is_array() && !s.empty() && s.size() <= 3) {
      for (size_t i = 0; i < s.size(); ++i) {
        auto v = r.Integer(s[i], Join(sp, std::to_string(i)), 1, kMaxTextureEdge);
        if (!v) return false;
        dims.push_back(*v);
      }
    } else {
      r.Error(sp, kWrongType,
              "expected an integer or an array of 1 to 3 integers, got " + TypeName(s));
      return false;
    }
    size_t want = t.type == TextureType::k1D ? 1 : t.type == TextureType::k3D ? 3 : 2;
    if (t.type == TextureType::kCube && dims.size() == 1) dims.push_back(dims[0]);
    if (t.type == TextureType::k1D && dims.size() == 2 && dims[1] == 1) dims.pop_back();
    if (dims.size() != want) {
      r.Error(sp, kWrongType,
              "a " + std::string(interp::TypeName(t.type)) + " texture takes " +
                  (want == 1   ? "one size"
                   : want == 2 ? "[width, height]"
                               : "[width, height, depth]"));
      return false;
    }
    if (t.type == TextureType::kCube && dims[0] != dims[1]) {
      r.Error(sp, kBadValue, "cube faces must be square");
      return false;
    }
    t.size = {int(dims[0]), want > 1 ? int(dims[1]) : 1, want > 2 ? int(dims[2]) : 1};
    size_t faces = t.type == TextureType::kCube ? 6 : 1;
    if (t.TexelCount() * faces > kMaxTexels) {
      r.Error(sp, kBadValue, "texture has more than 2^24 texels");
      return false;
    }
    return true;
  };

  if (source == "image") {
    auto s = r.String(j["image"], Join(path, "image"));
    if (s && !s->empty()) {
      t.source = TextureSource::kImage;
      std::filesystem::path p(*s);
      t.image = (p.is_absolute() ? p : base / p).lexically_normal().string();
      if (t.type != TextureType::k2D && t.type != TextureType::k1D) {
        r.Error(Join(path, "image"), kBadValue,
                "image files can only fill 1d and 2d textures; use texels for 3d and cube");
        fail();
      }
    } else {
      if (s) r.Error(Join(path, "image"), kBadValue, "the image path is empty");
      fail();
    }
  } else if (source == "texels") {
    t.source = TextureSource::kTexels;
    if (!j.contains("format")) {
      r.Error(path, kMissingKey, "missing key 'format' for texels");
      fail();
    }
    if (ok && parse_size()) {
      const Json& tx = j["texels"];
      const std::string tp = Join(path, "texels");
      size_t want = t.TexelCount() * (t.type == TextureType::kCube ? 6 : 1);
      if (!tx.is_array()) {
        r.Error(tp, kWrongType, "expected an array of texels, got " + TypeName(tx));
        fail();
      } else if (tx.size() != want) {
        r.Error(tp, kTextureData,
                "expected " + std::to_string(want) + " texels for size " +
                    std::to_string(t.size[0]) + "x" + std::to_string(t.size[1]) +
                    (t.type == TextureType::k3D ? "x" + std::to_string(t.size[2]) : "") +
                    (t.type == TextureType::kCube ? " times 6 faces" : "") + ", got " +
                    std::to_string(tx.size()));
        fail();
      } else {
        t.codes.reserve(want * size_t(interp::ComponentCount(t.format)));
        for (size_t i = 0; i < want && ok; ++i)
          if (!ParseCodes(r, tx[i], Join(tp, std::to_string(i)), t.format, &t.codes)) fail();
      }
    } else {
      fail();
    }
  } else if (source == "solid") {
    t.source = TextureSource::kSolid;
    auto v = r.Vector(j["solid"], Join(path, "solid"), 3);
    if (v)
      t.solid = *v;
    else
      fail();
    if (j.contains("size"))
      r.Warning(Join(path, "size"), kUnknownKey,
                "a solid texture is one texel; 'size' is ignored beside 'solid'");
    t.size = {1, 1, 1};
  } else if (source == "generate") {
    t.source = TextureSource::kGenerate;
    auto g = r.Choice(j["generate"], Join(path, "generate"), {"normalize", "checker", "pow"});
    if (!g) return std::nullopt;
    t.generator = Generator(*g);
    switch (t.generator) {
      case Generator::kNormalize:
        if (t.type != TextureType::kCube) {
          r.Error(Join(path, "type"), kBadValue, "generate 'normalize' makes a cube texture");
          fail();
        }
        if (j.contains("format") && t.format != TexelFormat::kRgba8 &&
            t.format != TexelFormat::kQ8w8v8u8) {
          r.Error(Join(path, "format"), kBadValue,
                  "generate 'normalize' takes format rgba8 or q8w8v8u8");
          fail();
        }
        if (ok && !parse_size()) fail();
        break;
      case Generator::kChecker:
        if (t.type != TextureType::k2D) {
          r.Error(Join(path, "type"), kBadValue, "generate 'checker' makes a 2d texture");
          fail();
        }
        if (ok && !parse_size()) fail();
        t.format = TexelFormat::kRgba8;
        if (j.contains("cell")) {
          const Json& c = j["cell"];
          if (c.is_array() && c.size() == 2) {
            for (int i = 0; i < 2; ++i) {
              auto v =
                  r.Integer(c[i], Join(Join(path, "cell"), std::to_string(i)), 1, kMaxTextureEdge);
              if (v)
                t.cell[i] = int(*v);
              else
                fail();
            }
          } else {
            auto v = r.Integer(c, Join(path, "cell"), 1, kMaxTextureEdge);
            if (v)
              t.cell = {int(*v), int(*v)};
            else
              fail();
          }
        }
        if (j.contains("colors")) {
          const Json& c = j["colors"];
          if (!c.is_array() || c.size() != 2) {
            r.Error(Join(path, "colors"), kWrongType,
                    "expected an array of two rgba8 colours, got " + TypeName(c));
            fail();
          } else {
            for (int i = 0; i < 2; ++i) {
              std::vector<double> codes;
              if (ParseCodes(r, c[i], Join(Join(path, "colors"), std::to_string(i)),
                             TexelFormat::kRgba8, &codes)) {
                for (int k = 0; k < 4; ++k) t.colors[i][k] = int32_t(codes[k]);
              } else {
                fail();
              }
            }
          }
        }
        break;
      case Generator::kPow: {
        if (t.type != TextureType::k1D && t.type != TextureType::k2D) {
          r.Error(Join(path, "type"), kBadValue, "generate 'pow' makes a 1d texture");
          fail();
        }
        if (!j.contains("exponent")) {
          r.Error(path, kMissingKey, "missing key 'exponent' of generate 'pow'");
          fail();
        } else {
          auto e = r.Number(j["exponent"], Join(path, "exponent"));
          if (e && *e >= 0)
            t.exponent = *e;
          else {
            if (e) r.Error(Join(path, "exponent"), kBadValue, "the exponent must not be negative");
            fail();
          }
        }
        t.bits = 8;
        if (j.contains("bits")) {
          auto b = r.Integer(j["bits"], Join(path, "bits"), 8, 16);
          if (b && (*b == 8 || *b == 16))
            t.bits = int(*b);
          else {
            if (b) r.Error(Join(path, "bits"), kBadValue, "expected 8 or 16 bits");
            fail();
          }
        }
        t.format = t.bits == 16 ? TexelFormat::kL16 : TexelFormat::kRgba8;
        if (j.contains("size")) {
          TextureType keep = t.type;
          t.type = TextureType::k1D;  // the table is one row
          if (!parse_size()) fail();
          t.type = keep;
        } else {
          t.size = {256, 1, 1};
        }
        break;
      }
    }
  }

  if (j.contains("filter")) {
    auto i = r.Choice(j["filter"], Join(path, "filter"), {"point", "linear"});
    if (i)
      t.filter = Filter(*i);
    else
      fail();
  }
  if (j.contains("address")) {
    const Json& a = j["address"];
    const std::string ap = Join(path, "address");
    if (a.is_array()) {
      if (a.empty() || a.size() > 3) {
        r.Error(ap, kWrongType, "expected an address mode or an array of 1 to 3 modes (u, v, w)");
        fail();
      } else {
        for (size_t i = 0; i < 3; ++i) {
          auto m = ParseAddress(r, a[std::min(i, a.size() - 1)],
                                Join(ap, std::to_string(std::min(i, a.size() - 1))));
          if (m)
            t.address[i] = *m;
          else {
            fail();
            break;
          }
        }
      }
    } else {
      auto m = ParseAddress(r, a, ap);
      if (m)
        t.address = {*m, *m, *m};
      else
        fail();
    }
  }
  if (j.contains("border_color")) {
    auto v = r.Vector(j["border_color"], Join(path, "border_color"), 4);
    if (v)
      t.border = *v;
    else
      fail();
  }
  if (j.contains("bumpenv")) {
    auto v = r.Floats(j["bumpenv"], Join(path, "bumpenv"), 4, 4);
    if (v)
      t.bumpenv = Vec4{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    else
      fail();
  }
  for (const char* k : {"lscale", "loffset"}) {
    if (!j.contains(k)) continue;
    auto f = r.Float(j[k], Join(path, k));
    if (f)
      (std::string(k) == "lscale" ? t.lscale : t.loffset) = *f;
    else
      fail();
  }
  if (j.contains("projected")) {
    const Json& p = j["projected"];
    const std::string pp = Join(path, "projected");
    if (p.is_boolean()) {
      if (p.get<bool>()) {
        r.Error(pp, kBadValue,
                "projected takes false or the coordinate count 2, 3 or 4 (D3DTTFF_COUNTn) "
                "whose last component divides");
        fail();
      }
    } else {
      auto v = r.Integer(p, pp, 0, 4);
      if (v && (*v == 0 || *v >= 2))
        t.projected = int(*v);
      else {
        if (v) r.Error(pp, kBadValue, "projected takes false, 2, 3 or 4");
        fail();
      }
    }
  }
  if (!ok) return std::nullopt;
  return t;
}

std::optional<geometry::Vec3> ParseVec3(Reader& r, const Json& j, const std::string& path) {
  auto v = r.Floats(j, path, 3, 3);
  if (!v) return std::nullopt;
  return geometry::Vec3{(*v)[0], (*v)[1], (*v)[2]};
}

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

std::optional<Expect> ParseExpect(Reader& r, const Json& j, const std::string& path, int width,
                                  int height) {
  if (!r.Object(j, path)) return std::nullopt;
  r.CheckKeys(j, path,
              {"pixel", "rgba8", "tolerance", "depth", "depth_tolerance", "discarded", "covered",
               "precision", "comment"});
  Expect e;
  bool ok = true;
  if (!j.contains("pixel")) {
    r.Error(path, kMissingKey, "missing key 'pixel' ([x, y], 0-based from the top left)");
    return std::nullopt;
  }
  {
    const Json& p = j["pixel"];
    const std::string pp = Join(path, "pixel");
    if (!p.is_array() || p.size() != 2) {
      r.Error(pp, kWrongType, "expected [x, y], got " + TypeName(p));
      ok = false;
    } else {
      auto x = r.Integer(p[0], Join(pp, "0"), 0, width - 1);
      auto y = r.Integer(p[1], Join(pp, "1"), 0, height - 1);
      if (x && y)
        e.pixel = {int(*x), int(*y)};
      else
        ok = false;
    }
  }
  if (j.contains("rgba8")) {
    const Json& c = j["rgba8"];
    const std::string cp = Join(path, "rgba8");
    if (!c.is_array() || c.size() != 4) {
      r.Error(cp, kWrongType, "expected an array of 4 codes (0 to 255, or null to skip a channel)");
      ok = false;
    } else {
      e.has_rgba8 = true;
      for (int i = 0; i < 4; ++i) {
        if (c[i].is_null()) continue;
        auto v = r.Integer(c[i], Join(cp, std::to_string(i)), 0, 255);
        if (v)
          e.rgba8[i] = int(*v);
        else
          ok = false;
      }
    }
  }
  if (j.contains("tolerance")) {
    auto v = r.Integer(j["tolerance"], Join(path, "tolerance"), 0, 255);
    if (v)
      e.tolerance = int(*v);
    else
      ok = false;
  }
  if (j.contains("depth")) {
    auto v = r.Float(j["depth"], Join(path, "depth"));
    if (v)
      e.depth = *v;
    else
      ok = false;
  }
  if (j.contains("depth_tolerance")) {
    auto v = r.Float(j["depth_tolerance"], Join(path, "depth_tolerance"));
    if (v && *v >= 0)
      e.depth_tolerance = *v;
    else {
      if (v)
        r.Error(Join(path, "depth_tolerance"), kBadValue, "the tolerance must not be negative");
      ok = false;
    }
  }
  if (j.contains("discarded")) {
    auto v = r.Bool(j["discarded"], Join(path, "discarded"));
    if (v)
      e.discarded = *v;
    else
      ok = false;
  }
  if (j.contains("covered")) {
    auto v = r.Bool(j["covered"], Join(path, "covered"));
    if (v)
      e.covered = *v;
    else
      ok = false;
  }
  if (j.contains("precision")) {
    auto v = r.Names(j["precision"], Join(path, "precision"));
    if (v)
      e.precisions = *v;
    else
      ok = false;
  }
  if (j.contains("comment") && j["comment"].is_string())
    e.comment = j["comment"].get<std::string>();
  if (ok && !e.has_rgba8 && !e.depth && !e.discarded && !e.covered) {
    r.Error(path, kMissingKey,
            "an expectation needs at least one of rgba8, depth, discarded or covered");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return e;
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
  // No scene key nests deeper than a few levels; a limit keeps pathological input linear.
  constexpr int kMaxNesting = 32;
  if (std::optional<uint32_t> at = FindNestingBeyond(file.text(), kMaxNesting)) {
    diags.AddError({*at, *at + 1}, kJsonSyntax,
                   "the scene nests arrays and objects more than " + std::to_string(kMaxNesting) +
                       " deep here; no scene key needs more than a few levels");
    return std::nullopt;
  }
  Json root;
  try {
    root = Json::parse(file.text(), nullptr, /*allow_exceptions=*/true,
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

  Reader r(file, diags);
  if (!r.NoDuplicateKeys()) return std::nullopt;
  if (!r.Object(root, "")) return std::nullopt;
  r.CheckKeys(root, "",
              {"shader", "shader_source", "size", "precision", "precisions", "constants", "inputs",
               "textures", "clear", "expect", "comment", "geometry", "defines", "include_dirs"});
  Scene s;
  s.path = file.name();
  std::filesystem::path base = std::filesystem::path(file.name()).parent_path();
  size_t errors_before = diags.error_count();

  // Shader.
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

  // Preprocessor macros and include folders.
  if (root.contains("defines")) {
    const Json& d = root["defines"];
    if (!d.is_object()) {
      r.Error("defines", kWrongType,
              "expected an object of macros such as {\"NAME\": \"VALUE\"}, got " + TypeName(d));
    } else {
      for (auto it = d.begin(); it != d.end(); ++it) {
        std::string key = Join("defines", it.key());
        bool identifier =
            !it.key().empty() && !std::isdigit(static_cast<unsigned char>(it.key()[0]));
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
  }
  if (root.contains("include_dirs")) {
    const Json& d = root["include_dirs"];
    if (!d.is_array()) {
      r.Error("include_dirs", kWrongType, "expected an array of folders, got " + TypeName(d));
    } else {
      for (size_t i = 0; i < d.size(); ++i) {
        auto p = r.String(d[i], Join("include_dirs", std::to_string(i)));
        if (!p) continue;
        std::filesystem::path dp(*p);
        s.include_dirs.push_back((dp.is_absolute() ? dp : base / dp).lexically_normal().string());
      }
    }
  }

  // Size.
  if (!root.contains("size")) {
    r.Error("", kMissingKey, "missing key 'size' ([width, height] of the framebuffer)");
  } else {
    const Json& sz = root["size"];
    if (!sz.is_array() || sz.size() != 2) {
      r.Error("size", kWrongType, "expected [width, height], got " + TypeName(sz));
    } else {
      auto w = r.Integer(sz[0], "size.0", 1, kMaxFramebufferEdge);
      auto h = r.Integer(sz[1], "size.1", 1, kMaxFramebufferEdge);
      if (w && h) s.width = int(*w), s.height = int(*h);
    }
  }

  // Precisions.
  for (const char* k : {"precision", "precisions"}) {
    if (!root.contains(k)) continue;
    auto names = r.Names(root[k], k);
    if (!names) continue;
    for (const std::string& n : *names)
      if (std::find(s.precisions.begin(), s.precisions.end(), n) == s.precisions.end())
        s.precisions.push_back(n);
  }

  // Constants.
  if (root.contains("constants") && r.Object(root["constants"], "constants")) {
    for (auto it = root["constants"].begin(); it != root["constants"].end(); ++it) {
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

  // Inputs.
  if (root.contains("inputs") && r.Object(root["inputs"], "inputs")) {
    for (auto it = root["inputs"].begin(); it != root["inputs"].end(); ++it) {
      std::string p = Join("inputs", it.key());
      auto v = RegisterIndex(it.key(), 'v', 2);
      auto t = RegisterIndex(it.key(), 't', 6);
      if (!v && !t) {
        r.Error(p, kBadValue,
                "expected an input register name v0, v1 (colours) or t0 to t5 (texture "
                "coordinates)");
        continue;
      }
      auto in = ParseInput(r, it.value(), p);
      if (!in) continue;
      (v ? s.colors[*v] : s.texcoords[*t]) = *in;
    }
  }

  // Textures.
  if (root.contains("textures") && r.Object(root["textures"], "textures")) {
    for (auto it = root["textures"].begin(); it != root["textures"].end(); ++it) {
      std::string p = Join("textures", it.key());
      const std::string& k = it.key();
      if (k.size() != 1 || k[0] < '0' || k[0] > '5') {
        r.Error(p, kBadValue, "expected a texture stage number 0 to 5");
        continue;
      }
      auto t = ParseTexture(r, it.value(), p, k[0] - '0', base);
      if (t) s.textures[t->stage] = std::move(*t);
    }
  }

  if (root.contains("geometry")) {
    s.geometry = ParseGeometry(r, root["geometry"], "geometry");
    if (s.geometry) {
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
  }

  if (root.contains("clear")) {
    auto v = r.Floats(root["clear"], "clear", 4, 4);
    if (v) s.clear = {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
  }

  if (root.contains("expect") && s.width > 0) {
    const Json& ex = root["expect"];
    if (!ex.is_array()) {
      r.Error("expect", kWrongType, "expected an array of expectations, got " + TypeName(ex));
    } else {
      for (size_t i = 0; i < ex.size(); ++i) {
        auto e = ParseExpect(r, ex[i], Join("expect", std::to_string(i)), s.width, s.height);
        if (e) s.expect.push_back(std::move(*e));
      }
    }
  }

  if (diags.error_count() > errors_before) return std::nullopt;
  return s;
}

}  // namespace ps1x::scene
