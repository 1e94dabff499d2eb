// textures.N of a scene file: the texture's type, format and size, its source (an image
// file, texels, a solid colour or a generator) and its sampler state.
#include <algorithm>
#include <string>
#include <vector>

#include "runtime/scene/scene_reader.h"

namespace ps1x::scene::detail {
namespace {

#define PS1X_FORMAT_NAMES \
  { "rgba8", "v8u8", "q8w8v8u8", "x8l8v8u8", "l6v5u5", "v16u16", "r16", "l16", "rgba32f" }

// One texel's raw codes, tex::ComponentCount(f) of them, each within its range.
bool ParseCodes(Reader& r, const Json& j, const std::string& path, TexelFormat f,
                std::vector<double>* out) {
  int count = tex::ComponentCount(f);
  bool is_float = f == TexelFormat::kRgba32f;
  if (!j.is_array() || int(j.size()) != count) {
    r.Error(path, kWrongType,
            "expected an array of " + std::to_string(count) +
                (is_float ? " numbers" : " integer codes") + " for " +
                std::string(tex::FormatName(f)) + ", got " +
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
      tex::CodeRange range = tex::ComponentRange(f, c);
      auto v = r.Integer(j[c], cp, int64_t(range.min), int64_t(range.max));
      if (!v) return false;
      out->push_back(double(*v));
    }
  }
  return true;
}

std::optional<AddressMode> ParseAddress(Reader& r, const Json& j, const std::string& path) {
  auto i = r.Choice(j, path, {"wrap", "clamp", "mirror", "border"});
  if (!i) return std::nullopt;
  constexpr AddressMode kModes[] = {AddressMode::kWrap, AddressMode::kClamp, AddressMode::kMirror,
                                    AddressMode::kBorder};
  return kModes[*i];
}

// Parses one texture object into t_; each step reports its errors and clears ok_ on failure,
// so that every independent mistake in the object is reported in one run.
class TextureParser {
 public:
  TextureParser(Reader& r, const Json& j, const std::string& path, int stage,
                const std::filesystem::path& base)
      : r_(r), j_(j), path_(path), base_(base) {
    t_.stage = stage;
  }

  std::optional<Texture> Parse() {
    if (!r_.Object(j_, path_)) return std::nullopt;
    r_.CheckKeys(j_, path_,
                 {"type", "image", "size", "format", "texels", "solid", "generate", "exponent",
                  "bits", "cell", "colors", "filter", "address", "border_color", "bumpenv",
                  "lscale", "loffset", "projected", "comment"});
    std::optional<std::string> source = Source();
    if (!source) return std::nullopt;
    ParseType(!source->empty());
    ParseFormat();
    if (*source == "image") {
      ParseImage();
    } else if (*source == "texels") {
      ParseTexels();
    } else if (*source == "solid") {
      ParseSolid();
    } else if (*source == "generate") {
      if (!ParseGenerate()) return std::nullopt;
    }
    ParseFilter();
    ParseAddressModes();
    ParseBorderAndBump();
    ParseProjected();
    if (!ok_) return std::nullopt;
    return t_;
  }

 private:
  std::string Key(const std::string& key) const { return Join(path_, key); }
  void Fail() { ok_ = false; }

  // At most one of image / texels / solid / generate; "" for none.
  std::optional<std::string> Source() {
    std::vector<std::string> sources;
    for (const char* k : {"image", "texels", "solid", "generate"})
      if (j_.contains(k)) sources.push_back(k);
    if (sources.size() > 1) {
      r_.Error(Key(sources[1]), kBadValue,
               "a texture takes one of image, texels, solid or generate, not both '" + sources[0] +
                   "' and '" + sources[1] + "'");
      return std::nullopt;
    }
    return sources.empty() ? "" : sources[0];
  }

  void ParseType(bool has_source) {
    if (j_.contains("type")) {
      auto i = r_.Choice(j_["type"], Key("type"), {"1d", "2d", "3d", "cube"});
      constexpr TextureType kTypes[] = {TextureType::k1d, TextureType::k2d, TextureType::k3d,
                                        TextureType::kCube};
      if (i)
        t_.type = kTypes[*i];
      else
        Fail();
    } else if (has_source) {
      r_.Error(path_, kMissingKey, "missing key 'type' (1d, 2d, 3d or cube)");
      Fail();
    }
  }

  void ParseFormat() {
    if (!j_.contains("format")) return;
    constexpr std::string_view kNames[] = PS1X_FORMAT_NAMES;
    auto i = r_.Choice(j_["format"], Key("format"), PS1X_FORMAT_NAMES);
    auto f = i ? tex::FormatFromName(kNames[*i]) : std::nullopt;
    if (f)
      t_.format = *f;
    else
      Fail();
  }

  // "size": 1d N or [N]; 2d [w, h]; 3d [w, h, d]; cube N or [N, N].
  bool ParseSize() {
    const std::string sp = Key("size");
    if (!j_.contains("size")) {
      r_.Error(path_, kMissingKey, "missing key 'size'");
      return false;
    }
    const Json& s = j_["size"];
    std::vector<int64_t> dims;
    if (s.is_number()) {
      auto v = r_.Integer(s, sp, 1, kMaxTextureEdge);
      if (!v) return false;
      dims.push_back(*v);
    } else if (s.is_array() && !s.empty() && s.size() <= 3) {
      for (size_t i = 0; i < s.size(); ++i) {
        auto v = r_.Integer(s[i], Join(sp, std::to_string(i)), 1, kMaxTextureEdge);
        if (!v) return false;
        dims.push_back(*v);
      }
    } else {
      r_.Error(sp, kWrongType,
               "expected an integer or an array of 1 to 3 integers, got " + TypeName(s));
      return false;
    }
    return SetSize(dims, sp);
  }

  // Checks the dimensions against the type and the texel limit.
  bool SetSize(std::vector<int64_t>& dims, const std::string& sp) {
    size_t want = t_.type == TextureType::k1d ? 1 : t_.type == TextureType::k3d ? 3 : 2;
    if (t_.type == TextureType::kCube && dims.size() == 1) dims.push_back(dims[0]);
    if (t_.type == TextureType::k1d && dims.size() == 2 && dims[1] == 1) dims.pop_back();
    if (dims.size() != want) {
      r_.Error(sp, kWrongType,
               "a " + std::string(TextureTypeName(t_.type)) + " texture takes " +
                   (want == 1   ? "one size"
                    : want == 2 ? "[width, height]"
                                : "[width, height, depth]"));
      return false;
    }
    if (t_.type == TextureType::kCube && dims[0] != dims[1]) {
      r_.Error(sp, kBadValue, "cube faces must be square");
      return false;
    }
    t_.size = {int(dims[0]), want > 1 ? int(dims[1]) : 1, want > 2 ? int(dims[2]) : 1};
    size_t faces = t_.type == TextureType::kCube ? 6 : 1;
    if (t_.TexelCount() * faces > kMaxTexels) {
      r_.Error(sp, kBadValue, "texture has more than 2^24 texels");
      return false;
    }
    return true;
  }

  void ParseImage() {
    auto s = r_.String(j_["image"], Key("image"));
    if (!s || s->empty()) {
      if (s) r_.Error(Key("image"), kBadValue, "the image path is empty");
      Fail();
      return;
    }
    t_.source = TextureSource::kImage;
    std::filesystem::path p(*s);
    t_.image = (p.is_absolute() ? p : base_ / p).lexically_normal().string();
    if (t_.type != TextureType::k2d && t_.type != TextureType::k1d) {
      r_.Error(Key("image"), kBadValue,
               "image files can only fill 1d and 2d textures; use texels for 3d and cube");
      Fail();
    }
  }

  void ParseTexels() {
    t_.source = TextureSource::kTexels;
    if (!j_.contains("format")) {
      r_.Error(path_, kMissingKey, "missing key 'format' for texels");
      Fail();
    }
    if (!ok_ || !ParseSize()) {
      Fail();
      return;
    }
    const Json& tx = j_["texels"];
    const std::string tp = Key("texels");
    size_t want = t_.TexelCount() * (t_.type == TextureType::kCube ? 6 : 1);
    if (!tx.is_array()) {
      r_.Error(tp, kWrongType, "expected an array of texels, got " + TypeName(tx));
      Fail();
    } else if (tx.size() != want) {
      r_.Error(tp, kTextureData,
               "expected " + std::to_string(want) + " texels for size " +
                   std::to_string(t_.size[0]) + "x" + std::to_string(t_.size[1]) +
                   (t_.type == TextureType::k3d ? "x" + std::to_string(t_.size[2]) : "") +
                   (t_.type == TextureType::kCube ? " times 6 faces" : "") + ", got " +
                   std::to_string(tx.size()));
      Fail();
    } else {
      t_.codes.reserve(want * size_t(tex::ComponentCount(t_.format)));
      for (size_t i = 0; i < want && ok_; ++i)
        if (!ParseCodes(r_, tx[i], Join(tp, std::to_string(i)), t_.format, &t_.codes)) Fail();
    }
  }

  void ParseSolid() {
    t_.source = TextureSource::kSolid;
    auto v = r_.Vector(j_["solid"], Key("solid"), 3);
    if (v)
      t_.solid = *v;
    else
      Fail();
    if (j_.contains("size"))
      r_.Warning(Key("size"), kUnknownKey,
                 "a solid texture is one texel; 'size' is ignored beside 'solid'");
    t_.size = {1, 1, 1};
  }

  // False when the generator's name is not known (nothing else is checked then).
  bool ParseGenerate() {
    t_.source = TextureSource::kGenerate;
    auto g = r_.Choice(j_["generate"], Key("generate"), {"normalize", "checker", "pow"});
    if (!g) return false;
    t_.generator = Generator(*g);
    switch (t_.generator) {
      case Generator::kNormalize:
        ParseNormalize();
        break;
      case Generator::kChecker:
        ParseChecker();
        break;
      case Generator::kPow:
        ParsePow();
        break;
    }
    return true;
  }

  void ParseNormalize() {
    if (t_.type != TextureType::kCube) {
      r_.Error(Key("type"), kBadValue, "generate 'normalize' makes a cube texture");
      Fail();
    }
    if (j_.contains("format") && t_.format != TexelFormat::kRgba8 &&
        t_.format != TexelFormat::kQ8w8v8u8) {
      r_.Error(Key("format"), kBadValue, "generate 'normalize' takes format rgba8 or q8w8v8u8");
      Fail();
    }
    if (ok_ && !ParseSize()) Fail();
  }

  void ParseChecker() {
    if (t_.type != TextureType::k2d) {
      r_.Error(Key("type"), kBadValue, "generate 'checker' makes a 2d texture");
      Fail();
    }
    if (ok_ && !ParseSize()) Fail();
    t_.format = TexelFormat::kRgba8;
    if (j_.contains("cell")) ParseCheckerCell(j_["cell"]);
    if (j_.contains("colors")) ParseCheckerColors(j_["colors"]);
  }

  // "cell": N or [w, h] texels per square.
  void ParseCheckerCell(const Json& c) {
    if (c.is_array() && c.size() == 2) {
      for (int i = 0; i < 2; ++i) {
        auto v = r_.Integer(c[i], Join(Key("cell"), std::to_string(i)), 1, kMaxTextureEdge);
        if (v)
          t_.cell[i] = int(*v);
        else
          Fail();
      }
    } else {
      auto v = r_.Integer(c, Key("cell"), 1, kMaxTextureEdge);
      if (v)
        t_.cell = {int(*v), int(*v)};
      else
        Fail();
    }
  }

  // "colors": two rgba8 colours.
  void ParseCheckerColors(const Json& c) {
    if (!c.is_array() || c.size() != 2) {
      r_.Error(Key("colors"), kWrongType,
               "expected an array of two rgba8 colours, got " + TypeName(c));
      Fail();
      return;
    }
    for (int i = 0; i < 2; ++i) {
      std::vector<double> codes;
      if (ParseCodes(r_, c[i], Join(Key("colors"), std::to_string(i)), TexelFormat::kRgba8,
                     &codes)) {
        for (int k = 0; k < 4; ++k) t_.colors[i][k] = int32_t(codes[k]);
      } else {
        Fail();
      }
    }
  }

  void ParsePow() {
    if (t_.type != TextureType::k1d && t_.type != TextureType::k2d) {
      r_.Error(Key("type"), kBadValue, "generate 'pow' makes a 1d texture");
      Fail();
    }
    if (!j_.contains("exponent")) {
      r_.Error(path_, kMissingKey, "missing key 'exponent' of generate 'pow'");
      Fail();
    } else {
      auto e = r_.Number(j_["exponent"], Key("exponent"));
      if (e && *e >= 0)
        t_.exponent = *e;
      else {
        if (e) r_.Error(Key("exponent"), kBadValue, "the exponent must not be negative");
        Fail();
      }
    }
    t_.bits = 8;
    if (j_.contains("bits")) {
      auto b = r_.Integer(j_["bits"], Key("bits"), 8, 16);
      if (b && (*b == 8 || *b == 16))
        t_.bits = int(*b);
      else {
        if (b) r_.Error(Key("bits"), kBadValue, "expected 8 or 16 bits");
        Fail();
      }
    }
    t_.format = t_.bits == 16 ? TexelFormat::kL16 : TexelFormat::kRgba8;
    if (j_.contains("size")) {
      TextureType keep = t_.type;
      t_.type = TextureType::k1d;  // the table is one row
      if (!ParseSize()) Fail();
      t_.type = keep;
    } else {
      t_.size = {256, 1, 1};
    }
  }

  void ParseFilter() {
    if (!j_.contains("filter")) return;
    auto i = r_.Choice(j_["filter"], Key("filter"), {"point", "linear"});
    if (i)
      t_.filter = Filter(*i);
    else
      Fail();
  }

  // "address": one mode for u, v and w, or 1 to 3 modes (the last repeats).
  void ParseAddressModes() {
    if (!j_.contains("address")) return;
    const Json& a = j_["address"];
    const std::string ap = Key("address");
    if (!a.is_array()) {
      auto m = ParseAddress(r_, a, ap);
      if (m)
        t_.address = {*m, *m, *m};
      else
        Fail();
      return;
    }
    if (a.empty() || a.size() > 3) {
      r_.Error(ap, kWrongType, "expected an address mode or an array of 1 to 3 modes (u, v, w)");
      Fail();
      return;
    }
    for (size_t i = 0; i < 3; ++i) {
      auto m = ParseAddress(r_, a[std::min(i, a.size() - 1)],
                            Join(ap, std::to_string(std::min(i, a.size() - 1))));
      if (!m) {
        Fail();
        break;
      }
      t_.address[i] = *m;
    }
  }

  // "border_color", "bumpenv", "lscale" and "loffset".
  void ParseBorderAndBump() {
    if (j_.contains("border_color")) {
      auto v = r_.Vector(j_["border_color"], Key("border_color"), 4);
      if (v)
        t_.border = *v;
      else
        Fail();
    }
    if (j_.contains("bumpenv")) {
      auto v = r_.Floats(j_["bumpenv"], Key("bumpenv"), 4, 4);
      if (v)
        t_.bumpenv = Vec4{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
      else
        Fail();
    }
    for (const char* k : {"lscale", "loffset"}) {
      if (!j_.contains(k)) continue;
      auto f = r_.Float(j_[k], Key(k));
      if (f)
        (std::string(k) == "lscale" ? t_.lscale : t_.loffset) = *f;
      else
        Fail();
    }
  }

  void ParseProjected() {
    if (!j_.contains("projected")) return;
    const Json& p = j_["projected"];
    const std::string pp = Key("projected");
    if (p.is_boolean()) {
      if (p.get<bool>()) {
        r_.Error(pp, kBadValue,
                 "projected takes false or the coordinate count 2, 3 or 4 (D3DTTFF_COUNTn) "
                 "whose last component divides");
        Fail();
      }
      return;
    }
    auto v = r_.Integer(p, pp, 0, 4);
    if (v && (*v == 0 || *v >= 2))
      t_.projected = int(*v);
    else {
      if (v) r_.Error(pp, kBadValue, "projected takes false, 2, 3 or 4");
      Fail();
    }
  }

  Reader& r_;
  const Json& j_;
  const std::string& path_;
  const std::filesystem::path& base_;
  Texture t_;
  bool ok_ = true;
};

}  // namespace

std::optional<Texture> ParseTexture(Reader& r, const Json& j, const std::string& path, int stage,
                                    const std::filesystem::path& base) {
  return TextureParser(r, j, path, stage, base).Parse();
}

}  // namespace ps1x::scene::detail
