#include "runtime/fuzz/generator_operands.h"

namespace ps1x::fuzz::gen {

std::string SrcText(const Src& s) {
  const std::string reg = std::string(1, s.file) + std::to_string(s.index);
  std::string t;
  switch (s.mod) {
    case SrcMod::kNone:
      t = reg;
      break;
    case SrcMod::kNeg:
      t = "-" + reg;
      break;
    case SrcMod::kBias:
      t = reg + "_bias";
      break;
    case SrcMod::kBiasNeg:
      t = "-" + reg + "_bias";
      break;
    case SrcMod::kBx2:
      t = reg + "_bx2";
      break;
    case SrcMod::kBx2Neg:
      t = "-" + reg + "_bx2";
      break;
    case SrcMod::kComp:
      t = "1 - " + reg;
      break;
    case SrcMod::kX2:
      t = reg + "_x2";
      break;
    case SrcMod::kX2Neg:
      t = "-" + reg + "_x2";
      break;
    case SrcMod::kDz:
      t = reg + "_dz";
      break;
    case SrcMod::kDw:
      t = reg + "_dw";
      break;
  }
  switch (s.sel) {
    case 'r':
    case 'g':
    case 'b':
    case 'a':
      t += std::string(".") + s.sel;
      break;
    case 'x':
      t += ".xyz";
      break;
    case 'w':
      t += ".xyw";
      break;
    default:
      break;
  }
  return t;
}

bool Negates(SrcMod m) {
  return m == SrcMod::kNeg || m == SrcMod::kBiasNeg || m == SrcMod::kBx2Neg || m == SrcMod::kX2Neg;
}

std::string MaskText(uint8_t mask) {
  if (mask == kAll) return "";
  std::string s = ".";
  for (int c = 0; c < 4; ++c)
    if (mask & (1 << c)) s += "rgba"[c];
  return s;
}

uint8_t ReadComponents(const Src& s, uint8_t channels) {
  if (channels == 0) return 0;
  switch (s.sel) {
    case 'r':
      return kR;
    case 'g':
      return kG;
    case 'b':
      return kB;
    case 'a':
      return kA;
    default:
      return channels;
  }
}

std::string InstrText(const Instr& in) {
  static const char* kShift[] = {"_d8", "_d4", "_d2", "", "_x2", "_x4", "_x8"};
  std::string t = in.coissue ? "+" : "";
  t += in.op;
  if (in.op == "nop") return t;
  t += kShift[in.shift + 3];
  if (in.sat) t += "_sat";
  t += " r" + std::to_string(in.dst) + MaskText(in.mask);
  for (const Src& s : in.src) t += ", " + SrcText(s);
  return t;
}

}  // namespace ps1x::fuzz::gen
