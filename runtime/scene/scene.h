// Scene files (architecture.md, "Scene files", schema version 1): everything one full-screen
// draw of a ps.1.x shader needs, parsed from JSON into plain data.
//
// ParseScene only reads the JSON text (no files are opened); LoadScene (scene_loader.h) also
// reads the shader and the images, compiles the shader, checks the scene against what the
// shader reads and builds the textures.
//
// Extensions of schema v1 (all optional, so v1 files keep their meaning):
//   "comment"      any value, on the scene, an input, a texture or an expect entry; ignored.
//   "precisions"   list of profiles the scene must pass in (each run by `ps1x run` when no
//                  --precision is given); "precision" names one.
//   expect[i]."precision"  a profile name or a list: the entry applies only in those runs.
//   textures.N."generate"  "normalize", "checker", "pow" (see TextureSource below).
//   "geometry"     a mesh instead of the full-screen quad (runtime/geometry/mesh.h): a
//                  sphere or a plane with per-vertex outputs for v#/t# (see the README).
//   expect[i]."covered"    whether the pixel must be covered by the mesh.
//   "constants"    a component may be the string "nan", "inf" or "-inf" (D3D's clamp to
//                  [-1, 1] loads them as -1, 1 and -1; semantics.h).
//   "alpha_test", "fog"    the steps after the shader (scene_post.cc, docs/scenes.md).
//   textures.N."format"    every format of tex::TexelFormat: besides the v1 names also
//                          "r16", "l16" (16-bit lookup tables) and "rgba32f" (float texels).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "backend/post_shader.h"
#include "frontend/diagnostics.h"
#include "frontend/source.h"
#include "runtime/geometry/mesh.h"
#include "runtime/texture/texture.h"

namespace ps1x::scene {

using Vec4 = std::array<float, 4>;

/// Scene diagnostic codes (the E4xxx / W4xxx range of the runtime).
enum Code : uint16_t {
  kJsonSyntax = 4001,       ///< the file is not JSON
  kMissingKey = 4002,       ///< a required key is absent
  kWrongType = 4003,        ///< a value has the wrong JSON type or length
  kBadValue = 4004,         ///< a value is out of range or not one of the allowed names
  kUnknownKey = 4005,       ///< warning: a key the schema does not know
  kShaderChoice = 4006,     ///< neither or both of shader / shader_source
  kDuplicateKey = 4007,     ///< an object names the same key twice
  kMissingResource = 4010,  ///< the shader reads something the scene does not supply
  kUnusedResource = 4011,   ///< warning: the scene supplies something the shader never reads
  kFileError = 4020,        ///< a shader or image file cannot be read
  kTextureData = 4021,      ///< texels, image or generator do not fit the texture
};

/// An interpolated input: a constant when the three corners are equal.
struct Input {
  Vec4 top_left{};
  Vec4 top_right{};
  Vec4 bottom_left{};
  bool gradient = false;  ///< given as {top_left, top_right, bottom_left}
  /// Supplied per vertex by the scene's "geometry" outputs (the corners are unused).
  bool from_geometry = false;

  /// Value at the centre of pixel (x, y) of a width x height target: u = (x + 0.5) / W,
  /// v = (y + 0.5) / H, value = (TL + u * (TR - TL)) + v * (BL - TL), every operation a
  /// float32 operation in exactly this order (no fused multiply-add).
  Vec4 At(int x, int y, int width, int height) const;
};

using tex::AddressMode;
using tex::Filter;
using tex::TexelFormat;

/// Where a texture's texels come from.
enum class TextureSource : uint8_t {
  kNone,      ///< stage state only (bumpenv for `bem`, which samples nothing)
  kImage,     ///< "image": a file read through OpenImageIO
  kTexels,    ///< "size" + "format" + "texels"
  kSolid,     ///< "solid": one colour (a 1x1 texture; 1x1x1 for 3d, 1x1 faces for cube)
  kGenerate,  ///< "generate": a procedural texture
};

enum class Generator : uint8_t {
  /// {"generate": "normalize", "size": N, "format": "rgba8" | "q8w8v8u8"} (cube only):
  /// each texel of each face holds the unit vector through its centre, encoded as rgba8
  /// codes round(255 * (n * 0.5 + 0.5)) with alpha 255 (read back with _bx2), or as signed
  /// q8w8v8u8 codes round(127 * n) with Q = 127.
  kNormalize,
  /// {"generate": "checker", "size": [w, h], "cell": c or [cx, cy], "colors": [A, B]}
  /// (2d): texel (x, y) takes colour A when floor(x / cx) + floor(y / cy) is even, else B;
  /// colours are rgba8 codes, default A = [0, 0, 0, 255], B = [255, 255, 255, 255].
  kChecker,
  /// {"generate": "pow", "exponent": n, "size": S, "bits": 8 | 16} (1d, or 2d of S x 1):
  /// texel i holds y = ((i + 0.5) / S)^n (computed in double) in R, G and B with alpha 1:
  /// the rgba8 codes [k, k, k, 255] with k = round(y * 255) for 8 bits, the l16 code
  /// round(y * 65535) for 16 bits.
  kPow,
};

struct Texture {
  int stage = 0;
  TextureType type = TextureType::k2d;
  TextureSource source = TextureSource::kNone;
  std::string image;                 ///< kImage: path resolved against the scene file's folder
  std::array<int, 3> size{1, 1, 1};  ///< width, height, depth (cube: face edge in width/height)
  TexelFormat format = TexelFormat::kRgba8;
  /// kTexels: raw codes, tex::ComponentCount(format) per texel, in file order.
  std::vector<double> codes;
  Vec4 solid{};                                 ///< kSolid
  Generator generator = Generator::kNormalize;  ///< kGenerate
  double exponent = 1.0;                        ///< kPow
  int bits = 8;                                 ///< kPow
  std::array<int, 2> cell{1, 1};                ///< kChecker
  std::array<std::array<int32_t, 4>, 2> colors{{{0, 0, 0, 255}, {255, 255, 255, 255}}};

  Filter filter = Filter::kPoint;
  std::array<AddressMode, 3> address{AddressMode::kWrap, AddressMode::kWrap,
                                     AddressMode::kWrap};  ///< u, v, w
  Vec4 border{};  ///< "border_color", for AddressMode::kBorder

  std::optional<Vec4> bumpenv;  ///< [M00, M01, M10, M11]
  std::optional<float> lscale;
  std::optional<float> loffset;
  int projected = 0;  ///< 0 = false, else the D3DTTFF_PROJECTED coordinate count 2, 3 or 4

  /// Texel count of one face (cube) or of the whole texture.
  size_t TexelCount() const { return size_t(size[0]) * size_t(size[1]) * size_t(size[2]); }
};

/// One probe: the pixel and what it must hold.
struct Expect {
  std::array<int, 2> pixel{};
  std::array<std::optional<int>, 4> rgba8{};  ///< null channels are not checked
  bool has_rgba8 = false;
  int tolerance = 0;  ///< per channel, in 8-bit units
  std::optional<float> depth;
  float depth_tolerance = 0.0f;
  std::optional<bool> discarded;
  /// Whether the mesh must cover the pixel ("covered"); unset: a probe on a pixel the mesh does
  /// not cover fails.
  std::optional<bool> covered;
  std::vector<std::string> precisions;  ///< empty: every run
  std::string comment;

  /// Whether the entry applies in a run with profile `profile` (a Describe() name).
  bool AppliesTo(const std::string& profile) const;
};

struct Scene {
  std::string path;  ///< the scene file as given (for messages)
  /// Exactly one is set: the shader file (resolved against the scene file's folder) or the
  /// inline text.
  std::string shader_path;
  std::string shader_source;
  bool has_shader_source = false;
  /// "defines": macros for the preprocessor ({"NAME": "VALUE"}, a number or true for 1).
  std::vector<std::pair<std::string, std::string>> defines;
  /// "include_dirs": folders searched by #include, resolved against the scene file's folder.
  std::vector<std::string> include_dirs;

  int width = 0;
  int height = 0;
  /// Profiles from "precision" and "precisions", in file order, without duplicates.
  std::vector<std::string> precisions;
  std::map<int, Vec4> constants;    ///< c#
  std::map<int, Input> colors;      ///< v#
  std::map<int, Input> texcoords;   ///< t# (coordinate sets)
  std::map<int, Texture> textures;  ///< stage number
  Vec4 clear{};
  std::vector<Expect> expect;
  /// "geometry": draw this mesh instead of the full-screen quad.
  std::optional<geometry::GeometrySpec> geometry;
  /// "alpha_test" and "fog": the modes (they key the generated code), their values, and the
  /// fog input d (x), set when fog is on.
  backend::PostShader post;
  backend::PostValues post_values;
  std::optional<Input> fog_input;
};

/// Parses the JSON text of `file` (file.name() is the scene path, used to resolve relative
/// paths). Errors and warnings name the key path ("textures.1.format: ...") and point at the
/// line and column of the value. Returns nullopt when an error was reported.
std::optional<Scene> ParseScene(const SourceFile& file, Diagnostics& diags);

}  // namespace ps1x::scene
