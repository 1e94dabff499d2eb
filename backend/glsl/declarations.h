// Print: the declarations of a generated shader (inputs, samplers, the uniform block, the
// output, in the layout the Reflection reports), and the prologue of main() that loads colours and
// constants and declares the register variables (semantics.h INPUTS).
#pragma once

#include <string>

#include "backend/glsl/lower.h"
#include "backend/glsl/numeric_helpers.h"
#include "backend/reflection.h"

namespace ps1x::glsl {

/// The instance of the push-constant block when it holds only c0..c7 (with the bump data too
/// it is named kUniformInstance, as there is then no uniform block).
inline constexpr const char* kPushInstance = "ps1x_pc";

/// The comment lines after the version line that say where the resources are bound.
std::string PrintLayoutComment(const backend::Layout& layout);

/// `layout(...)` declarations at global scope, each line ending in '\n'.
std::string PrintDeclarations(const backend::Reflection& reflection);

/// The first statements of main(): loaded colours and constants, zeroed registers, the
/// texkill flag.
std::string PrintPrologue(const LoweredProgram& lowered, const backend::Reflection& reflection,
                          NumericEmitter& numeric);

/// The last statements of main(): the deferred discard and the RGBA8 output write.
/// `output_on_grid`: r0 ends on the UNORM8 grid (LoweredProgram::output_on_grid). Sets
/// `*defines_code` when the epilogue declares the codes `k` (which the trace records).
std::string PrintEpilogue(const backend::Reflection& reflection, NumericEmitter& numeric,
                          bool output_on_grid, bool* defines_code);

}  // namespace ps1x::glsl
