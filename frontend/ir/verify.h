// Structural invariants of an ir::Program, independent of the ps.1.x version rules: what every
// producer (parser, bytecode reader, passes) must guarantee and every consumer may assume.
// Version-dependent legality is the validator's business (frontend/validate).
#pragma once

#include <string>
#include <vector>

#include "frontend/ir/program.h"

namespace ps1x::ir {

/// Returns one line per broken invariant (empty when the program is well formed):
///   - the version is 1.0 ... 1.4;
///   - every opcode is in the table, `has_dst` and `num_src` match its row;
///   - register files are r/v/c/t, write masks are non-empty 4-bit masks, source modifiers
///     are D3D codes 0..10, result shifts are in [-3, 3];
///   - `phase_index` is -1 or in [0, instructions.size()];
///   - no co-issue flag on the first instruction or on the first one after the phase marker.
std::vector<std::string> Verify(const Program& program);

}  // namespace ps1x::ir
