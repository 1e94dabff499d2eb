// Print: the body of main(), one commented block per ps.1.x instruction (or co-issued pair),
// each evaluating the operations of frontend/semantics/semantics.h in their order, every
// result held in a `precise` variable so that nothing is fused or reordered.
#pragma once

#include <string>

#include "backend/glsl/lower.h"
#include "backend/glsl/numeric_helpers.h"
#include "backend/reflection.h"
#include "frontend/ir/program.h"

namespace ps1x::glsl {

/// The statements of all instructions of `program`, indented for main(). Uses `numeric` for
/// every value-pipeline step, so that its Helpers() afterwards lists what the body calls.
/// With `trace`, its AfterGroup() statements follow every issue group.
class TraceWriter;
std::string PrintInstructions(const ir::Program& program, const LoweredProgram& lowered,
                              const backend::SamplerVariant& variant, NumericEmitter& numeric,
                              const TraceWriter* trace = nullptr);

/// The name of the uniform block instance (`ps1x_u`), whose members are `c`, `bumpenv`,
/// `bumplum` (backend/reflection.h).
inline constexpr const char* kUniformInstance = "ps1x_u";
/// The flag a texkill sets; the pixel is discarded after the last instruction.
inline constexpr const char* kKilledFlag = "ps1x_killed";

}  // namespace ps1x::glsl
