#include "frontend/validate/context.h"

#include "frontend/ir/analysis.h"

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
  // Texture instructions write the whole register (§2.3: "texture-address ops always write
  // all four channels"); texld's only legal mask is the full one.
  return ir::WrittenMask(ins);
}

ir::WriteMask ThroughSwizzle(ir::Swizzle s, ir::WriteMask channels) {
  return ir::ThroughSwizzle(s, channels);
}

ir::WriteMask ReadMask(const ir::Instruction& ins, int j) {
  // texld reads the xyz of its coordinates; _dz divides by z, _dw (t# only) reads x, y, w
  // (§4.5). ps.1.0-1.3 texture instructions read their whole source register (it was
  // written as a whole by an earlier texture instruction).
  return ir::SourceReadMask(ins, j);
}

bool IsTexmPad(Opcode op) {
  return ir::Info(op).is_texm_pad();
}

bool IsTexm3x2End(Opcode op) {
  return ir::Info(op).texm == ir::TexmRole::kEnd3x2;
}

bool IsTexm3x3End(Opcode op) {
  return ir::Info(op).texm == ir::TexmRole::kEnd3x3;
}

bool IsTexbem(Opcode op) {
  return ir::IsTexture(op) && ir::Info(op).bump_matrix();
}

bool IsNegating(ir::SrcMod mod) {
  return mod == ir::SrcMod::kNeg || mod == ir::SrcMod::kBiasNeg || mod == ir::SrcMod::kBx2Neg ||
         mod == ir::SrcMod::kX2Neg;
}

std::string_view Mnemonic(const ir::Instruction& ins) {
  return ir::Info(ins.op).mnemonic;
}

}  // namespace ps1x::validate
