// The ps1x IR: one validated ps.1.x program as plain, copyable data.
//
// The IR keeps the D3D encodings where they are natural (swizzle bytes, write-mask nibbles,
// source-modifier codes, result shift as a signed power of two), so the bytecode reader and
// writer are table lookups and the interpreter and GLSL writer share one vocabulary.
//
// Structure: the version, the `def` constants in source order, the instructions in source
// order, and the index of the first instruction after the `phase` marker (ps.1.4 only). The
// second half of a co-issued pair is the instruction with `coissue` set; its partner is the
// instruction right before it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "frontend/ir/opcodes.h"
#include "frontend/source.h"

namespace ps1x::ir {

/// Register files of ps.1.x (values are the D3DSPR_* register types).
enum class RegFile : uint8_t {
  kTemp = 0,     ///< r#
  kInput = 1,    ///< v# (iterated colour)
  kConst = 2,    ///< c#
  kTexture = 3,  ///< t#
};

struct Register {
  RegFile file = RegFile::kTemp;
  uint8_t index = 0;
  bool operator==(const Register&) const = default;
};

/// Source modifiers; the values are the D3DSPSM_* codes (bits 24-27 of a source token).
enum class SrcMod : uint8_t {
  kNone = 0,
  kNeg = 1,      ///< -r
  kBias = 2,     ///< r_bias
  kBiasNeg = 3,  ///< -r_bias
  kBx2 = 4,      ///< r_bx2 (D3DSPSM_SIGN)
  kBx2Neg = 5,   ///< -r_bx2
  kComp = 6,     ///< 1 - r
  kX2 = 7,       ///< r_x2 (ps.1.4)
  kX2Neg = 8,    ///< -r_x2 (ps.1.4)
  kDz = 9,       ///< r_dz / r_db (ps.1.4 texld)
  kDw = 10,      ///< r_dw / r_da (ps.1.4 texld/texcrd)
};

/// Swizzle byte: two bits per output channel, x in bits 0-1 ... w in bits 6-7.
using Swizzle = uint8_t;
inline constexpr Swizzle kSwizzleIdentity = 0xE4;  ///< .xyzw
inline constexpr Swizzle kSwizzleR = 0x00;         ///< .r replicate
inline constexpr Swizzle kSwizzleG = 0x55;         ///< .g replicate
inline constexpr Swizzle kSwizzleB = 0xAA;         ///< .b replicate
inline constexpr Swizzle kSwizzleA = 0xFF;         ///< .a replicate
inline constexpr Swizzle kSwizzleXyz = 0xA4;       ///< .xyz selector (x,y,z,z)
inline constexpr Swizzle kSwizzleXyw = 0xF4;       ///< .xyw selector (x,y,w,w)

/// Source component feeding output channel `ch` (0..3).
constexpr int SwizzleComponent(Swizzle s, int ch) {
  return (s >> (2 * ch)) & 3;
}

/// Write mask: bit 0 = r/x ... bit 3 = a/w.
using WriteMask = uint8_t;
inline constexpr WriteMask kMaskAll = 0xF;
inline constexpr WriteMask kMaskRgb = 0x7;
inline constexpr WriteMask kMaskA = 0x8;
inline constexpr WriteMask kMaskRg = 0x3;

struct DstOperand {
  Register reg;
  WriteMask mask = kMaskAll;
  Span span;  ///< the whole operand text
  bool operator==(const DstOperand& o) const { return reg == o.reg && mask == o.mask; }
};

struct SrcOperand {
  Register reg;
  Swizzle swizzle = kSwizzleIdentity;
  SrcMod mod = SrcMod::kNone;
  Span span;  ///< the whole operand text, modifiers included
  bool operator==(const SrcOperand& o) const {
    return reg == o.reg && swizzle == o.swizzle && mod == o.mod;
  }
};

inline constexpr int kMaxSources = 3;

struct Instruction {
  Opcode op = Opcode::kNop;
  bool coissue = false;   ///< written with a leading '+': pairs with the previous instruction
  int8_t shift = 0;       ///< result shift: -3 (_d8) ... +3 (_x8); result *= 2^shift
  bool saturate = false;  ///< _sat, applied after the shift
  bool has_dst = false;   ///< false only for nop (texkill's operand is its dst, as in D3D)
  DstOperand dst;
  uint8_t num_src = 0;
  std::array<SrcOperand, kMaxSources> src{};
  Span span;           ///< the whole instruction line (without comment)
  Span mnemonic_span;  ///< the mnemonic with its modifiers

  bool operator==(const Instruction& o) const;
};

/// A `def c#, x, y, z, w` constant, as written (not yet clamped to [-1, 1]).
struct Constant {
  uint8_t index = 0;
  std::array<float, 4> value{};
  Span span;
  bool operator==(const Constant& o) const { return index == o.index && value == o.value; }
};

struct Version {
  uint8_t major = 1;
  uint8_t minor = 1;
  bool operator==(const Version&) const = default;
  /// Encoded as minor digit: 10, 11, 12, 13, 14 for easy comparisons.
  int code() const { return major * 10 + minor; }
};

struct Program {
  Version version;
  Span version_span;
  std::vector<Constant> defs;
  std::vector<Instruction> instructions;
  /// Index into `instructions` of the first phase-2 instruction, or -1 without a `phase`.
  int phase_index = -1;
  Span phase_span;

  bool operator==(const Program& o) const {
    return version == o.version && defs == o.defs && instructions == o.instructions &&
           phase_index == o.phase_index;
  }

  /// ps.1.4 phase of instruction i: 1 or 2 (a shader without a marker is all phase 2).
  int PhaseOf(size_t i) const {
    return phase_index < 0 || static_cast<int>(i) >= phase_index ? 2 : 1;
  }
};

inline bool Instruction::operator==(const Instruction& o) const {
  if (op != o.op || coissue != o.coissue || shift != o.shift || saturate != o.saturate ||
      has_dst != o.has_dst || num_src != o.num_src)
    return false;
  if (has_dst && !(dst == o.dst)) return false;
  for (int i = 0; i < num_src; ++i)
    if (!(src[i] == o.src[i])) return false;
  return true;
}

}  // namespace ps1x::ir
