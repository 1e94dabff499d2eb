// Check: what the GLSL writer cannot translate, found before any text is printed. The writer
// takes validated programs, so a program failing here was not validated; the check keeps
// such input from producing GLSL that glslang would reject.
#pragma once

#include "backend/reflection.h"
#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"

namespace ps1x::glsl {

/// Adds an E30xx error for each problem; returns whether there was none.
bool CheckProgram(const ir::Program& program, const backend::SamplerVariant& variant,
                  Diagnostics& diags);

}  // namespace ps1x::glsl
