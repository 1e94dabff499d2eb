#include "backend/glsl/operands.h"

#include "frontend/support/check.h"

namespace ps1x::glsl {

std::string RegisterName(ir::Register reg, int version_code) {
  const std::string n = std::to_string(reg.index);
  switch (reg.file) {
    case ir::RegFile::kTemp:
      return "R" + n;
    case ir::RegFile::kInput:
      return "V" + n;
    case ir::RegFile::kConst:
      return "C" + n;
    case ir::RegFile::kTexture:
      // ps.1.4: t# are read-only coordinate iterators; earlier versions: registers.
      return version_code >= 14 ? TexcoordInputName(reg.index) : "T" + n;
  }
  PS1X_UNREACHABLE("unknown register file");
}

std::string TexcoordInputName(int n) {
  return "ps1x_tc" + std::to_string(n);
}
std::string ColorInputName(int n) {
  return "ps1x_v" + std::to_string(n);
}
std::string SamplerName(int s) {
  return "ps1x_s" + std::to_string(s);
}

std::string SwizzleSuffix(ir::Swizzle swizzle) {
  if (swizzle == ir::kSwizzleIdentity) return "";
  std::string s = ".";
  for (int ch = 0; ch < 4; ++ch) s += "xyzw"[ir::SwizzleComponent(swizzle, ch)];
  return s;
}

std::string MaskSuffix(ir::WriteMask mask) {
  if ((mask & ir::kMaskAll) == ir::kMaskAll) return "";
  std::string s = ".";
  for (int ch = 0; ch < 4; ++ch)
    if (mask & (1u << ch)) s += "xyzw"[ch];
  return s;
}

std::string SourceExpr(const ir::SrcOperand& src, int version_code) {
  const std::string x = RegisterName(src.reg, version_code) + SwizzleSuffix(src.swizzle);
  switch (src.mod) {
    case ir::SrcMod::kNone:
    case ir::SrcMod::kDz:
    case ir::SrcMod::kDw:
      return x;
    case ir::SrcMod::kNeg:
      return "(-" + x + ")";
    case ir::SrcMod::kBias:
      return "(" + x + " - 0.5)";
    case ir::SrcMod::kBiasNeg:
      return "(-(" + x + " - 0.5))";
    case ir::SrcMod::kBx2:
      return "(2.0 * (" + x + " - 0.5))";
    case ir::SrcMod::kBx2Neg:
      return "(-(2.0 * (" + x + " - 0.5)))";
    case ir::SrcMod::kComp:
      return "(1.0 - " + x + ")";
    case ir::SrcMod::kX2:
      return "(2.0 * " + x + ")";
    case ir::SrcMod::kX2Neg:
      return "(-(2.0 * " + x + "))";
  }
  PS1X_UNREACHABLE("unknown source modifier");
}

std::string SourceCodeExpr(const ir::SrcOperand& src, int version_code, const std::string& scale) {
  const std::string k = "Q" + RegisterName(src.reg, version_code) + SwizzleSuffix(src.swizzle);
  switch (src.mod) {
    case ir::SrcMod::kNone:
      return k;
    case ir::SrcMod::kNeg:
      return "(-" + k + ")";
    case ir::SrcMod::kBx2:
      return "((2.0 * " + k + ") - " + scale + ")";
    case ir::SrcMod::kBx2Neg:
      return "(-((2.0 * " + k + ") - " + scale + "))";
    case ir::SrcMod::kComp:
      return "(" + scale + " - " + k + ")";
    case ir::SrcMod::kX2:
      return "(2.0 * " + k + ")";
    case ir::SrcMod::kX2Neg:
      return "(-(2.0 * " + k + "))";
    case ir::SrcMod::kBias:
    case ir::SrcMod::kBiasNeg:
    case ir::SrcMod::kDz:
    case ir::SrcMod::kDw:
      break;
  }
  PS1X_UNREACHABLE("a source modifier without a code form");
}

bool SourceNeedsTemporary(const ir::SrcOperand& src) {
  return src.swizzle != ir::kSwizzleIdentity ||
         (src.mod != ir::SrcMod::kNone && src.mod != ir::SrcMod::kDz && src.mod != ir::SrcMod::kDw);
}

}  // namespace ps1x::glsl
