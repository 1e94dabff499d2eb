// The ps.1.x instruction set as a table (opcodes.def): one row per instruction.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace ps1x::ir {

enum class Opcode : uint8_t {
#define PS1X_OPCODE(name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, kind) k##name,
#include "frontend/ir/opcodes.def"
#undef PS1X_OPCODE
};

enum class OpKind : uint8_t { kArith, kTexture };

struct OpcodeInfo {
  Opcode op;
  std::string_view mnemonic;
  uint16_t d3d_opcode;
  bool has_dst;
  uint8_t num_src;
  uint8_t min_version;  ///< 10..14
  uint8_t max_version;  ///< 10..14
  OpKind kind;
};

/// Table row of `op`.
const OpcodeInfo& Info(Opcode op);
/// Row for a lower-case mnemonic, if there is one (in any version).
std::optional<Opcode> LookupMnemonic(std::string_view lower_mnemonic);
/// Opcode for a D3D opcode number in a given version (texcoord/texcrd and tex/texld share one).
std::optional<Opcode> FromD3D(uint16_t d3d_opcode, int version_code);

inline bool IsTexture(Opcode op) {
  return Info(op).kind == OpKind::kTexture;
}
inline bool IsArith(Opcode op) {
  return Info(op).kind == OpKind::kArith;
}

/// Slot cost of one instruction in a version (reference §3.2 and its exceptions).
struct SlotCost {
  uint8_t texture = 0;
  uint8_t arith = 0;
  bool counts_toward_total = true;  ///< false for ps.1.0 `tex`
};
SlotCost SlotCostOf(Opcode op, int version_code);

}  // namespace ps1x::ir
