// Canonical ps.1.x text of an ir::Program.
//
// The canonical form is lower-case, one statement per line, `ps.1.x` spelling, `+` directly in
// front of a co-issued mnemonic, the result shift before `_sat`, no write mask when all four
// components are written, no selector for the identity swizzle, and the shortest selector
// that expands to the swizzle (a short selector repeats its last letter). Sources of
// texld/texcrd use xyzw letters, every other mask and selector rgba letters. `def` values are
// printed in the shortest form that reads back to the same float. Parsing the printed text
// gives back an equal Program (operator== ignores spans).
#pragma once

#include <string>

#include "frontend/ir/program.h"

namespace ps1x::ir {

/// The whole program, one statement per line, each ending in '\n'.
std::string Print(const Program& program);

/// One instruction without the line break (e.g. `+mul_x2_sat r0.a, -r1_bx2.b, 1 - c0`).
std::string PrintInstruction(const Instruction& inst);

/// `r0`, `t3`, `c7`, `v1`.
std::string PrintRegister(Register reg);
/// `.rgb`, `.a`; empty for the full mask.
std::string PrintWriteMask(WriteMask mask);
/// `.a`, `.xyw`, `.bgra`; empty for the identity. `xyzw` picks the letter set.
std::string PrintSwizzle(Swizzle swizzle, bool xyzw = false);
std::string PrintDstOperand(const DstOperand& dst);
std::string PrintSrcOperand(const SrcOperand& src, bool xyzw = false);
/// The shortest text that parses back to `value` exactly (`0.5`, `1`, `-0.25`, `1e-05`).
std::string PrintFloat(float value);

}  // namespace ps1x::ir
