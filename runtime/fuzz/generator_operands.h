// The operands and instruction lines the program generator (generator_program.cc) builds, and
// their assembly text.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/ir/program.h"

namespace ps1x::fuzz::gen {

using ir::SrcMod;

inline constexpr uint8_t kR = 1, kG = 2, kB = 4, kA = 8, kRgb = 7, kAll = 15;

// A source operand being built.
struct Src {
  char file = 'c';  // 'r', 'c', 'v', 't'
  int index = 0;
  SrcMod mod = SrcMod::kNone;
  char sel = 0;  // 0 none, 'r' 'g' 'b' 'a' replicate, 'x' .xyz, 'w' .xyw
};

/// "-r0_bias.a" and the like.
std::string SrcText(const Src& s);
bool Negates(SrcMod m);
/// ".rgb" (empty for the full mask).
std::string MaskText(uint8_t mask);
/// The components of the register a source reads, for the channels `channels` of its
/// instruction.
uint8_t ReadComponents(const Src& s, uint8_t channels);

struct TexReg {  // a ps.1.0-1.3 t# register
  bool written = false;
  bool readable = false;   // by arithmetic and texture instructions
  bool dependent = false;  // the result of a dependent read
  bool from_bem = false;   // written by texbem/texbeml
  bool read_by_tex = false;
  bool read_by_bem = false;  // D9: then only texbem/texbeml may read it again (W2700)
};

struct Instr {
  std::string op;
  uint8_t mask = kAll;
  int dst = 0;  // r#
  int shift = 0;
  bool sat = false;
  std::vector<Src> src;
  bool coissue = false;
};

/// The instruction line, "+" and modifiers included.
std::string InstrText(const Instr& in);

}  // namespace ps1x::fuzz::gen
