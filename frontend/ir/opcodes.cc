#include "frontend/ir/opcodes.h"

#include <array>

namespace ps1x::ir {
namespace {

constexpr OpcodeInfo kTable[] = {
#define PS1X_OPCODE(name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, kind, dst, coords, fetch, \
                    texm, src_read, slots, flags)                                             \
  {Opcode::k##name,                                                                           \
   mnemonic,                                                                                  \
   d3d,                                                                                       \
   has_dst,                                                                                   \
   nsrc,                                                                                      \
   vmin,                                                                                      \
   vmax,                                                                                      \
   OpKind::kind,                                                                              \
   DstUse::dst,                                                                               \
   CoordUse::coords,                                                                          \
   FetchUse::fetch,                                                                           \
   TexmRole::texm,                                                                            \
   SrcRead::src_read,                                                                         \
   SlotRule::slots,                                                                           \
   static_cast<uint16_t>(flags)},
#include "frontend/ir/opcodes.def"
#undef PS1X_OPCODE
};
static_assert(std::size(kTable) == kOpcodeCount);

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
  const bool v12_13 = v == 12 || v == 13;
  switch (Info(op).slots) {
    case SlotRule::kFree:
      break;
    case SlotRule::kArith1:
      c.arith = 1;
      break;
    case SlotRule::kArith2:
      c.arith = 2;
      break;
    case SlotRule::kArith2In12_13:
      c.arith = v12_13 ? 2 : 1;
      break;
    case SlotRule::kTex1:
      c.texture = 1;
      break;
    case SlotRule::kTexFreeIn10:
      c.texture = 1;
      c.counts_toward_total = v != 10;
      break;
    case SlotRule::kTex2In10:
      c.texture = v == 10 ? 2 : 1;
      break;
    case SlotRule::kTex2In10Arith1:
      c.texture = v == 10 ? 2 : 1;
      c.arith = 1;
      break;
  }
  return c;
}

}  // namespace ps1x::ir
