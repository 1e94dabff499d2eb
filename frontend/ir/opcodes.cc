#include "frontend/ir/opcodes.h"

#include <array>

namespace ps1x::ir {
namespace {

constexpr OpcodeInfo kTable[] = {
#define PS1X_OPCODE(name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, kind) \
  {Opcode::k##name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, OpKind::kind},
#include "frontend/ir/opcodes.def"
#undef PS1X_OPCODE
};

// The enum is generated from the same rows in the same order, so kTable[op] is op's row.
constexpr bool TableMatchesEnum() {
  for (size_t i = 0; i < std::size(kTable); ++i)
    if (static_cast<size_t>(kTable[i].op) != i) return false;
  return true;
}
static_assert(TableMatchesEnum());

}  // namespace

const OpcodeInfo& Info(Opcode op) {
  return kTable[static_cast<size_t>(op)];
}

std::optional<Opcode> LookupMnemonic(std::string_view m) {
  for (const OpcodeInfo& row : kTable)
    if (row.mnemonic == m) return row.op;
  return std::nullopt;
}

std::optional<Opcode> FromD3D(uint16_t d3d_opcode, int version_code) {
  for (const OpcodeInfo& row : kTable)
    if (row.d3d_opcode == d3d_opcode && version_code >= row.min_version &&
        version_code <= row.max_version)
      return row.op;
  return std::nullopt;
}

SlotCost SlotCostOf(Opcode op, int v) {
  SlotCost c;
  if (op == Opcode::kNop) return c;
  if (IsTexture(op)) {
    c.texture = 1;
    if (op == Opcode::kTex && v == 10) c.counts_toward_total = false;
    if (op == Opcode::kTexbem && v == 10) c.texture = 2;
    if (op == Opcode::kTexbeml) {
      c.texture = v == 10 ? 2 : 1;
      c.arith = 1;
    }
    return c;
  }
  c.arith = 1;
  if ((op == Opcode::kCmp || op == Opcode::kDp4) && (v == 12 || v == 13)) c.arith = 2;
  if (op == Opcode::kBem) c.arith = 2;
  return c;
}

}  // namespace ps1x::ir
