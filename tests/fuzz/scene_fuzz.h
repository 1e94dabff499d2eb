// Invariants the scene loader and the reference interpreter keep on any scene text, shared by
// the libFuzzer target and its replay test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace ps1x::fuzz {

/// Loads `data` as a scene file named `name` (relative shader paths resolve against its
/// folder; image textures are refused, so nothing outside the text is read but shaders) and
/// checks: no crash, a scene exactly when there are no errors, and at least one message per
/// error. A loaded scene of at most 4096 pixels is rendered with the reference interpreter
/// in every profile it lists: the image must have the scene's size and the probes must be
/// checkable. Returns a description of the first broken invariant, or an empty string.
std::string CheckSceneInvariants(const std::string& name, const uint8_t* data, size_t size);

}  // namespace ps1x::fuzz
