// The ps.1.x instruction set as a table (opcodes.def): one row per instruction, one column per
// property that does not depend on the operands. Info(op).<column> reads a row.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ps1x::ir {

#define PS1X_OPCODE(name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, kind, dst, coords, fetch, \
                    texm, src_read, slots, flags)                                             \
  k##name,
enum class Opcode : uint8_t {
#include "frontend/ir/opcodes.def"
};
#undef PS1X_OPCODE

/// Number of opcodes; every Opcode is below it.
inline constexpr size_t kOpcodeCount = 0
#define PS1X_OPCODE(name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, kind, dst, coords, fetch, \
                    texm, src_read, slots, flags)                                             \
  +1
#include "frontend/ir/opcodes.def"
#undef PS1X_OPCODE
    ;

enum class OpKind : uint8_t { kArith, kTexture };

/// What an instruction does to its destination register (opcodes.def, column `dst`).
enum class DstUse : uint8_t { kNone, kMasked, kWhole, kReserved, kTested, kRead };

/// Components of its own coordinate set a ps.1.0-1.3 instruction reads (column `coords`).
enum class CoordUse : uint8_t { kNone, kXy, kXyz, kXyzAndEyeW, kByTextureType };

/// Whether the instruction samples its stage, and from what coordinates (column `fetch`).
enum class FetchUse : uint8_t { kNone, kAny, k1d, k2d, k3d };

/// Role in a texm3x2 / texm3x3 sequence (column `texm`).
enum class TexmRole : uint8_t { kNone, kPad3x2, kPad3x3, kEnd3x2, kEnd3x3 };

/// Components of the source registers read, before the swizzle (column `src_read`).
enum class SrcRead : uint8_t { kDstMask, kRg, kRgb, kAll };

/// Instruction-slot cost rule (column `slots`; SlotCostOf() applies it to a version).
enum class SlotRule : uint8_t {
  kFree,
  kArith1,
  kArith2,
  kArith2In12_13,
  kTex1,
  kTexFreeIn10,
  kTex2In10,
  kTex2In10Arith1,
};

/// Bits of the `flags` column.
enum OpFlag : uint16_t {
  kWritesDepth = 1u << 0,
  kDiscards = 1u << 1,
  kBumpMatrix = 1u << 2,
  kBumpLuminance = 1u << 3,
  kProjectable = 1u << 4,
  kNeverPaired = 1u << 5,
  kConstSecondSrc = 1u << 6,
};

struct OpcodeInfo {
  Opcode op;
  std::string_view mnemonic;
  uint16_t d3d_opcode;
  bool has_dst;
  uint8_t num_src;
  uint8_t min_version;  ///< 10..14
  uint8_t max_version;  ///< 10..14
  OpKind kind;
  DstUse dst;
  CoordUse coords;
  FetchUse fetch;
  TexmRole texm;
  SrcRead src_read;
  SlotRule slots;
  uint16_t flags;  ///< OpFlag bits

  bool Has(OpFlag f) const { return (flags & f) != 0; }
  bool writes_depth() const { return Has(kWritesDepth); }
  bool discards() const { return Has(kDiscards); }
  bool bump_matrix() const { return Has(kBumpMatrix); }
  bool bump_luminance() const { return Has(kBumpLuminance); }
  bool projectable() const { return Has(kProjectable); }
  bool never_paired() const { return Has(kNeverPaired); }
  bool const_second_src() const { return Has(kConstSecondSrc); }
  /// Samples the stage numbered like its destination.
  bool samples_stage() const { return fetch != FetchUse::kNone; }
  /// ps.1.0-1.3: reads the texture coordinate set numbered like its destination.
  bool reads_own_coords() const { return coords != CoordUse::kNone; }
  bool is_texm_pad() const { return texm == TexmRole::kPad3x2 || texm == TexmRole::kPad3x3; }
  bool is_texm_end() const { return texm == TexmRole::kEnd3x2 || texm == TexmRole::kEnd3x3; }
  /// Pads a texm terminator follows: 1 (texm3x2), 2 (texm3x3), 0 otherwise.
  int texm_pads() const {
    return texm == TexmRole::kEnd3x2 ? 1 : texm == TexmRole::kEnd3x3 ? 2 : 0;
  }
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

/// Slot cost of one instruction in a version (§3.2 and its exceptions).
struct SlotCost {
  uint8_t texture = 0;
  uint8_t arith = 0;
  bool counts_toward_total = true;  ///< false for ps.1.0 `tex`
};
SlotCost SlotCostOf(Opcode op, int version_code);

}  // namespace ps1x::ir
