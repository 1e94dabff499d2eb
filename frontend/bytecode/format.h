// The Direct3D 8/9 shader token layout as far as ps.1.x uses it (§7).
#pragma once

#include <cstdint>

#include "frontend/ir/program.h"

namespace ps1x::bytecode {

inline constexpr uint32_t kEndToken = 0x0000FFFF;
inline constexpr uint32_t kPhaseToken = 0x0000FFFD;
inline constexpr uint32_t kCommentOpcode = 0xFFFE;
inline constexpr uint32_t kPixelVersionBase = 0xFFFF0000;   ///< | major << 8 | minor
inline constexpr uint32_t kVertexVersionBase = 0xFFFE0000;  ///< | major << 8 | minor
inline constexpr uint32_t kParameterBit = 0x80000000;
inline constexpr uint32_t kCoissueBit = 0x40000000;
/// Instruction-token bits that must be 0 in ps.1.x: controls, length, predicate, reserved
/// (everything but the opcode, the co-issue bit and bit 31).
inline constexpr uint32_t kInstructionReserved = 0x3FFF0000;
/// Parameter-token bits that must be 0 in ps.1.x: relative addressing and reserved (13-15).
inline constexpr uint32_t kParameterReserved = 0x0000E000;
inline constexpr uint32_t kCommentLengthShift = 16;
inline constexpr uint32_t kCommentLengthMask = 0x7FFF;

/// Register type of a parameter token: bits 28-30 and 11-12 (§7.3).
constexpr uint32_t RegisterType(uint32_t token) {
  return ((token >> 28) & 7) | ((token >> 8) & 0x18);
}
/// Register number of a parameter token (bits 0-10).
constexpr uint32_t RegisterNumber(uint32_t token) {
  return token & 0x7FF;
}
/// The register fields of a parameter token, with bit 31 set.
constexpr uint32_t RegisterBits(ir::Register reg) {
  const uint32_t type = static_cast<uint32_t>(reg.file);
  return kParameterBit | ((type & 7) << 28) | ((type & 0x18) << 8) | reg.index;
}

/// The largest register number + 1 of a register file in any ps.1.x version (§2.1).
constexpr uint32_t MaxRegisterCount(ir::RegFile file) {
  switch (file) {
    case ir::RegFile::kTemp:
      return 6;
    case ir::RegFile::kInput:
      return 2;
    case ir::RegFile::kConst:
      return 8;
    case ir::RegFile::kTexture:
      return 6;
  }
  return 0;
}

}  // namespace ps1x::bytecode
