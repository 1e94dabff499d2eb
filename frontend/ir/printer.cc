#include "frontend/ir/printer.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

namespace ps1x::ir {
namespace {

constexpr char kRgba[] = "rgba";
constexpr char kXyzw[] = "xyzw";

const char* ShiftSuffix(int8_t shift) {
  switch (shift) {
    case 1:
      return "_x2";
    case 2:
      return "_x4";
    case 3:
      return "_x8";
    case -1:
      return "_d2";
    case -2:
      return "_d4";
    case -3:
      return "_d8";
    default:
      return "";
  }
}

// The texld/texcrd source selectors are written with xyzw in the reference (.xyz, .xyw).
bool UsesXyzwSources(Opcode op) {
  return op == Opcode::kTexld || op == Opcode::kTexcrd;
}

}  // namespace

std::string PrintRegister(Register reg) {
  char prefix = 'r';
  switch (reg.file) {
    case RegFile::kTemp:
      prefix = 'r';
      break;
    case RegFile::kInput:
      prefix = 'v';
      break;
    case RegFile::kConst:
      prefix = 'c';
      break;
    case RegFile::kTexture:
      prefix = 't';
      break;
  }
  return prefix + std::to_string(reg.index);
}

std::string PrintWriteMask(WriteMask mask) {
  mask &= kMaskAll;
  if (mask == kMaskAll) return "";
  std::string out = ".";
  for (int c = 0; c < 4; ++c)
    if (mask & (1u << c)) out += kRgba[c];
  return out;
}

std::string PrintSwizzle(Swizzle swizzle, bool xyzw) {
  if (swizzle == kSwizzleIdentity) return "";
  const char* letters = xyzw ? kXyzw : kRgba;
  // Drop trailing channels that repeat the one before them: the parser expands a short
  // selector by repeating its last letter.
  int len = 4;
  while (len > 1 && SwizzleComponent(swizzle, len - 1) == SwizzleComponent(swizzle, len - 2)) --len;
  std::string out = ".";
  for (int ch = 0; ch < len; ++ch) out += letters[SwizzleComponent(swizzle, ch)];
  return out;
}

std::string PrintDstOperand(const DstOperand& dst) {
  return PrintRegister(dst.reg) + PrintWriteMask(dst.mask);
}

std::string PrintSrcOperand(const SrcOperand& src, bool xyzw) {
  std::string reg = PrintRegister(src.reg);
  std::string sel = PrintSwizzle(src.swizzle, xyzw);
  switch (src.mod) {
    case SrcMod::kNone:
      return reg + sel;
    case SrcMod::kNeg:
      return "-" + reg + sel;
    case SrcMod::kBias:
      return reg + "_bias" + sel;
    case SrcMod::kBiasNeg:
      return "-" + reg + "_bias" + sel;
    case SrcMod::kBx2:
      return reg + "_bx2" + sel;
    case SrcMod::kBx2Neg:
      return "-" + reg + "_bx2" + sel;
    case SrcMod::kComp:
      return "1 - " + reg + sel;
    case SrcMod::kX2:
      return reg + "_x2" + sel;
    case SrcMod::kX2Neg:
      return "-" + reg + "_x2" + sel;
    case SrcMod::kDz:
      return reg + "_dz" + sel;
    case SrcMod::kDw:
      return reg + "_dw" + sel;
  }
  return reg + sel;
}

std::string PrintFloat(float value) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return "0";  // cannot happen: 64 bytes hold any float
  return std::string(buf, end);
}

std::string PrintInstruction(const Instruction& inst) {
  const OpcodeInfo& info = Info(inst.op);
  std::string out;
  if (inst.coissue) out += '+';
  out += info.mnemonic;
  out += ShiftSuffix(inst.shift);
  if (inst.saturate) out += "_sat";
  bool first = true;
  auto sep = [&] {
    out += first ? " " : ", ";
    first = false;
  };
  if (inst.has_dst) {
    sep();
    out += PrintDstOperand(inst.dst);
  }
  for (int i = 0; i < inst.num_src && i < kMaxSources; ++i) {
    sep();
    out += PrintSrcOperand(inst.src[i], UsesXyzwSources(inst.op));
  }
  return out;
}

std::string Print(const Program& program) {
  std::string out = "ps." + std::to_string(program.version.major) + "." +
                    std::to_string(program.version.minor) + "\n";
  for (const Constant& def : program.defs) {
    out += "def c" + std::to_string(def.index);
    for (float v : def.value) out += ", " + PrintFloat(v);
    out += "\n";
  }
  for (size_t i = 0; i < program.instructions.size(); ++i) {
    if (static_cast<int>(i) == program.phase_index) out += "phase\n";
    out += PrintInstruction(program.instructions[i]) + "\n";
  }
  if (program.phase_index >= 0 &&
      static_cast<size_t>(program.phase_index) >= program.instructions.size())
    out += "phase\n";
  return out;
}

}  // namespace ps1x::ir
