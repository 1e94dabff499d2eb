// Per-instruction register rules: opcode availability (§4.1), register files and index ranges
// (§2.1), which register types each operand takes (§2.3, §4.3-§4.5), read ports (§2.2), and
// the fixed operands of cnd/cmp in ps.1.0-1.3 (§4.3).
#include <array>

#include "frontend/validate/context.h"

namespace ps1x::validate {
namespace {

using ir::Opcode;
using ir::RegFile;

std::string VersionRange(const ir::OpcodeInfo& info) {
  auto name = [](int v) { return "ps." + std::to_string(v / 10) + "." + std::to_string(v % 10); };
  if (info.min_version == info.max_version) return name(info.min_version) + " only";
  return name(info.min_version) + " to " + name(info.max_version);
}

void CheckOpcode(Context& ctx, size_t i) {
  const ir::Instruction& ins = ctx.At(i);
  const ir::OpcodeInfo& info = ir::Info(ins.op);
  std::string msg = std::string(info.mnemonic) + " is not available in " + ctx.VersionName() +
                    "; it exists in " + VersionRange(info);
  // The 1.4 texture instructions replaced two 1.0-1.3 ones with the same opcode number.
  if (ins.op == Opcode::kTex) msg += ", use texld instead";
  if (ins.op == Opcode::kTexld) msg += ", use tex instead";
  if (ins.op == Opcode::kTexcoord) msg += ", use texcrd instead";
  if (ins.op == Opcode::kTexcrd) msg += ", use texcoord instead";
  ctx.Error(ins.mnemonic_span, codes::kOpcodeVersion, std::move(msg));
}

// Returns false when the register does not exist, so the caller skips its other checks.
bool CheckIndex(Context& ctx, ir::Register reg, Span span) {
  const int count = RegisterCount(reg.file, ctx.version);
  if (reg.index < count) return true;
  ir::Register last{reg.file, static_cast<uint8_t>(count - 1)};
  ctx.Error(span, codes::kRegisterIndex,
            "register " + RegName(reg) + " does not exist in " + ctx.VersionName() +
                ", which has " + RegName({reg.file, 0}) + " to " + RegName(last));
  return false;
}

void CheckDestination(Context& ctx, const ir::Instruction& ins) {
  const ir::DstOperand& dst = ins.dst;
  const RegFile file = dst.reg.file;
  const std::string name = RegName(dst.reg);
  const std::string_view m = Mnemonic(ins);
  if (ins.op == Opcode::kTexkill) {
    // texkill's operand is encoded as a destination but only read: 1.0-1.3 t# (the
    // coordinate set), 1.4 t# or r# (§4.4, §4.5).
    if (file == RegFile::kTexture || (ctx.Is14() && file == RegFile::kTemp)) return;
    ctx.Error(dst.span, codes::kTexDstRegister,
              ctx.Is14() ? "texkill takes a texture coordinate t# or a temporary register r#"
                         : "texkill takes a texture register t#");
    return;
  }
  if (file == RegFile::kConst || file == RegFile::kInput) {
    ctx.Error(dst.span, codes::kReadOnlyDestination, name + " is read-only and cannot be written");
    return;
  }
  if (ctx.Is14() && file == RegFile::kTexture) {
    ctx.Error(dst.span, codes::kTexCoordWrite14,
              name +
                  " is a read-only texture coordinate in ps.1.4; write a temporary register "
                  "r# instead");
    return;
  }
  if (ir::IsTexture(ins.op)) {
    if (!ctx.Is14() && file != RegFile::kTexture) {
      ctx.Error(dst.span, codes::kTexDstRegister,
                "the destination of " + std::string(m) + " must be a texture register t#");
      return;
    }
    if (ins.op == Opcode::kTexdepth && !(file == RegFile::kTemp && dst.reg.index == 5)) {
      ctx.Error(dst.span, codes::kTexdepthRegister, "texdepth works only on r5");
    }
    return;
  }
  if (ctx.version == 10 && file == RegFile::kTexture) {
    ctx.Error(dst.span, codes::kTexArithDst10,
              "ps.1.0 arithmetic instructions cannot write texture registers; write a temporary "
              "register r# instead");
  }
}

void CheckSourceFiles(Context& ctx, size_t i) {
  const ir::Instruction& ins = ctx.At(i);
  const std::string m(Mnemonic(ins));
  for (int j = 0; j < ins.num_src; ++j) {
    const ir::SrcOperand& src = ins.src[j];
    const RegFile file = src.reg.file;
    if (ir::IsTexture(ins.op)) {
      if (!ctx.Is14()) {
        // §4.4: every source is a t(n); texm3x3spec's second source is the eye vector c#.
        const bool want_const = ir::Info(ins.op).const_second_src() && j == 1;
        if (want_const && file != RegFile::kConst) {
          ctx.Error(src.span, codes::kTexSrcRegister,
                    "the second source of texm3x3spec must be a constant register c#");
        } else if (!want_const && file != RegFile::kTexture) {
          ctx.Error(src.span, codes::kTexSrcRegister,
                    "the source of " + m + " must be a texture register t#");
        }
        continue;
      }
      if (ins.op == Opcode::kTexcrd && file != RegFile::kTexture) {
        ctx.Error(src.span, codes::kTexSrcRegister,
                  "texcrd reads only texture coordinate registers t#");
      } else if (ins.op == Opcode::kTexld && file != RegFile::kTexture) {
        if (file != RegFile::kTemp) {
          ctx.Error(src.span, codes::kTexSrcRegister,
                    "texld reads coordinates from a texture coordinate t# or, in phase 2, a "
                    "temporary register r#");
        } else if (ctx.program.PhaseOf(i) == 1) {
          ctx.Error(src.span, codes::kTexldRegSourcePhase1,
                    "texld can read a temporary register only in phase 2; use a texture "
                    "coordinate t# here or move the instruction after the phase marker");
        }
      }
      continue;
    }
    if (ins.op == Opcode::kBem) {
      // §4.3/§10: src0 is r# or c#, src1 is r#.
      if (j == 0 && file != RegFile::kTemp && file != RegFile::kConst) {
        ctx.Error(src.span, codes::kBemSrcRegister,
                  "the first source of bem must be a temporary r# or a constant c#");
        continue;
      }
      if (j == 1 && file != RegFile::kTemp) {
        ctx.Error(src.span, codes::kBemSrcRegister,
                  "the second source of bem must be a temporary register r#");
        continue;
      }
    }
    if (ctx.Is14() && file == RegFile::kTexture) {
      ctx.Error(src.span, codes::kTexCoordRead14,
                "ps.1.4 arithmetic instructions cannot read " + RegName(src.reg) +
                    "; load it into a temporary register with texcrd or texld first");
    } else if (ctx.Is14() && file == RegFile::kInput && ctx.program.PhaseOf(i) == 1) {
      ctx.Error(src.span, codes::kInputInPhase1,
                RegName(src.reg) +
                    " cannot be read in phase 1 of a ps.1.4 shader; move this instruction after "
                    "the phase marker");
    }
  }
}

// §2.2: different registers of one type among the sources (the same register twice uses one
// port).
int PortLimit(RegFile file, int version) {
  switch (file) {
    case RegFile::kConst:
      return 2;
    case RegFile::kTemp:
      return version == 14 ? 3 : 2;
    case RegFile::kTexture: {
      static constexpr int kT[] = {1, 2, 3, 3, 1};
      return kT[version - 10];
    }
    case RegFile::kInput:
      return version == 10 ? 1 : 2;
  }
  return 0;
}

const char* FileLetter(RegFile file) {
  static constexpr const char* kNames[] = {"r#", "v#", "c#", "t#"};
  return kNames[static_cast<int>(file) & 3];
}

void CheckReadPorts(Context& ctx, const ir::Instruction& ins) {
  std::array<std::array<bool, 256>, 4> seen{};
  std::array<int, 4> count{};
  for (int j = 0; j < ins.num_src; ++j) {
    const ir::Register reg = ins.src[j].reg;
    const int f = static_cast<int>(reg.file) & 3;
    if (seen[f][reg.index]) continue;
    seen[f][reg.index] = true;
    const int limit = PortLimit(reg.file, ctx.version);
    if (++count[f] == limit + 1) {
      ctx.Error(ins.src[j].span, codes::kReadPorts,
                "an instruction in " + ctx.VersionName() + " can read " + std::to_string(limit) +
                    " different " + FileLetter(reg.file) +
                    (limit > 1 ? " registers" : " register") + " at most, and " + RegName(reg) +
                    " is one too many");
    }
  }
}

void CheckCndCmp(Context& ctx, const ir::Instruction& ins) {
  if (ctx.Is14()) return;
  if (ins.op == Opcode::kCnd) {
    const ir::SrcOperand& s0 = ins.src[0];
    // §4.3: in 1.0-1.3 the condition is always r0.a (swizzle .aaaa).
    if (!(s0.reg == ir::Register{RegFile::kTemp, 0}) || s0.swizzle != ir::kSwizzleA) {
      ctx.Error(s0.span, codes::kCndSrc0,
                "the condition of cnd must be r0.a in " + ctx.VersionName());
    }
  }
  if (ins.op == Opcode::kCmp) {
    // §4.3/§8.3: in 1.2/1.3 the destination may not be any of the source registers.
    for (int j = 0; j < ins.num_src; ++j) {
      if (ins.src[j].reg == ins.dst.reg) {
        ctx.Error(ins.src[j].span, codes::kCmpDstAlias,
                  "cmp in " + ctx.VersionName() + " cannot read its own destination " +
                      RegName(ins.dst.reg) + "; write the result to another register");
        break;
      }
    }
  }
}

}  // namespace

void CheckRegisters(Context& ctx) {
  // `def c8, ...` names a constant that does not exist, like any other c8.
  for (const ir::Constant& def : ctx.program.defs)
    CheckIndex(ctx, {RegFile::kConst, def.index}, def.span);
  for (size_t i = 0; i < ctx.size(); ++i) {
    const ir::Instruction& ins = ctx.At(i);
    if (!ctx.usable[i]) {
      CheckOpcode(ctx, i);
      continue;
    }
    bool ok = true;
    if (ins.has_dst) ok &= CheckIndex(ctx, ins.dst.reg, ins.dst.span);
    for (int j = 0; j < ins.num_src; ++j) ok &= CheckIndex(ctx, ins.src[j].reg, ins.src[j].span);
    if (ins.has_dst) CheckDestination(ctx, ins);
    CheckSourceFiles(ctx, i);
    CheckReadPorts(ctx, ins);
    if (ok) CheckCndCmp(ctx, ins);
  }
}

}  // namespace ps1x::validate
