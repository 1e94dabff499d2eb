// The GPU scene runner: the one draw of a loaded scene on the Vulkan runtime, used by
// `ps1x run --backend vulkan`, the GPU side of `ps1x check` (compare::VulkanRunner), the fuzz
// campaign and the embedding API (RunScene, CheckScene). The scene's shader is translated to
// GLSL for a numeric model and the sampler variant of the bound textures, compiled to SPIR-V,
// and drawn with the scene's inputs (Direct3D's defaults where it gives none), constants,
// stages and mesh; the result is the frame as drawn (the callers that compare it with the
// interpreter convert it with compare::InterpreterFrame), the coverage mask of a mesh, the
// captured inputs and the trace buffer when asked for.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "backend/glsl/writer.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/scene/scene_loader.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::vulkan {

/// How DrawScene draws a scene.
struct SceneDrawOptions {
  /// The stages to bind instead of the scene's own (such as point-sampled ones); null = the
  /// scene's.
  const tex::StageArray* stages = nullptr;
  /// Generate the traced variant of the shader for this pixel (its buffer is `storage`).
  std::optional<glsl::TraceOptions> trace;
  /// Read back the interpolated inputs.
  bool capture_inputs = false;
  /// Timed draws after the first; 0 = one untimed draw.
  uint32_t repeat = 0;
};

/// A drawn frame: the render target's UNORM8 values, the discard mask and the depth.
struct DrawnFrame {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;      ///< W x H x 4, row 0 at the top
  std::vector<uint8_t> discarded;  ///< W x H of 0/1 when the shader may discard, else empty
  bool writes_depth = false;
  std::vector<float> depth;  ///< W x H when the shader writes depth, else empty
};

/// What DrawScene returns.
struct SceneDrawn {
  DrawnFrame frame;
  /// Scenes with geometry: the GPU's coverage mask (W*H, 1 = covered); empty otherwise.
  std::vector<uint8_t> covered;
  std::vector<CapturedInput> inputs;  ///< when capture_inputs
  std::vector<uint8_t> storage;       ///< the trace buffer's bytes, when tracing
  std::optional<Timing> timing;       ///< when repeat > 0
  std::vector<std::string> notes;     ///< replaced border colours
};

/// Draws `ls` under `model` on `context`. Errors: kInvalidRequest when the shader cannot be
/// translated or the scene's request is invalid (the message says why), and the draw's own
/// errors (kNoDevice, kUnsupported, kVulkan) prefixed "vulkan: ".
Result<SceneDrawn> DrawScene(Context& context, const scene::LoadedScene& ls,
                             const NumericModel& model, const SceneDrawOptions& options = {});

/// The process's Vulkan device (default options), created on the first call and kept until
/// exit. A failure to create it is remembered: every later call returns the same error.
Result<Context*> ProcessContext();

/// A rewrite of the generated GLSL text applied before it is compiled, for tests that inject a
/// writer bug (the fuzz reducer's test); an empty function (the default) changes nothing. Not
/// thread-safe: set it before drawing.
using GlslPatch = std::function<std::string(const std::string&)>;
void SetGlslPatchForTesting(GlslPatch patch);

/// Chooses the device ProcessContext() creates (call before its first use): an index or a
/// name as `ps1x devices` lists them. Empty = the PS1X_DEVICE environment variable, or the
/// first usable device when that is unset.
void SelectProcessDevice(const std::string& selection);

/// Parses a device selection (all digits: an index; otherwise a case-insensitive part of the
/// name) into `options`; an ErrorKind::kInvalidInput error for an empty or absurd one.
Status ParseDeviceSelection(const std::string& text, ContextOptions* options);

/// The process's device if ProcessContext() has created it, otherwise null.
const Context* ProcessContextIfCreated();

}  // namespace ps1x::vulkan
