// Automatic reduction of a failing fuzz case: delta debugging over the program's instructions
// (chunks, then single ones), then over each instruction's parts (co-issue, _sat, the shift,
// source modifiers, selectors, masks, whole operands, the operation itself), the `def`s, and
// the scene (gradients to constants, constant components to 0, 1 or 1/2, the framebuffer
// size, texel data, bump-environment values). Every candidate is printed and validated, so
// the program stays valid; a candidate is kept when the predicate says it still fails.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace ps1x::fuzz {

/// True when (shader text, scene) still shows the failure being reduced. The scene's
/// "shader_source" is the shader text.
using FailPredicate =
    std::function<bool(const std::string& shader, const nlohmann::ordered_json& scene)>;

struct Reduction {
  std::string shader;            ///< canonical text of the reduced program
  nlohmann::ordered_json scene;  ///< the reduced scene, shader_source = shader
  int tests = 0;                 ///< predicate evaluations
  int instructions = 0;          ///< instructions of the reduced program (nop excluded)
  bool budget_exhausted = false;
};

/// Reduces (shader, scene), which must fail, within `max_tests` predicate evaluations.
Reduction Reduce(const std::string& shader, const nlohmann::ordered_json& scene,
                 const FailPredicate& fails, int max_tests = 400);

}  // namespace ps1x::fuzz
