// The pieces of the scene parser (scene.cc) shared by the files that parse one part of a
// scene each: the typed JSON reader that reports errors with the key path and location, and
// the parsers of the scene's textures (scene_texture.cc), geometry (scene_geometry.cc),
// expectations (scene_expect.cc) and inputs (scene.cc). Internal to ps1x_scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/source.h"
#include "runtime/geometry/mesh.h"
#include "runtime/scene/json_locator.h"
#include "runtime/scene/scene.h"

namespace ps1x::scene::detail {

using Json = nlohmann::json;

// Largest framebuffer and texture sizes a scene may ask for (bad input never allocates
// gigabytes).
constexpr int kMaxFramebufferEdge = 4096;
constexpr int kMaxTextureEdge = 4096;
constexpr size_t kMaxTexels = size_t(1) << 24;

/// "a.b" from the key path "a" and the key "b".
std::string Join(const std::string& path, const std::string& key);

/// "a number", "an array", ...: the JSON type of `j` for a message.
std::string TypeName(const Json& j);

/// "c3" -> 3 when the prefix matches and the number is within [0, limit).
std::optional<int> RegisterIndex(const std::string& name, char prefix, int limit);

/// Reads typed values out of the DOM, reporting errors with the key path and location.
class Reader {
 public:
  Reader(const SourceFile& file, Diagnostics& diags)
      : file_(file), diags_(diags), loc_(file.text()) {}

  Span At(const std::string& path) const {
    uint32_t b = loc_.Find(path);
    return {b, b + 1};
  }
  void Error(const std::string& path, uint16_t code, const std::string& message);
  void Warning(const std::string& path, uint16_t code, const std::string& message);

  /// Warns about keys not in `known`.
  void CheckKeys(const Json& obj, const std::string& path,
                 std::initializer_list<std::string_view> known);

  bool Object(const Json& j, const std::string& path);
  std::optional<double> Number(const Json& j, const std::string& path);
  /// A number that is finite as a float32.
  std::optional<float> Float(const Json& j, const std::string& path);
  std::optional<int64_t> Integer(const Json& j, const std::string& path, int64_t lo, int64_t hi);
  std::optional<std::string> String(const Json& j, const std::string& path);
  std::optional<bool> Bool(const Json& j, const std::string& path);

  /// One of `names`; returns its index.
  std::optional<size_t> Choice(const Json& j, const std::string& path,
                               std::initializer_list<std::string_view> names);

  /// A number, or one of the strings "nan", "inf", "-inf" (constants only: JSON has no such
  /// numbers, and D3D's clamp gives them a defined value, see semantics.h).
  std::optional<float> FloatOrSpecial(const Json& j, const std::string& path);

  /// An array of `min_len`..`max_len` numbers (float32); `specials` also takes "nan", "inf"
  /// and "-inf".
  std::optional<std::vector<float>> Floats(const Json& j, const std::string& path, size_t min_len,
                                           size_t max_len, bool specials = false);

  /// 1-4 numbers, the missing ones defaulting as D3D expands vertex elements: (x, 0, 0, 1).
  std::optional<Vec4> Vector(const Json& j, const std::string& path, size_t min_len = 1);

  /// A list of profile names, from a string or an array of strings.
  std::optional<std::vector<std::string>> Names(const Json& j, const std::string& path);

  const SourceFile& file() const { return file_; }

  /// JSON lets a later key silently replace an earlier one; a scene names each key once.
  bool NoDuplicateKeys();

 private:
  const SourceFile& file_;
  Diagnostics& diags_;
  JsonLocator loc_;
};

/// textures.N (scene_texture.cc); relative image paths resolve against `base`.
std::optional<Texture> ParseTexture(Reader& r, const Json& j, const std::string& path, int stage,
                                    const std::filesystem::path& base);

/// "geometry" (scene_geometry.cc).
std::optional<geometry::GeometrySpec> ParseGeometry(Reader& r, const Json& j,
                                                    const std::string& path);

/// An input: 1-4 numbers or a gradient object (scene.cc).
std::optional<Input> ParseInput(Reader& r, const Json& j, const std::string& path);

/// "alpha_test" and "fog" (scene_post.cc); "fog" after "geometry".
void ParseAlphaTest(Reader& r, const Json& j, Scene& s);
void ParseFog(Reader& r, const Json& j, Scene& s);

/// expect[i] (scene_expect.cc), with the pixel inside a width x height framebuffer.
std::optional<Expect> ParseExpect(Reader& r, const Json& j, const std::string& path, int width,
                                  int height);

}  // namespace ps1x::scene::detail
