// Lower: the shape the GLSL printer needs, computed once from a checked program.
//
//  - issue groups: a co-issued pair is one group (both halves read before either writes);
//  - `def` constants folded to their loaded value (semantics.h LoadConstant: clamped to
//    [-1, 1], quantized when the model quantizes constants), the last definition winning;
//  - the register variables the body touches, so only those are declared;
//  - with `optimize`, the steps of each register write's Store that can change its value
//    (semantics/value_analysis.h); without, every write keeps the model's whole Store.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/semantics/value_analysis.h"

namespace ps1x::glsl {

struct IssueGroup {
  size_t first = 0;  ///< index into Program::instructions
  size_t count = 1;  ///< 1, or 2 for a co-issued pair
};

struct LoweredProgram {
  std::vector<IssueGroup> groups;
  /// Loaded value of each c# defined by `def`.
  std::array<std::optional<std::array<float, 4>>, 8> defs;
  /// Bit n: c#n is a value known when compiled (glsl::Options::constants), not a `def`.
  uint8_t specialized = 0;
  /// Inputs known when compiled (glsl::Options::facts) that the shader reads: v# as loaded
  /// (semantics.h LoadColor), t# as interpolated. Each is a variable of main, not an input.
  std::array<std::optional<std::array<float, 4>>, 2> known_colors;
  std::array<std::optional<std::array<float, 4>>, 6> known_texcoords;
  /// Register variables read or written, bit n = register n.
  uint8_t temps = 0;      ///< R#
  uint8_t textures = 0;   ///< T# (ps.1.0-1.3 texture registers)
  uint8_t colors = 0;     ///< V#
  uint8_t constants = 0;  ///< C#
  /// Per instruction, what its Store needs (empty: every write keeps the whole Store).
  std::vector<sem::StorePlan> stores;
  /// With `optimize`: r0 ends on the UNORM8 grid (sem::EndsOnOutputGrid), so the output's
  /// quantization is left out where nothing after the shader needs the code.
  bool output_on_grid = false;
  /// Some instruction runs on integer codes (sem::StorePlan::codes): every register variable
  /// X then has a twin QX holding its codes, kept up to date by every write.
  bool codes = false;
};

/// `facts`: what the draw states (the analysis assumes them, and the known inputs are
/// recorded; the caller decides which texture coordinates the shader reads).
LoweredProgram Lower(const ir::Program& program, const NumericModel& model, bool optimize,
                     const sem::DrawFacts& facts = {});

}  // namespace ps1x::glsl
