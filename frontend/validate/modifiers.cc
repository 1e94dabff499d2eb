// Modifier, selector and write-mask rules: instruction modifiers (§5.1, §4.4), source
// modifiers (§5.2, §4.4, §4.5, §10), selectors (§5.3, §4.5) and write masks (§5.4, §4.5).
#include <array>

#include "frontend/validate/context.h"

namespace ps1x::validate {
namespace {

using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

enum class Sel { kIdentity, kR, kG, kB, kA, kXyz, kXyw, kOther };

Sel Classify(ir::Swizzle s) {
  switch (s) {
    case ir::kSwizzleIdentity:
      return Sel::kIdentity;
    case ir::kSwizzleR:
      return Sel::kR;
    case ir::kSwizzleG:
      return Sel::kG;
    case ir::kSwizzleB:
      return Sel::kB;
    case ir::kSwizzleA:
      return Sel::kA;
    case ir::kSwizzleXyz:
      return Sel::kXyz;
    case ir::kSwizzleXyw:
      return Sel::kXyw;
    default:
      return Sel::kOther;
  }
}

// The modifier as written on a register r.
const char* ModName(SrcMod mod) {
  static constexpr const char* kNames[] = {"r",     "-r",   "r_bias", "-r_bias", "r_bx2", "-r_bx2",
                                           "1 - r", "r_x2", "-r_x2",  "r_dz",    "r_dw"};
  const auto i = static_cast<size_t>(mod);
  return i < std::size(kNames) ? kNames[i] : "?";
}

bool IsTexm(Opcode op) {
  return IsTexmPad(op) || IsTexm3x2End(op) || IsTexm3x3End(op);
}

void CheckInstructionModifiers(Context& ctx, const ir::Instruction& ins) {
  if (ir::IsTexture(ins.op)) {
    // §4.4: instruction modifiers are not allowed on texture instructions. The native
    // assembler encodes `tex_x2`, `texcrd_sat`, `texdepth_x2` when validation is skipped;
    // the validator rejects them in every version, ps.1.4 included.
    if (ins.shift != 0 || ins.saturate) {
      ctx.Error(ins.mnemonic_span, codes::kTexInstructionModifier,
                "texture instructions take no instruction modifier; remove it from " +
                    std::string(Mnemonic(ins)));
    }
    return;
  }
  const int lo = ctx.Is14() ? -3 : -1;
  const int hi = ctx.Is14() ? 3 : 2;
  if (ins.shift < lo || ins.shift > hi) {
    ctx.Error(ins.mnemonic_span, codes::kShiftVersion,
              ctx.Is14() ? "the result shift is out of range; ps.1.4 allows _x2, _x4, _x8, _d2, "
                           "_d4 and _d8"
                         : "_x8, _d4 and _d8 need ps.1.4; " + ctx.VersionName() +
                               " allows only _x2, _x4 and _d2");
  }
}

// The `_bx2` exceptions on ps.1.0-1.3 texture sources (§4.4).
void CheckTexSourceBx2(Context& ctx, const ir::Instruction& ins, const ir::SrcOperand& src) {
  const std::string m(Mnemonic(ins));
  if (ctx.version <= 11) {
    if (!IsTexm(ins.op)) {
      ctx.Error(src.span, codes::kTexSrcBx2,
                "_bx2 on a texture instruction source needs texm3x2* or texm3x3* in " +
                    ctx.VersionName() + "; remove it from " + m);
    }
    return;
  }
  // 1.2/1.3: the D9 pages exclude texreg2ar/texreg2gb (and, on one page, texbem/texbeml);
  // the DX8.1 runtime accepts all of them (§10).
  if (ins.op == Opcode::kTexreg2ar || ins.op == Opcode::kTexreg2gb || IsTexbem(ins.op)) {
    ctx.D9Rule(src.span, codes::kTexSrcBx2Documented,
               "the D3D9 documentation does not allow _bx2 on the source of " + m);
  }
}

void CheckSourceModifier(Context& ctx, const ir::Instruction& ins, int j, int& dz_count) {
  const ir::SrcOperand& src = ins.src[j];
  const SrcMod mod = src.mod;
  const std::string m(Mnemonic(ins));
  if (mod == SrcMod::kDz || mod == SrcMod::kDw) {
    const bool dz = mod == SrcMod::kDz;
    if (!(ins.op == Opcode::kTexld || (!dz && ins.op == Opcode::kTexcrd))) {
      ctx.Error(src.span, codes::kDivideModifierOpcode,
                dz ? "_dz can be used only on the source of texld"
                   : "_dw can be used only on the source of texld or texcrd");
      return;
    }
    // §4.5: `r(n)_dz` (phase 2 dependent read) and `t(n)_dw`.
    if (dz && src.reg.file != RegFile::kTemp) {
      ctx.Error(src.span, codes::kDivideModifierRegister,
                "_dz applies only to a temporary register r#; use _dw on a texture coordinate");
      return;
    }
    if (!dz && src.reg.file != RegFile::kTexture) {
      ctx.Error(src.span, codes::kDivideModifierRegister,
                "_dw applies only to a texture coordinate t#; use _dz on a temporary register");
      return;
    }
    const Sel sel = Classify(src.swizzle);
    if (dz && sel != Sel::kIdentity && sel != Sel::kXyz) {
      ctx.Error(src.span, codes::kDivideModifierSelector, "_dz needs the .xyz selector");
    } else if (!dz && sel != Sel::kXyw) {
      // §4.5 writes the form as `t(n)_dw.xyw` only; the default .xyz selector is rejected.
      ctx.Error(src.span, codes::kDivideModifierSelector,
                "_dw needs the .xyw selector, as in " + RegName(src.reg) + "_dw.xyw");
    }
    if (dz && ++dz_count == 3) {
      ctx.Error(src.span, codes::kDzCount, "_dz can be used at most twice in a shader");
    }
    return;
  }
  if (ir::IsTexture(ins.op)) {
    if (mod == SrcMod::kNone) return;
    const bool coord_src = !(ir::Info(ins.op).const_second_src() && j == 1);
    if (!ctx.Is14() && mod == SrcMod::kBx2 && coord_src) {
      CheckTexSourceBx2(ctx, ins, src);
      return;
    }
    ctx.Error(src.span, codes::kTexSrcModifier,
              "the source of " + m + " takes no " + ModName(mod) + " modifier; remove it");
    return;
  }
  if ((mod == SrcMod::kX2 || mod == SrcMod::kX2Neg) && !ctx.Is14()) {
    ctx.Error(src.span, codes::kSrcX2Version,
              "the _x2 source modifier needs ps.1.4; use _bx2 or an instruction shift instead");
    return;
  }
  if (!ctx.Is14() && j == 0 && ins.op == Opcode::kLrp && mod != SrcMod::kNone &&
      mod != SrcMod::kComp) {
    ctx.Error(src.span, codes::kLrpSrc0Modifier,
              "the first source of lrp can take only the 1 - r modifier in " + ctx.VersionName());
    return;
  }
  if (!ctx.Is14() && j == 0 && ins.op == Opcode::kCnd && mod != SrcMod::kNone) {
    ctx.Error(src.span, codes::kCndSrc0Modifier,
              "the condition r0.a of cnd cannot take a source modifier in " + ctx.VersionName());
    return;
  }
  if (ctx.Is14() && mod != SrcMod::kNone && src.reg.file == RegFile::kConst) {
    ctx.D9Rule(src.span, codes::kConstSrcModifier14,
               "the D3D9 documentation does not allow source modifiers on constants in ps.1.4");
  }
}

void CheckSelector(Context& ctx, const ir::Instruction& ins, int j,
                   std::array<int, 8>& tex_selector_user) {
  const ir::SrcOperand& src = ins.src[j];
  const Sel sel = Classify(src.swizzle);
  const std::string m(Mnemonic(ins));
  if (sel == Sel::kOther) {
    ctx.Error(src.span, codes::kSelectorUnsupported,
              "ps.1.x cannot swizzle arbitrarily; use a replicate selector (.r, .g, .b, .a) or "
              "none");
    return;
  }
  if (ir::IsTexture(ins.op)) {
    if (!ctx.Is14()) {
      if (sel != Sel::kIdentity) {
        ctx.Error(src.span, codes::kSelectorOnTexture,
                  "the sources of " + m + " take no selector in " + ctx.VersionName());
      }
      return;
    }
    // ps.1.4 texld/texcrd (§4.5, §10): t# takes .xyz (the default) or .xyw; an r# source of
    // texld takes .xyz only.
    const bool coord = src.reg.file == RegFile::kTexture;
    const bool ok = sel == Sel::kIdentity || sel == Sel::kXyz || (coord && sel == Sel::kXyw);
    if (!ok) {
      // A wrong selector under _dz/_dw was reported by the modifier check.
      if (src.mod != SrcMod::kDz && src.mod != SrcMod::kDw) {
        ctx.Error(src.span, codes::kTexldSelector,
                  coord ? "the source of " + m + " takes the .xyz or .xyw selector"
                        : "a temporary register read by texld takes only the .xyz selector");
      }
      return;
    }
    if (coord && src.reg.index < 8) {
      // §4.5: every texld/texcrd read of one t(n) uses the same .xyz or .xyw selector.
      const ir::Instruction* first_ins = nullptr;
      int& first = tex_selector_user[src.reg.index];
      if (first < 0) {
        first = static_cast<int>(&ins - ctx.program.instructions.data());
        return;
      }
      first_ins = &ctx.At(static_cast<size_t>(first));
      const bool this_xyw = sel == Sel::kXyw;
      const bool first_xyw = first_ins->src[0].swizzle == ir::kSwizzleXyw;
      if (this_xyw != first_xyw) {
        ctx.Error(src.span, codes::kTexCoordSelectorMix,
                  RegName(src.reg) + " is read here with " + (this_xyw ? ".xyw" : ".xyz") +
                      " but elsewhere with " + (first_xyw ? ".xyw" : ".xyz") +
                      "; use one selector for every read of a texture coordinate")
            .notes.push_back({first_ins->src[0].span, "the first read is here"});
      }
    }
    return;
  }
  if (sel == Sel::kXyz || sel == Sel::kXyw) {
    ctx.Error(src.span, codes::kSelectorTexOnly,
              "the .xyz and .xyw selectors are only for texld and texcrd sources");
    return;
  }
  if (ctx.Is14()) return;
  if (sel == Sel::kR || sel == Sel::kG) {
    ctx.Error(src.span, codes::kSelectorRedGreenVersion,
              "the .r and .g replicate selectors need ps.1.4; " + ctx.VersionName() +
                  " has only .a and .b");
    return;
  }
  if (sel == Sel::kB) {
    if (ctx.version == 10) {
      ctx.Error(src.span, codes::kSelectorBlueVersion,
                "the .b replicate selector needs ps.1.1 or later");
    } else if (ins.op == Opcode::kDp3 || ins.op == Opcode::kDp4) {
      ctx.Error(
          src.span, codes::kSelectorBlueDot,
          "the .b replicate selector cannot be used on " + m + " sources in " + ctx.VersionName());
    } else if (ins.dst.mask != ir::kMaskA) {
      ctx.Error(src.span, codes::kSelectorBlueMask,
                "the .b replicate selector needs the .a destination mask in " + ctx.VersionName());
    }
  }
}

void CheckWriteMask(Context& ctx, const ir::Instruction& ins) {
  if (!ins.has_dst) return;
  const ir::WriteMask mask = ins.dst.mask;
  const std::string m(Mnemonic(ins));
  if (ins.op == Opcode::kTexcrd) {
    const bool dw = ins.num_src > 0 && ins.src[0].mod == SrcMod::kDw;
    const ir::WriteMask want = dw ? ir::kMaskRg : ir::kMaskRgb;
    if (mask != want) {
      ctx.Error(ins.dst.span, codes::kTexcrdMask,
                dw ? "texcrd with a _dw source must write .rg"
                   : "texcrd must write .rgb (or .rg with a _dw source)");
    }
    return;
  }
  if (ir::IsTexture(ins.op)) {
    if (mask != ir::kMaskAll) {
      ctx.Error(ins.dst.span, codes::kTexWriteMask,
                m + " writes the whole register and takes no write mask");
    }
    return;
  }
  if (ins.op == Opcode::kBem) {
    if (mask != ir::kMaskRg) ctx.Error(ins.dst.span, codes::kBemMask, "bem must write .rg");
    return;
  }
  if (ctx.Is14()) return;
  if (mask != ir::kMaskAll && mask != ir::kMaskRgb && mask != ir::kMaskA) {
    ctx.Error(ins.dst.span, codes::kWriteMaskVersion,
              "the write mask " + MaskName(mask) + " needs ps.1.4; " + ctx.VersionName() +
                  " allows .rgba, .rgb and .a");
    return;
  }
  if (ins.op == Opcode::kDp3 && mask == ir::kMaskA) {
    ctx.Error(ins.dst.span, codes::kDp3Mask,
              "dp3 in " + ctx.VersionName() + " must write .rgb or .rgba");
  }
}

}  // namespace

void CheckModifiers(Context& ctx) {
  int dz_count = 0;
  std::array<int, 8> tex_selector_user;
  tex_selector_user.fill(-1);
  for (size_t i = 0; i < ctx.size(); ++i) {
    if (!ctx.usable[i]) continue;
    const ir::Instruction& ins = ctx.At(i);
    CheckInstructionModifiers(ctx, ins);
    for (int j = 0; j < ins.num_src; ++j) {
      CheckSourceModifier(ctx, ins, j, dz_count);
      CheckSelector(ctx, ins, j, tex_selector_user);
    }
    CheckWriteMask(ctx, ins);
  }
}

}  // namespace ps1x::validate
