#include "backend/glsl/instructions.h"

#include "backend/glsl/operands.h"
#include "backend/glsl/trace.h"
#include "frontend/ir/printer.h"
#include "frontend/semantics/code_domain.h"
#include "frontend/semantics/semantics.h"
#include "frontend/support/check.h"

namespace ps1x::glsl {
namespace {

using ir::Opcode;

// The zero and sign tests of semantics.h, where a denormal counts as zero (kMinNormal): the
// same branch on a device that flushes denormals and on one that keeps them.
std::string MinNormal() {
  return FloatLiteral(sem::kMinNormal);
}
std::string IsZero(const std::string& x) {
  return "(abs(" + x + ") < " + MinNormal() + ")";
}

// ((a.x * b.x) + (a.y * b.y)) + (a.z * b.z): semantics.h Dp3, for vec3/vec4 variables.
std::string Dp3(const std::string& a, const std::string& b) {
  return "((" + a + ".x * " + b + ".x) + (" + a + ".y * " + b + ".y)) + (" + a + ".z * " + b +
         ".z)";
}

std::string Dp4(const std::string& a, const std::string& b) {
  return "(" + Dp3(a, b) + ") + (" + a + ".w * " + b + ".w)";
}

std::string Uniform(const char* member, int index) {
  return std::string(kUniformInstance) + "." + member + "[" + std::to_string(index) + "]";
}

struct Printer {
  const ir::Program& program;
  const LoweredProgram& lowered;
  const backend::SamplerVariant& variant;
  NumericEmitter& num;
  const int version;
  const TraceWriter* trace;
  std::string out;

  void Line(const std::string& text, int indent = 2) {
    out.append(size_t(indent) * 2, ' ');
    out += text;
    out += '\n';
  }

  // A source operand as an expression; held in `name` first when the instruction reads its
  // components more than once.
  // `codes`: the operand's codes (SourceCodeExpr for scale `codes`) instead of its value.
  std::string Source(const ir::SrcOperand& src, const std::string& name, bool reused,
                     const std::string* codes = nullptr) {
    std::string e = codes ? SourceCodeExpr(src, version, *codes) : SourceExpr(src, version);
    if (!reused || !SourceNeedsTemporary(src)) return e;
    Line("precise vec4 " + name + " = " + e + ";");
    return name;
  }

  // A texture source S (always held, its components are read separately).
  std::string TextureSource(const ir::SrcOperand& src) {
    Line("precise vec4 s = " + SourceExpr(src, version) + ";");
    return "s";
  }

  // The result pipeline of every register write: shift, _sat, Store (semantics.h).
  void Pipeline(const ir::Instruction& inst, const std::string& r) {
    if (inst.shift != 0)
      Line(r + " = " + r + " * " + FloatLiteral(sem::ShiftFactor(inst.shift)) + ";");
    if (inst.saturate) Line(r + " = " + num.Saturate(r) + ";");
    const size_t i = size_t(&inst - program.instructions.data());
    // Only the helpers a write calls are emitted, so the whole Store is asked for only when
    // there is no plan.
    std::string stored;
    if (i < lowered.stores.size()) {
      const sem::StorePlan plan = lowered.stores[i];
      stored = num.StoreSteps(r, plan.clamp, plan.quantize);
      if (std::string why = num.OmittedSteps(plan.clamp, plan.quantize); !why.empty())
        Line("// " + why);
    } else {
      stored = num.Store(r);
    }
    if (stored != r) Line(r + " = " + stored + ";");
  }

  // mov, add and sub: the same expression of values or of codes (`src` gives either).
  template <typename Src>
  static std::string Copy(Opcode op, Src& src) {
    if (op == Opcode::kMov) return src(0);
    return "(" + src(0) + (op == Opcode::kAdd ? " + " : " - ") + src(1) + ")";
  }

  // ps.1.0-1.3 quirk: a co-issued cnd writing colour only selects src1.
  bool CndSelectsSrc1(const ir::Instruction& inst) {
    const bool quirk = num.model().quirk_coissued_cnd_selects_src1 && version < 14 &&
                       inst.coissue && !(inst.dst.mask & ir::kMaskA);
    if (quirk) Line("// co-issued cnd without alpha: selects src1 (quirk)");
    return quirk;
  }

  const sem::StorePlan* PlanOf(const ir::Instruction& inst) const {
    const size_t i = size_t(&inst - program.instructions.data());
    return i < lowered.stores.size() ? &lowered.stores[i] : nullptr;
  }

  bool OnCodes(const ir::Instruction& inst) const {
    const sem::StorePlan* plan = PlanOf(inst);
    return plan && plan->codes;
  }

  // The write of `r` (values, or codes when the instruction ran on codes); where the shader
  // keeps codes, the register's twin too (a register value is then always a grid value).
  void Commit(const ir::Instruction& inst, const std::string& r) {
    const std::string mask = MaskSuffix(inst.dst.mask);
    const std::string reg = RegisterName(inst.dst.reg, version);
    if (OnCodes(inst)) {
      // The value in a precise variable of its own first: glslang does not carry `precise`
      // into an expression assigned to some components of a variable, and a device could then
      // turn fma(k, hi, k * lo) into k * (hi + lo).
      Line("Q" + reg + mask + " = " + r + mask + ";");
      Line("precise vec4 " + r + "v = " + num.ValueOf(r) + ";");
      Line(reg + mask + " = " + r + "v" + mask + ";");
      return;
    }
    Line(reg + mask + " = " + r + mask + ";");
    if (lowered.codes) Line("Q" + reg + mask + " = " + num.CodeOf(r) + mask + ";");
  }

  // Arithmetic `inst` on integer codes (frontend/semantics/code_domain.h) into `precise vec4
  // r`: whole numbers (exact in float32) and, for the products, one multiply by the float
  // nearest to 1/S before the rounding; then _sat and the range clamp as bounds of codes.
  void ArithCodes(const ir::Instruction& inst, const std::string& r, const std::string& p) {
    const float scale = num.model().scale;
    const std::string S = FloatLiteral(scale);
    const std::string inv = FloatLiteral(float(1.0 / double(scale)));
    auto src = [&](int i, bool reused = false) {
      return Source(inst.src[size_t(i)], p + std::to_string(i), reused, &S);
    };
    const bool whole = sem::CodeResultIsWhole(inst.op);
    std::string e;
    switch (inst.op) {
      case Opcode::kMov:
      case Opcode::kAdd:
      case Opcode::kSub:
        e = Copy(inst.op, src);
        break;
      case Opcode::kMul:
        e = "((" + src(0) + " * " + src(1) + ") * " + inv + ")";
        break;
      case Opcode::kMad:
        e = "(((" + src(0) + " * " + src(1) + ") + (" + src(2) + " * " + S + ")) * " + inv + ")";
        break;
      case Opcode::kLrp: {
        std::string f = src(0, true);
        e = "(((" + f + " * " + src(1) + ") + ((" + S + " - " + f + ") * " + src(2) + ")) * " +
            inv + ")";
        break;
      }
      case Opcode::kDp3:
      case Opcode::kDp4: {
        std::string a = src(0, true), b = src(1, true);
        e = "vec4((" + (inst.op == Opcode::kDp3 ? Dp3(a, b) : Dp4(a, b)) + ") * " + inv + ")";
        break;
      }
      case Opcode::kCnd:
        if (CndSelectsSrc1(inst)) {
          e = src(1);
        } else {
          std::string a = src(0);
          e = "mix(" + src(2) + ", " + src(1) + ", greaterThan(" + a + ", vec4(" +
              FloatLiteral(scale / 2) + ")))";
        }
        break;
      case Opcode::kCmp: {
        std::string a = src(0);
        e = "mix(" + src(2) + ", " + src(1) + ", greaterThan(" + a + ", vec4(-0.5)))";
        break;
      }
      default:
        PS1X_UNREACHABLE("an instruction that does not run on codes");
    }
    Line(whole ? "// on codes: whole numbers, exact" : "// on codes: N / " + S + ", never a tie");
    Line("precise vec4 " + r + " = " + e + ";");
    if (inst.shift != 0)
      Line(r + " = " + r + " * " + FloatLiteral(sem::ShiftFactor(inst.shift)) + ";");
    if (!whole) Line(r + " = roundEven(" + r + ");");
    if (inst.saturate) Line(r + " = min(max(" + r + ", vec4(0.0)), vec4(" + S + "));");
    const sem::StorePlan* plan = PlanOf(inst);
    if (std::string why = num.OmittedSteps(plan->clamp, !whole); !why.empty()) Line("// " + why);
    // The range clamp, each side only where the value can pass it.
    if (plan->clamp && num.model().clamp_range) {
      std::string c = r;
      if (plan->clamp_below)
        c = "max(" + c + ", vec4(" + FloatLiteral(num.model().range_min * scale) + "))";
      if (plan->clamp_above)
        c = "min(" + c + ", vec4(" + FloatLiteral(num.model().range_max * scale) + "))";
      if (c != r) Line(r + " = " + c + ";");
    }
  }

  // Computes arithmetic `inst` into `precise vec4 r`, source temporaries named `p`0..2.
  void Arith(const ir::Instruction& inst, const std::string& r, const std::string& p) {
    auto src = [&](int i, bool reused = false) {
      return Source(inst.src[i], p + std::to_string(i), reused);
    };
    std::string e;
    switch (inst.op) {
      case Opcode::kMov:
      case Opcode::kAdd:
      case Opcode::kSub:
        e = Copy(inst.op, src);
        break;
      case Opcode::kMul:
        e = "(" + src(0) + " * " + src(1) + ")";
        break;
      case Opcode::kMad:
        e = "((" + src(0) + " * " + src(1) + ") + " + src(2) + ")";
        break;
      case Opcode::kLrp: {
        std::string f = src(0, true);
        e = "((" + f + " * " + src(1) + ") + ((1.0 - " + f + ") * " + src(2) + "))";
        break;
      }
      case Opcode::kDp3: {
        std::string a = src(0, true), b = src(1, true);
        e = "vec4(" + Dp3(a, b) + ")";
        break;
      }
      case Opcode::kDp4: {
        std::string a = src(0, true), b = src(1, true);
        e = "vec4(" + Dp4(a, b) + ")";
        break;
      }
      case Opcode::kCnd: {
        if (CndSelectsSrc1(inst)) {
          e = src(1);
        } else {
          std::string a = src(0);
          e = "mix(" + src(2) + ", " + src(1) + ", greaterThan(" + a + ", vec4(0.5)))";
        }
        break;
      }
      case Opcode::kCmp: {
        std::string a = src(0);
        e = "mix(" + src(2) + ", " + src(1) + ", greaterThan(" + a + ", vec4(-" + MinNormal() +
            ")))";
        break;
      }
      case Opcode::kBem: {
        std::string a = src(0, true), b = src(1, true);
        const std::string m = p + "m";
        Line("precise vec4 " + m + " = " + Uniform("bumpenv", inst.dst.reg.index) + ";");
        e = "vec4(" + a + ".x + ((" + m + ".x * " + b + ".x) + (" + m + ".z * " + b + ".y)), " + a +
            ".y + ((" + m + ".y * " + b + ".x) + (" + m + ".w * " + b + ".y)), 0.0, 0.0)";
        break;
      }
      case Opcode::kNop:
      case Opcode::kTexcoord:
      case Opcode::kTexkill:
      case Opcode::kTex:
      case Opcode::kTexbem:
      case Opcode::kTexbeml:
      case Opcode::kTexreg2ar:
      case Opcode::kTexreg2gb:
      case Opcode::kTexm3x2pad:
      case Opcode::kTexm3x2tex:
      case Opcode::kTexm3x3pad:
      case Opcode::kTexm3x3tex:
      case Opcode::kTexm3x3spec:
      case Opcode::kTexm3x3vspec:
      case Opcode::kTexreg2rgb:
      case Opcode::kTexdp3tex:
      case Opcode::kTexm3x2depth:
      case Opcode::kTexdp3:
      case Opcode::kTexm3x3:
      case Opcode::kTexcrd:
      case Opcode::kTexld:
      case Opcode::kTexdepth:
        PS1X_UNREACHABLE("not an arithmetic instruction");
    }
    Line("precise vec4 " + r + " = " + e + ";");
    Pipeline(inst, r);
  }

  // textureLod of stage `s` at vec4 variable `c`, using the components its dimension reads.
  // A denormal coordinate component is sampled as 0 (semantics.h SampleCoordinate), so a
  // device that flushes denormals and one that keeps them address the same texel.
  std::string Sample(int s, const std::string& c) {
    std::string coord =
        "mix(" + c + ", vec4(0.0), lessThan(abs(" + c + "), vec4(" + MinNormal() + ")))";
    switch (variant.type[s]) {
      case TextureType::k1d:
        coord += ".x";
        break;
      case TextureType::k2d:
        coord += ".xy";
        break;
      case TextureType::k3d:
      case TextureType::kCube:
        coord += ".xyz";
        break;
    }
    return num.Fetched("textureLod(" + SamplerName(s) + ", " + coord + ", 0.0)");
  }

  // `precise vec4 c` = TC(m), divided by its projection component where ps.1.0-1.3 projects.
  void ProjectedCoord(int m) {
    Line("precise vec4 c = " + TexcoordInputName(m) + ";");
    const uint8_t k = variant.projected[m];
    if (k == 0 || variant.type[m] == TextureType::kCube) return;
    const std::string q = std::string("c.") + "xyzw"[k - 1];
    Line("precise float q = " + q + ";");
    Line("c.xyz = " + IsZero("q") + " ? vec3(1.0) : (c.xyz / vec3(q));");
  }

  void WriteTexture(const ir::Instruction& inst, const std::string& r) {
    Pipeline(inst, r);
    Commit(inst, r);
  }

  std::string PadName(int index) { return "P" + std::to_string(index); }

  void Legacy(const ir::Instruction& inst) {
    const int m = inst.dst.reg.index;
    const std::string tc = TexcoordInputName(m);
    switch (inst.op) {
      case Opcode::kTex:
        ProjectedCoord(m);
        Line("precise vec4 r = " + Sample(m, "c") + ";");
        WriteTexture(inst, "r");
        return;
      case Opcode::kTexcoord:
        Line("precise vec4 r = vec4(" + num.Saturate(tc) + ".xyz, 1.0);");
        if (std::string v = num.TexcoordValue("r"); v != "r") Line("r = " + v + ";");
        WriteTexture(inst, "r");
        return;
      case Opcode::kTexkill:
        Line("if (any(lessThanEqual(" + tc + ".xyz, vec3(-" + MinNormal() + ")))) " + kKilledFlag +
             " = true;");
        return;
      case Opcode::kTexbem:
      case Opcode::kTexbeml: {
        std::string s = TextureSource(inst.src[0]);
        ProjectedCoord(m);
        Line("precise vec4 m = " + Uniform("bumpenv", m) + ";");
        Line("precise vec4 b = vec4(c.x + ((m.x * " + s + ".x) + (m.z * " + s +
             ".y)), c.y + ((m.y * " + s + ".x) + (m.w * " + s + ".y)), 0.0, 1.0);");
        Line("precise vec4 r = " + Sample(m, "b") + ";");
        if (inst.op == Opcode::kTexbeml) {
          Line("precise vec4 l = " + Uniform("bumplum", m) + ";");
          Line("precise float L = (" + s + ".z * l.x) + l.y;");
          if (num.model().quirk_texbeml_clamp_luminance)
            Line("L = " + num.SaturateScalar("L") + ";");
          Line("r = r * L;");
        }
        WriteTexture(inst, "r");
        return;
      }
      case Opcode::kTexreg2ar:
      case Opcode::kTexreg2gb:
      case Opcode::kTexreg2rgb: {
        std::string s = TextureSource(inst.src[0]);
        const std::string uvw = inst.op == Opcode::kTexreg2ar ? s + ".w, " + s + ".x, 0.0"
                                : inst.op == Opcode::kTexreg2gb
                                    ? s + ".y, " + s + ".z, 0.0"
                                    : s + ".x, " + s + ".y, " + s + ".z";
        Line("precise vec4 c = vec4(" + uvw + ", 1.0);");
        Line("precise vec4 r = " + Sample(m, "c") + ";");
        WriteTexture(inst, "r");
        return;
      }
      case Opcode::kTexm3x2pad:
      case Opcode::kTexm3x3pad: {
        // P<m> (declared by Group) lives on for the terminator; the register is not written.
        std::string s = TextureSource(inst.src[0]);
        Line(PadName(m) + " = " + Dp3(tc, s) + ";");
        return;
      }
      case Opcode::kTexm3x2tex:
      case Opcode::kTexm3x2depth:
      case Opcode::kTexm3x3tex:
      case Opcode::kTexm3x3:
      case Opcode::kTexm3x3spec:
      case Opcode::kTexm3x3vspec:
      case Opcode::kTexdp3:
      case Opcode::kTexdp3tex:
        Dependent(inst, m, tc);
        return;
      case Opcode::kNop:
      case Opcode::kMov:
      case Opcode::kAdd:
      case Opcode::kSub:
      case Opcode::kMad:
      case Opcode::kMul:
      case Opcode::kDp3:
      case Opcode::kDp4:
      case Opcode::kLrp:
      case Opcode::kCnd:
      case Opcode::kCmp:
      case Opcode::kBem:
      case Opcode::kTexcrd:
      case Opcode::kTexld:
      case Opcode::kTexdepth:
        PS1X_UNREACHABLE("not a ps.1.0-1.3 texture instruction");
    }
  }

  // The texture instructions that end in a dot product with TC(m) (semantics.h).
  void Dependent(const ir::Instruction& inst, int m, const std::string& tc) {
    std::string s = TextureSource(inst.src[0]);
    Line("precise float d = " + Dp3(tc, s) + ";");
    switch (inst.op) {
      case Opcode::kTexm3x2tex:
        Line("precise vec4 c = vec4(" + PadName(m - 1) + ", d, 0.0, 1.0);");
        Line("precise vec4 r = " + Sample(m, "c") + ";");
        WriteTexture(inst, "r");
        return;
      case Opcode::kTexm3x2depth:
        Line("precise float z = " + IsZero("d") +
             " ? 1.0 : " + num.SaturateScalar("(" + PadName(m - 1) + " / d)") + ";");
        Line("gl_FragDepth = z < " + MinNormal() + " ? 0.0 : z;");
        return;
      case Opcode::kTexm3x3tex:
        Line("precise vec4 c = vec4(" + PadName(m - 2) + ", " + PadName(m - 1) + ", d, 1.0);");
        Line("precise vec4 r = " + Sample(m, "c") + ";");
        WriteTexture(inst, "r");
        return;
      case Opcode::kTexm3x3:
        Line("precise vec4 r = vec4(" + PadName(m - 2) + ", " + PadName(m - 1) + ", d, 1.0);");
        WriteTexture(inst, "r");
        return;
      case Opcode::kTexm3x3spec:
      case Opcode::kTexm3x3vspec: {
        Line("precise vec3 n = vec3(" + PadName(m - 2) + ", " + PadName(m - 1) + ", d);");
        if (inst.op == Opcode::kTexm3x3spec)
          Line("precise vec3 e = " + SourceExpr(inst.src[1], version) + ".xyz;");
        else
          Line("precise vec3 e = vec3(" + TexcoordInputName(m - 2) + ".w, " +
               TexcoordInputName(m - 1) + ".w, " + tc + ".w);");
        Line("precise float ne = " + Dp3("n", "e") + ";");
        Line("precise float nn = " + Dp3("n", "n") + ";");
        Line("precise float k = (nn >= " + MinNormal() + ") ? ((2.0 * ne) / nn) : 0.0;");
        Line("precise vec4 c = vec4((k * n) - e, 1.0);");
        Line("precise vec4 r = " + Sample(m, "c") + ";");
        WriteTexture(inst, "r");
        return;
      }
      case Opcode::kTexdp3:
        Line("precise vec4 r = vec4(d);");
        WriteTexture(inst, "r");
        return;
      case Opcode::kTexdp3tex:
        Line("precise vec4 c = vec4(d, 0.0, 0.0, 1.0);");
        Line("precise vec4 r = " + Sample(m, "c") + ";");
        WriteTexture(inst, "r");
        return;
      case Opcode::kNop:
      case Opcode::kMov:
      case Opcode::kAdd:
      case Opcode::kSub:
      case Opcode::kMad:
      case Opcode::kMul:
      case Opcode::kDp3:
      case Opcode::kDp4:
      case Opcode::kLrp:
      case Opcode::kCnd:
      case Opcode::kCmp:
      case Opcode::kBem:
      case Opcode::kTexcoord:
      case Opcode::kTexkill:
      case Opcode::kTex:
      case Opcode::kTexbem:
      case Opcode::kTexbeml:
      case Opcode::kTexreg2ar:
      case Opcode::kTexreg2gb:
      case Opcode::kTexm3x2pad:
      case Opcode::kTexm3x3pad:
      case Opcode::kTexreg2rgb:
      case Opcode::kTexcrd:
      case Opcode::kTexld:
      case Opcode::kTexdepth:
        PS1X_UNREACHABLE("not a dependent texture instruction");
    }
  }

  void Ps14(const ir::Instruction& inst) {
    const int m = inst.dst.reg.index;
    switch (inst.op) {
      case Opcode::kTexld:
      case Opcode::kTexcrd: {
        const ir::SrcOperand& src = inst.src[0];
        Line("precise vec4 v = " + SourceExpr(src, version) + ";");
        if (src.mod == ir::SrcMod::kDz || src.mod == ir::SrcMod::kDw) {
          Line(std::string("precise float d = v.") + (src.mod == ir::SrcMod::kDz ? "z" : "w") +
               ";");
          Line("v.xy = " + IsZero("d") + " ? vec2(1.0) : (v.xy / vec2(d));");
        }
        if (inst.op == Opcode::kTexld) {
          Line("precise vec4 r = " + Sample(m, "v") + ";");
        } else {
          Line("precise vec4 r = " + num.TexcoordValue("v") + ";");
        }
        WriteTexture(inst, "r");
        return;
      }
      case Opcode::kTexkill:
        Line("if (any(lessThanEqual(" + RegisterName(inst.dst.reg, version) + ".xyz, vec3(-" +
             MinNormal() + ")))) " + kKilledFlag + " = true;");
        return;
      case Opcode::kTexdepth: {
        const std::string r = RegisterName(inst.dst.reg, version);
        Line("precise float z = " + IsZero(r + ".y") +
             " ? 1.0 : " + num.SaturateScalar("(" + r + ".x / " + r + ".y)") + ";");
        Line("gl_FragDepth = z < " + MinNormal() + " ? 0.0 : z;");
        return;
      }
      case Opcode::kNop:
      case Opcode::kMov:
      case Opcode::kAdd:
      case Opcode::kSub:
      case Opcode::kMad:
      case Opcode::kMul:
      case Opcode::kDp3:
      case Opcode::kDp4:
      case Opcode::kLrp:
      case Opcode::kCnd:
      case Opcode::kCmp:
      case Opcode::kBem:
      case Opcode::kTexcoord:
      case Opcode::kTex:
      case Opcode::kTexbem:
      case Opcode::kTexbeml:
      case Opcode::kTexreg2ar:
      case Opcode::kTexreg2gb:
      case Opcode::kTexm3x2pad:
      case Opcode::kTexm3x2tex:
      case Opcode::kTexm3x3pad:
      case Opcode::kTexm3x3tex:
      case Opcode::kTexm3x3spec:
      case Opcode::kTexm3x3vspec:
      case Opcode::kTexreg2rgb:
      case Opcode::kTexdp3tex:
      case Opcode::kTexm3x2depth:
      case Opcode::kTexdp3:
      case Opcode::kTexm3x3:
        PS1X_UNREACHABLE("not a ps.1.4 texture instruction");
    }
  }

  void Group(const IssueGroup& g) {
    for (size_t k = 0; k < g.count; ++k)
      Line("// " + ir::PrintInstruction(program.instructions[g.first + k]), 1);
    const ir::Instruction& first = program.instructions[g.first];
    if (first.op == Opcode::kNop) return;
    if (version < 14 && ir::Info(first.op).is_texm_pad())
      Line("precise float " + PadName(first.dst.reg.index) + ";", 1);
    Line("{", 1);
    if (ir::IsTexture(first.op)) {
      version < 14 ? Legacy(first) : Ps14(first);
    } else {
      // Both halves of a pair are computed from the registers before the pair, then written.
      static const char* kResult[2] = {"ra", "rb"};
      static const char* kPrefix[2] = {"a", "b"};
      for (size_t k = 0; k < g.count; ++k) {
        const ir::Instruction& inst = program.instructions[g.first + k];
        OnCodes(inst) ? ArithCodes(inst, kResult[k], kPrefix[k])
                      : Arith(inst, kResult[k], kPrefix[k]);
      }
      for (size_t k = 0; k < g.count; ++k) Commit(program.instructions[g.first + k], kResult[k]);
    }
    Line("}", 1);
  }

  void Run() {
    for (const IssueGroup& g : lowered.groups) {
      if (program.phase_index >= 0 && g.first == size_t(program.phase_index)) Line("// phase", 1);
      Group(g);
      if (trace) out += trace->AfterGroup(g);
    }
  }
};

}  // namespace

std::string PrintInstructions(const ir::Program& program, const LoweredProgram& lowered,
                              const backend::SamplerVariant& variant, NumericEmitter& numeric,
                              const TraceWriter* trace) {
  Printer p{program, lowered, variant, numeric, program.version.code(), trace, {}};
  p.Run();
  return p.out;
}

}  // namespace ps1x::glsl
