// Loading a scene for a draw: read the scene file and the shader, compile the shader, check
// that the scene supplies exactly what the shader reads, and build the textures and the
// per-pixel inputs the reference interpreter (and the Vulkan runtime) consume.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/source.h"
#include "runtime/geometry/mesh.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/image.h"
#include "runtime/scene/scene.h"

namespace ps1x::scene {

/// What a program reads (§4), from the program analysis (frontend/ir/analysis.h).
struct ShaderUse {
  std::array<bool, 8> constants{};  ///< c# read as a source and not set by `def`
  std::array<bool, 8> defined{};    ///< c# set by `def`
  std::array<bool, 2> colors{};     ///< v# read
  std::array<bool, 6> texcoords{};  ///< coordinate set TC(n) read
  std::array<bool, 6> sampled{};    ///< stage n sampled
  std::array<bool, 6> bumpenv{};    ///< D3DTSS_BUMPENVMAT of stage n read (texbem, texbeml, bem)
  std::array<bool, 6> luminance{};  ///< BUMPENVLSCALE/LOFFSET of stage n read (texbeml)
  std::array<bool, 6> projects{};   ///< D3DTTFF_PROJECTED of stage n honoured (1.0-1.3 tex, texbem)
  bool writes_depth = false;
  bool discards = false;
};

ShaderUse FindShaderUse(const ir::Program& program);

/// Reports (into `diags`, located in `file`, the scene's JSON text) every resource the shader
/// reads that the scene lacks (an error naming it) and every one it supplies that the shader
/// never reads (a warning).
void CheckResources(const Scene& scene, const ShaderUse& use, const SourceFile& file,
                    Diagnostics& diags);

/// Builds the interpreter's texture for one scene texture (image files through `read_image`,
/// which may be empty when the scene has none).
Result<tex::Texture> BuildTexture(const Texture& t, const ImageReader& read_image);

/// The procedural textures, exposed for tests.
tex::Texture GenerateNormalizeCube(int size, TexelFormat format);
tex::Texture GenerateChecker(const Texture& t);
tex::Texture GeneratePow(const Texture& t);

struct LoadedScene {
  Scene scene;
  std::shared_ptr<const SourceFile> scene_file;
  std::shared_ptr<const SourceFile> shader_file;
  ir::Program program;
  ShaderUse use;
  /// Stage state for the interpreter: texture (null where the scene has none), sampler and
  /// bump-environment values.
  tex::StageArray stages{};
  /// Per-pixel values of the gradient inputs (W*H each); constant inputs stay empty.
  std::array<std::vector<tex::Float4>, 2> color_pixels;
  std::array<std::vector<tex::Float4>, 6> texcoord_pixels;
  std::vector<tex::Float4> fog_pixels;  ///< a gradient fog input
  /// Scenes with "geometry": the projected mesh with its per-vertex outputs, and the
  /// reference rasterizer's coverage (W*H, 1 = covered). The geometry inputs' pixel arrays
  /// above hold the rasterizer's perspective-correct interpolation (0 where not covered).
  std::optional<geometry::DrawableMesh> mesh;
  std::vector<uint8_t> covered;

  /// The interpreter's inputs: a gradient as its corners (interp::Gradient), a geometry input
  /// as a pointer into this object's arrays.
  interp::Inputs MakeInputs() const;
};

struct LoadResult {
  std::optional<LoadedScene> scene;  ///< set when there were no errors
  std::string messages;              ///< formatted diagnostics, errors and warnings
  size_t errors = 0;
  size_t warnings = 0;
};

struct LoadOptions {
  /// Reads `image` textures. Pass scene::ReadImage (image_io.h, library ps1x_image, which
  /// links OpenImageIO); when empty, a scene with an image texture is an error.
  ImageReader read_image;
  /// Refuse a framebuffer of more than this many pixels (0: only the schema's limit of 4096 per
  /// edge). Memory grows with the frame: `ps1x check` needs about 200 bytes per pixel.
  int64_t max_frame_pixels = 0;
};

/// Reads and prepares the scene at `path`.
LoadResult LoadScene(const std::string& path, const LoadOptions& options = {});
/// The same for scene text already in memory (`name` is the scene path for messages and for
/// resolving relative paths).
LoadResult LoadSceneText(const std::string& name, std::string text,
                         const LoadOptions& options = {});

/// The profiles a run of `scene` uses when the command line names none: the scene's list, or
/// `default` when it gives none.
std::vector<std::string> ScenePrecisions(const Scene& scene);

/// Renders the scene with the reference interpreter (`options` as for interp::Run). On failure
/// an ErrorKind::kInvalidInput error with the interpreter's message.
Status RenderReference(const LoadedScene& scene, const NumericModel& model, interp::Output* out,
                       const interp::Options& options = {});

/// One probe result: the pixel's values and whether each applicable expectation held.
struct ProbeResult {
  const Expect* expect = nullptr;
  bool applies = true;  ///< false when the entry is restricted to other profiles
  std::array<uint8_t, 4> rgba8{};
  tex::Float4 rgba{};
  bool discarded = false;
  bool covered = true;  ///< false where the scene's mesh does not cover the pixel
  std::optional<float> depth;
  bool passed = true;
  std::vector<std::string> failures;  ///< one line per failing check
};

/// Checks every expect entry of the scene against `out` for a run with profile `profile`.
/// `covered` (W*H, for scenes with geometry) marks the pixels the mesh covers; a probe on
/// any other pixel fails unless its entry says "covered": false. Null: every pixel is covered.
std::vector<ProbeResult> CheckExpectations(const Scene& scene, const interp::Output& out,
                                           const std::string& profile,
                                           const std::vector<uint8_t>* covered = nullptr);

/// Gives every pixel that `covered` (W*H) marks as not covered the clear colour (r0, where
/// `out` has it, and its UNORM8 value, as for a discarded pixel) and clears its discard flag.
void ApplyCoverage(const std::vector<uint8_t>& covered, const tex::Float4& clear,
                   interp::Output* out);

}  // namespace ps1x::scene
