// Random valid ps.1.0-1.4 programs with random scenes, for differential testing of a Vulkan
// device against the reference interpreter (`ps1x fuzz`, docs/fuzz.md).
//
// A program is built instruction by instruction from the rules of the reference (§2-§5, §10):
// every choice is made only among the operands, modifiers, selectors and masks that the
// version and the state so far allow (written registers and components, read ports, slots,
// co-issue pairing, the texture-block and phase rules), so every generated program is valid
// by construction. The validator still checks each one (GenerateCase reports a rejected one
// as a generator bug). The scene supplies exactly what the program reads, with values biased
// toward the places where numerics break: quantization ties, 0, +-1, the range bounds,
// 1 - 1/255, denormals, and NaN and infinities in API constants.
//
// Everything is a function of (seed, index): the same pair gives the same case on every
// machine (the generator uses its own integer RNG, no <random> distributions).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "frontend/ir/program.h"
#include "frontend/support/result.h"

namespace ps1x::fuzz {

/// splitmix64: small, fast and the same everywhere.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t Next();
  /// Uniform in [0, n) (n >= 1).
  uint32_t Below(uint32_t n);
  /// True with probability num/den.
  bool Chance(uint32_t num, uint32_t den) { return Below(den) < num; }
  /// Uniform float in [lo, hi).
  float Uniform(float lo, float hi);

 private:
  uint64_t state_;
};

struct GeneratorOptions {
  int min_version = 10;  ///< 10..14
  int max_version = 14;
  int width = 8;  ///< framebuffer size of every scene
  int height = 8;
  /// Probability (in percent) that a sampled stage uses linear filtering instead of point.
  int linear_percent = 0;
};

/// One generated case: the shader text and the scene (a JSON object with "shader_source").
struct Case {
  uint64_t seed = 0;
  uint64_t index = 0;
  int version = 11;
  std::string shader;                  ///< .psh text
  nlohmann::ordered_json scene;        ///< the scene, shader_source included
  std::optional<ir::Program> program;  ///< the validated program (nullopt: generator bug)
  std::string rejection;               ///< the validator's diagnostics when it rejected the shader
};

/// The case (seed, index).
Case GenerateCase(uint64_t seed, uint64_t index, const GeneratorOptions& options = {});

/// The scene JSON (with shader_source = `shader`) for `program`, with fresh random inputs,
/// constants and textures for exactly what the program reads.
nlohmann::ordered_json MakeScene(const ir::Program& program, const std::string& shader, Rng& rng,
                                 const GeneratorOptions& options);

/// Compiles `text` (parse + validate); the program, or an ErrorKind::kInvalidInput error whose
/// message is the diagnostics.
Result<ir::Program> CompileShader(const std::string& text);

}  // namespace ps1x::fuzz
