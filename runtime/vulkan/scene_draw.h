// One scene draw on the Vulkan runtime, shared by `ps1x run --backend vulkan`, the GPU side of
// `ps1x check` and the embedding API: the scene's shader translated to GLSL for a numeric
// model and the sampler variant of the bound textures, compiled to SPIR-V, with the scene's
// inputs (Direct3D's defaults where it gives none), constants, stages and mesh.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "backend/glsl/writer.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene_loader.h"
#include "runtime/vulkan/context.h"
#include "runtime/vulkan/draw.h"

namespace ps1x::compare {

struct SceneDrawRequest {
  vulkan::DrawRequest request;
  bool writes_depth = false;
};

/// Builds the draw of `ls` under `model` with `stages` (the scene's own, or replacements such
/// as point-sampled ones). Returns nullopt with a message in `error` when the shader cannot be
/// translated or the request is invalid.
std::optional<SceneDrawRequest> MakeSceneDrawRequest(const scene::LoadedScene& ls,
                                                     const NumericModel& model,
                                                     const tex::StageArray& stages,
                                                     const std::optional<glsl::TraceOptions>& trace,
                                                     std::string* error);

/// Copies a draw's RGBA8 image, discard mask and depth into `frame`. The render target holds
/// only the UNORM value, so `frame.color` is rgba8 / 255 (r0 itself is not read back).
void CopyDrawnFrame(vulkan::DrawResult& drawn, bool writes_depth, interp::Output* frame);

/// The process's Vulkan device (default options), created on the first call and kept until
/// exit. A failure to create it is remembered: every later call returns the same error.
vulkan::Result<vulkan::Context*> ProcessContext();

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
/// name) into `options`; false with a one-sentence `error` for an empty or absurd one.
bool ParseDeviceSelection(const std::string& text, vulkan::ContextOptions* options,
                          std::string* error);

/// The process's device if ProcessContext() has created it, otherwise null.
const vulkan::Context* ProcessContextIfCreated();

}  // namespace ps1x::compare
