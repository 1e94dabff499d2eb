// The assembler back half: an ir::Program to the Direct3D 8 token stream, written the way
// Microsoft's assembler (psa, D3DXAssembleShader) writes it: the version token, the `def`s,
// the instructions with the `phase` token in place, the end token, and no comment tokens.
// Destination tokens carry the write mask as given (0xF when none was written), source tokens
// the full expanded swizzle (0xE4 when none was written), and ps.1.x instruction tokens leave
// the length field 0 (§7).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/ir/program.h"

namespace ps1x::bytecode {

/// Why `program` has no token stream, or "" when it has one. Only a program that breaks the
/// version rules (so it was read without validation) can lack one: tex and texld share an
/// opcode number, as do texcoord and texcrd, and the version decides which it means.
std::string EncodingProblem(const ir::Program& program);

/// The tokens of `program`, version token first and end token last (EncodingProblem(program)
/// must be empty).
std::vector<uint32_t> Write(const ir::Program& program);

/// One destination parameter token (§7.2).
uint32_t DestinationToken(const ir::DstOperand& dst, int shift, bool saturate);
/// One source parameter token (§7.3).
uint32_t SourceToken(const ir::SrcOperand& src);

/// The tokens as little-endian bytes.
std::string ToBytes(const std::vector<uint32_t>& tokens);

/// The tokens as the body of a C array: `0x`-prefixed lower-case 8-digit hex numbers separated
/// by ", ", one line per statement (the version token, each instruction with its
/// parameters, the end token); every line but the last ends in a comma.
std::string ToHex(const std::vector<uint32_t>& tokens);

}  // namespace ps1x::bytecode
