// The Vulkan backend of `ps1x run`: renders a loaded scene on a Vulkan device (lavapipe by
// default). Implemented by the Vulkan runtime.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/semantics/numeric_model.h"
#include "frontend/support/result.h"
#include "runtime/interpreter/interpreter.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::cli {

/// Renders `scene` under `model` `repeat` times (repeat >= 1) and fills `out` with the last
/// frame in the interpreter's layout (row 0 first; colour, rgba8, discarded, depth when the
/// shader writes it) and `times_ms` with the duration of each repetition (draw and read-back,
/// without device creation). On failure an error with a one-sentence message:
/// ErrorKind::kNoDevice when there is no usable Vulkan device (exit code kExitNoDevice),
/// another kind when the scene cannot be drawn (kExitInvalidInput). For a scene with geometry,
/// `covered` (when given) receives the GPU's coverage mask (W*H, 1 = covered); it is left
/// empty for the full-screen quad.
Status RunSceneOnVulkan(const scene::LoadedScene& scene, const NumericModel& model, int repeat,
                        interp::Output* out, std::vector<double>* times_ms,
                        std::vector<uint8_t>* covered = nullptr);

/// "NAME (DRIVER)" of the device RunSceneOnVulkan draws on (for the JSON output), or "" when
/// no device has been created yet.
std::string VulkanDeviceDescription();

}  // namespace ps1x::cli
