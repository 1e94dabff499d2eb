// Ideal math of a ps.1.x program: its operations in double precision, with no register range
// clamp and no quantization (only `_sat` and the [-1, 1] load clamp of constants apply), for
// the instructions the x^n methods emit.
#pragma once

#include <string>

#include "frontend/ir/program.h"

namespace ps1x::bench {

/// r0.r after running `program` with x in v0 = (x, x, x, x) and in the coordinate sets
/// t# = (x, x, x, 1). Supports mov, add, sub, mul, mad and texcrd with any write mask,
/// swizzle, source modifier, result shift, `_sat` and co-issue. For another instruction
/// returns NaN and sets `unsupported` to its name.
double IdealR0(const ir::Program& program, double x, std::string* unsupported);

}  // namespace ps1x::bench
