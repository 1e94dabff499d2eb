#include "frontend/validate/context.h"

namespace ps1x::validate {

using ir::Opcode;

Context::Context(const ir::Program& p, const ValidateOptions& o, Diagnostics& d)
    : program(p), options(o), diags(d), version(p.version.code()) {
  usable.reserve(p.instructions.size());
  for (const ir::Instruction& ins : p.instructions) {
    const ir::OpcodeInfo& info = ir::Info(ins.op);
    usable.push_back(version >= info.min_version && version <= info.max_version);
  }
}

Diagnostic& Context::Error(Span span, uint16_t code, std::string message) {
  return diags.AddError(span, code, std::move(message));
}

Diagnostic& Context::D9Rule(Span span, uint16_t code, std::string message) {
  if (options.strict_d9) return diags.AddError(span, code, std::move(message));
  return diags.AddWarning(span, code, std::move(message));
}

std::string Context::VersionName() const {
  return "ps." + std::to_string(version / 10) + "." + std::to_string(version % 10);
}

std::string RegName(ir::Register reg) {
  static constexpr char kPrefix[] = {'r', 'v', 'c', 't'};
  return kPrefix[static_cast<int>(reg.file) & 3] + std::to_string(reg.index);
}

std::string ComponentNames(ir::WriteMask mask) {
  std::string s;
  for (int c = 0; c < 4; ++c)
    if (mask & (1 << c)) s += "rgba"[c];
  return s;
}

std::string MaskName(ir::WriteMask mask) {
  if (mask == ir::kMaskAll) return "";
  return "." + ComponentNames(mask);
}

int RegisterCount(ir::RegFile file, int version) {
  const bool v14 = version == 14;
  switch (file) {
    case ir::RegFile::kConst:
      return 8;
    case ir::RegFile::kTemp:
      return v14 ? 6 : 2;
    case ir::RegFile::kTexture:
      return v14 ? 6 : 4;
    case ir::RegFile::kInput:
      return 2;
  }
  return 0;
}

ir::WriteMask WrittenMask(const ir::Instruction& ins) {
  if (!ins.has_dst) return 0;
  switch (ins.op) {
    case Opcode::kTexkill:
    case Opcode::kTexdepth:
      return 0;
    case Opcode::kTexcrd:
      return ins.dst.mask;
    default:
      break;
  }
  // Texture instructions write the whole register (§2.3: "texture-address ops always write
  // all four channels"); texld's only legal mask is the full one.
  if (ir::IsTexture(ins.op)) return ir::kMaskAll;
  return ins.dst.mask;
}

ir::WriteMask ThroughSwizzle(ir::Swizzle s, ir::WriteMask channels) {
  ir::WriteMask m = 0;
  for (int ch = 0; ch < 4; ++ch)
    if (channels & (1 << ch)) m |= 1 << ir::SwizzleComponent(s, ch);
  return m;
}

ir::WriteMask ReadMask(const ir::Instruction& ins, int j) {
  ir::WriteMask channels = 0;
  switch (ins.op) {
    case Opcode::kDp3:
      channels = ir::kMaskRgb;
      break;
    case Opcode::kDp4:
      channels = ir::kMaskAll;
      break;
    case Opcode::kBem:
      channels = ir::kMaskRg;
      break;
    case Opcode::kTexld:
      // The coordinates are xyz; _dz divides by z, _dw (t# only) reads x, y, w (§4.5).
      channels = ir::kMaskRgb;
      break;
    case Opcode::kTexcrd:
      channels = ir::kMaskRgb;
      break;
    default:
      // ps.1.0-1.3 texture instructions read their whole source register (it was written as
      // a whole by an earlier texture instruction).
      channels = ir::IsTexture(ins.op) ? ir::kMaskAll : ins.dst.mask;
      break;
  }
  return ThroughSwizzle(ins.src[j].swizzle, channels);
}

bool IsTexmPad(Opcode op) {
  return op == Opcode::kTexm3x2pad || op == Opcode::kTexm3x3pad;
}

bool IsTexm3x2End(Opcode op) {
  return op == Opcode::kTexm3x2tex || op == Opcode::kTexm3x2depth;
}

bool IsTexm3x3End(Opcode op) {
  return op == Opcode::kTexm3x3tex || op == Opcode::kTexm3x3 || op == Opcode::kTexm3x3spec ||
         op == Opcode::kTexm3x3vspec;
}

bool IsTexbem(Opcode op) {
  return op == Opcode::kTexbem || op == Opcode::kTexbeml;
}

bool IsNegating(ir::SrcMod mod) {
  return mod == ir::SrcMod::kNeg || mod == ir::SrcMod::kBiasNeg || mod == ir::SrcMod::kBx2Neg ||
         mod == ir::SrcMod::kX2Neg;
}

std::string_view Mnemonic(const ir::Instruction& ins) {
  return ir::Info(ins.op).mnemonic;
}

}  // namespace ps1x::validate
