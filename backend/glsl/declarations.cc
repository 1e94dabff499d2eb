#include "backend/glsl/declarations.h"

#include "backend/glsl/instructions.h"
#include "backend/glsl/operands.h"

namespace ps1x::glsl {
namespace {

const char* SamplerType(TextureType t) {
  switch (t) {
    case TextureType::k1d:
      return "sampler1D";
    case TextureType::k2d:
      return "sampler2D";
    case TextureType::k3d:
      return "sampler3D";
    case TextureType::kCube:
      return "samplerCube";
  }
  return "sampler2D";
}

std::string Vec4Literal(const std::array<float, 4>& v) {
  return "vec4(" + FloatLiteral(v[0]) + ", " + FloatLiteral(v[1]) + ", " + FloatLiteral(v[2]) +
         ", " + FloatLiteral(v[3]) + ")";
}

}  // namespace

std::string PrintDeclarations(const backend::Reflection& r) {
  std::string out;
  for (const backend::InputUse& in : r.inputs) {
    const std::string name = in.kind == backend::InputUse::Kind::kColor
                                 ? ColorInputName(in.index)
                                 : TexcoordInputName(in.index);
    out += "layout(location = " + std::to_string(in.location) + ") in vec4 " + name + ";\n";
  }
  for (const backend::StageUse& s : r.stages) {
    if (!s.sampled) continue;
    out += "layout(set = " + std::to_string(s.set) + ", binding = " + std::to_string(s.binding) +
           ") uniform " + SamplerType(s.type) + " " + SamplerName(s.stage) + ";\n";
  }
  if (r.has_uniform_block) {
    out += "layout(std140, set = " + std::to_string(r.uniform_set) +
           ", binding = " + std::to_string(r.uniform_binding) + ") uniform Ps1xUniforms {\n";
    out += "  vec4 c[8];        // c0..c7 as set by the API (clamped and quantized on load)\n";
    if (r.uniform_size == backend::kUniformSizeWithBump) {
      out += "  vec4 bumpenv[6];  // per stage: M00, M01, M10, M11\n";
      out += "  vec4 bumplum[6];  // per stage: LSCALE, LOFFSET, unused, unused\n";
    }
    out += std::string("} ") + kUniformInstance + ";\n";
  }
  out += "layout(location = " + std::to_string(r.output_location) + ") out vec4 ps1x_out;\n";
  return out;
}

std::string PrintPrologue(const LoweredProgram& l, const backend::Reflection& r,
                          NumericEmitter& num) {
  std::string out;
  for (int i = 0; i < 2; ++i)
    if (l.colors & (1u << i))
      out +=
          "  precise vec4 V" + std::to_string(i) + " = " + num.LoadColor(ColorInputName(i)) + ";\n";
  for (int i = 0; i < backend::kMaxConstants; ++i) {
    if (!(l.constants & (1u << i))) continue;
    const std::string n = std::to_string(i);
    // A def is a variable, never a GLSL constant: glslang folds constant expressions in
    // double precision from the decimal literal, so `1.0 - C` of a const C could differ from
    // the float32 operation by an ulp (and decide a quantization tie).
    if (l.defs[i])
      out += "  precise vec4 C" + n + " = " + Vec4Literal(*l.defs[i]) + ";  // def, loaded\n";
    else
      out += "  precise vec4 C" + n + " = " +
             num.LoadConstant(std::string(kUniformInstance) + ".c[" + n + "]") + ";\n";
  }
  for (int i = 0; i < 6; ++i)
    if (l.temps & (1u << i)) out += "  precise vec4 R" + std::to_string(i) + " = vec4(0.0);\n";
  for (int i = 0; i < 6; ++i)
    if (l.textures & (1u << i)) out += "  precise vec4 T" + std::to_string(i) + " = vec4(0.0);\n";
  if (r.discards) out += std::string("  bool ") + kKilledFlag + " = false;\n";
  return out;
}

std::string PrintEpilogue(const backend::Reflection& r, NumericEmitter& num) {
  std::string out;
  if (r.discards) out += std::string("  if (") + kKilledFlag + ") discard;\n";
  // The UNORM8 code is Round_even(Saturate(r0) * 255); the shader writes the float nearest
  // to code / 255 (computed without a division), which a conversion that rounds to nearest
  // turns back into the code.
  out += "  // output: r0 to RGBA8 UNORM\n";
  out += "  precise vec4 o = " + num.Saturate("R0") + ";\n";
  out += "  precise vec4 k = roundEven(o * 255.0);\n";
  out += "  precise vec4 u = " + DequantizeExpr(255.0f, "k") + ";\n";
  out += "  ps1x_out = u;\n";
  return out;
}

}  // namespace ps1x::glsl
