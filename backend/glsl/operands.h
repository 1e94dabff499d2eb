// GLSL spelling of ps.1.x operands: register variables, swizzles, write masks and source
// modifiers (semantics.h, SOURCE OPERAND), so that every instruction printer reads and writes
// registers the same way.
#pragma once

#include <string>

#include "frontend/ir/program.h"

namespace ps1x::glsl {

/// Name of the GLSL variable holding a register: `R0`, `T1` (ps.1.0-1.3 texture register),
/// `ps1x_tc2` (ps.1.4 t#: the interpolated coordinates), `V0` (loaded colour), `C3`.
std::string RegisterName(ir::Register reg, int version_code);

/// Name of the interpolated input of texture-coordinate set `n` (TC(n)): `ps1x_tc<n>`.
std::string TexcoordInputName(int n);
/// Name of the interpolated colour input v<n>: `ps1x_v<n>`.
std::string ColorInputName(int n);
/// Name of the combined image sampler of stage `s`: `ps1x_s<s>`.
std::string SamplerName(int s);

/// `.wwww` for a replicate, `.xyzz` for `.xyz`; empty for the identity swizzle.
std::string SwizzleSuffix(ir::Swizzle swizzle);
/// `.xyz`, `.w`, `.xy`; empty for the full mask.
std::string MaskSuffix(ir::WriteMask mask);

/// The vec4 value of a source operand: the register, swizzled, with its modifier applied in
/// the order of semantics.h (bias `x - 0.5`, bx2 `2.0 * (x - 0.5)`, comp `1.0 - x`, x2
/// `2.0 * x`, negation last). `_dz`/`_dw` leave the value alone (texld/texcrd divide).
std::string SourceExpr(const ir::SrcOperand& src, int version_code);

/// The codes of a source operand (frontend/semantics/code_domain.h): the register's twin
/// `Q<name>`, swizzled, with the modifier as a map of whole codes for scale `scale` (neg `-k`,
/// bx2 `(2.0 * k) - S`, comp `S - k`, x2 `2.0 * k`). Only for the modifiers code_domain.h
/// admits.
std::string SourceCodeExpr(const ir::SrcOperand& src, int version_code, const std::string& scale);

/// Whether SourceExpr is more than a variable name (a modifier or swizzle applies), so that
/// an instruction reading it more than once should hold it in a variable.
bool SourceNeedsTemporary(const ir::SrcOperand& src);

}  // namespace ps1x::glsl
