#include "backend/glsl/declarations.h"

#include <cmath>

#include "backend/glsl/instructions.h"
#include "backend/glsl/operands.h"
#include "backend/glsl/post_shader.h"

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

// The instance of the block holding c0..c7: the push-constant block is named kUniformInstance
// when it also holds bump data (there is then no uniform block).
const char* ConstantInstance(const backend::Reflection& r) {
  return r.constants_in_push && r.push_size != backend::kUniformSizeWithBump ? kPushInstance
                                                                             : kUniformInstance;
}

std::string Vec4Literal(const std::array<float, 4>& v) {
  return "vec4(" + FloatLiteral(v[0]) + ", " + FloatLiteral(v[1]) + ", " + FloatLiteral(v[2]) +
         ", " + FloatLiteral(v[3]) + ")";
}

}  // namespace

std::string PrintLayoutComment(const backend::Layout& l) {
  if (l == backend::Layout{})
    return "// Bindings: v0, v1 at locations 0, 1; t# at 2 + #; stage s at set 0, binding s;\n"
           "// uniforms at set 0, binding 8; r0 to location 0.\n";
  auto slot = [](const backend::Slot& s) {
    return "(" + std::to_string(s.set) + ", " + std::to_string(s.binding) + ")";
  };
  std::string out = "// Bindings: v0, v1 at locations " + std::to_string(l.input_base) + ", " +
                    std::to_string(l.input_base + 1) + "; t# at " +
                    std::to_string(l.input_base + 2) + " + #" +
                    (l.flat_colors ? "; v0, v1 flat" : "") + ";\n// stages 0-5 at (set, binding)";
  for (const backend::Slot& s : l.textures) out += " " + slot(s);
  out += ";\n// ";
  if (l.push_constants)
    out += "c0-c7 push constants at offset " + std::to_string(l.push_offset) +
           (l.bump_in_push_constants ? ", bump data after them"
                                     : "; bump data in the uniforms at " + slot(l.uniforms));
  else
    out += "uniforms at " + slot(l.uniforms);
  const char* output = l.output == backend::OutputConversion::kUnorm8     ? "RGBA8 UNORM"
                       : l.output == backend::OutputConversion::kSaturate ? "saturated"
                                                                          : "unconverted";
  return out + "; r0 " + output + " to location 0.\n";
}

std::string PrintDeclarations(const backend::Reflection& r) {
  std::string out;
  for (const backend::InputUse& in : r.inputs) {
    const std::string name = in.kind == backend::InputUse::Kind::kColor
                                 ? ColorInputName(in.index)
                                 : TexcoordInputName(in.index);
    out += "layout(location = " + std::to_string(in.location) + ") " + (in.flat ? "flat " : "") +
           "in vec4 " + name + ";\n";
  }
  if (r.post.modes.fog != backend::FogMode::kOff)
    out += "layout(location = " + std::to_string(r.post.fog_location) + ") in vec4 " + kFogInput +
           ";  // the fog input (x)\n";
  for (const backend::StageUse& s : r.stages) {
    if (!s.sampled) continue;
    out += "layout(set = " + std::to_string(s.set) + ", binding = " + std::to_string(s.binding) +
           ") uniform " + SamplerType(s.type) + " " + SamplerName(s.stage) + ";\n";
  }
  if (r.has_push_constants) {
    // std430 push-constant layout: the vec4 arrays have a 16-byte stride, as in std140.
    const bool bump = r.push_size == backend::kUniformSizeWithBump;
    out += "layout(push_constant, std430) uniform Ps1xPushConstants {\n";
    out += "  layout(offset = " + std::to_string(r.push_offset) +
           ") vec4 c[8];  // c0..c7 as set by the API (clamped and quantized on load)\n";
    if (bump) {
      out += "  vec4 bumpenv[6];  // per stage: M00, M01, M10, M11\n";
      out += "  vec4 bumplum[6];  // per stage: LSCALE, LOFFSET, unused, unused\n";
    }
    // The block holding the bump data is the one the instructions name kUniformInstance.
    out += std::string("} ") + (bump ? kUniformInstance : kPushInstance) + ";\n";
  }
  if (r.has_uniform_block) {
    out += "layout(std140, set = " + std::to_string(r.uniform_set) +
           ", binding = " + std::to_string(r.uniform_binding) + ") uniform Ps1xUniforms {\n";
    const uint32_t base = r.BaseUniformSize();
    if (base != 0 && base != backend::kUniformSizeBumpOnly)
      out += "  vec4 c[8];        // c0..c7 as set by the API (clamped and quantized on load)\n";
    if (base != 0 && base != backend::kUniformSizeConstantsOnly) {
      out += "  vec4 bumpenv[6];  // per stage: M00, M01, M10, M11\n";
      out += "  vec4 bumplum[6];  // per stage: LSCALE, LOFFSET, unused, unused\n";
    }
    out += PrintPostShaderUniforms(r);
    out += std::string("} ") + UniformBlockInstance(r) + ";\n";
  }
  out += "layout(location = " + std::to_string(r.output_location) + ") out vec4 ps1x_out;\n";
  return out;
}

std::string PrintPrologue(const LoweredProgram& l, const backend::Reflection& r,
                          NumericEmitter& num) {
  std::string out;
  if (l.codes)
    out += "  // QX: the codes of X (grid value X = code / " + FloatLiteral(num.model().scale) +
           "), for the instructions that run on codes\n";
  for (int i = 0; i < 6; ++i)
    if (const auto& t = l.known_texcoords[size_t(i)])
      out += "  precise vec4 " + TexcoordInputName(i) + " = " + Vec4Literal(*t) +
             ";  // known when compiled\n";
  for (int i = 0; i < 2; ++i) {
    if (!(l.colors & (1u << i))) continue;
    const std::string n = std::to_string(i);
    if (const auto& v = l.known_colors[size_t(i)]) {
      // Like a def: a variable holding the loaded value, its codes exact.
      out +=
          "  precise vec4 V" + n + " = " + Vec4Literal(*v) + ";  // known when compiled, loaded\n";
      // The codes of a value the analysis finds on the grid (whether or not the model
      // quantizes colours, it may then run on codes).
      if (l.codes) {
        std::array<float, 4> k;
        for (int c = 0; c < 4; ++c)
          k[size_t(c)] = float(std::nearbyint(double((*v)[size_t(c)]) * num.model().scale));
        out += "  precise vec4 QV" + n + " = " + Vec4Literal(k) + ";\n";
      }
      continue;
    }
    if (l.codes && num.model().quantize_color_inputs) {
      // The same operations as the loaded colour, its code kept.
      out += "  precise vec4 QV" + n + " = " + num.CodeOf(num.Saturate(ColorInputName(i))) +
             ";\n  precise vec4 V" + n + " = " + num.ValueOf("QV" + n) + ";\n";
    } else {
      out += "  precise vec4 V" + n + " = " + num.LoadColor(ColorInputName(i)) + ";\n";
    }
  }
  for (int i = 0; i < backend::kMaxConstants; ++i) {
    if (!(l.constants & (1u << i))) continue;
    const std::string n = std::to_string(i);
    // A def is a variable, never a GLSL constant: glslang folds constant expressions in
    // double precision from the decimal literal, so `1.0 - C` of a const C could differ from
    // the float32 operation by an ulp (and decide a quantization tie).
    if (l.defs[i])
      out += "  precise vec4 C" + n + " = " + Vec4Literal(*l.defs[i]) +
             (l.specialized & (1u << i) ? ";  // known when compiled, loaded\n"
                                        : ";  // def, loaded\n");
    else
      out += "  precise vec4 C" + n + " = " +
             num.LoadConstant(std::string(ConstantInstance(r)) + ".c[" + n + "]") + ";\n";
    // A def's value is known, so are its codes (used when the analysis finds it on the grid,
    // whether or not the model quantizes constants).
    if (!l.codes || (!l.defs[i] && !num.model().quantize_constants)) continue;
    if (l.defs[i]) {
      std::array<float, 4> k;
      for (int c = 0; c < 4; ++c)
        k[size_t(c)] = float(std::nearbyint(double((*l.defs[i])[size_t(c)]) * num.model().scale));
      out += "  precise vec4 QC" + n + " = " + Vec4Literal(k) + ";\n";
    } else {
      out += "  precise vec4 QC" + n + " = " + num.CodeOf("C" + n) + ";\n";
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (!(l.temps & (1u << i))) continue;
    out += "  precise vec4 R" + std::to_string(i) + " = vec4(0.0);\n";
    if (l.codes) out += "  precise vec4 QR" + std::to_string(i) + " = vec4(0.0);\n";
  }
  for (int i = 0; i < 6; ++i) {
    if (!(l.textures & (1u << i))) continue;
    out += "  precise vec4 T" + std::to_string(i) + " = vec4(0.0);\n";
    if (l.codes) out += "  precise vec4 QT" + std::to_string(i) + " = vec4(0.0);\n";
  }
  if (r.discards) out += std::string("  bool ") + kKilledFlag + " = false;\n";
  return out;
}

std::string PrintEpilogue(const backend::Reflection& r, NumericEmitter& num, bool output_on_grid,
                          bool* defines_code) {
  std::string out;
  if (r.discards) out += std::string("  if (") + kKilledFlag + ") discard;\n";
  *defines_code = r.output == backend::OutputConversion::kUnorm8;
  const bool post =
      r.post.modes.fog != backend::FogMode::kOff || r.post.modes.alpha != backend::AlphaFunc::kOff;
  if (r.output == backend::OutputConversion::kUnorm8 && output_on_grid && !post) {
    // Saturate(r0) of a grid value is Dequantize(code), the value written below (semantics.h
    // OUTPUT): the conversion turns it into its code as it is.
    *defines_code = false;
    out += "  // output: r0 to RGBA8 UNORM (r0 is on the 8-bit grid)\n";
    out += "  precise vec4 o = " + num.Saturate("R0") + ";\n";
    out += "  ps1x_out = o;\n";
    return out;
  }
  switch (r.output) {
    case backend::OutputConversion::kUnorm8:
      // The UNORM8 code is Round_even(Saturate(r0) * 255); the shader writes the float nearest
      // to code / 255 (computed without a division), which a conversion that rounds to nearest
      // turns back into the code.
      out += "  // output: r0 to RGBA8 UNORM\n";
      out += "  precise vec4 o = " + num.Saturate("R0") + ";\n";
      out += "  precise vec4 k = roundEven(o * 255.0);\n";
      out += PrintFog(r, "k");
      out += PrintAlphaTest(r, "k.a");
      out += "  precise vec4 u = " + DequantizeExpr(255.0f, "k") + ";\n";
      out += "  ps1x_out = u;\n";
      break;
    case backend::OutputConversion::kSaturate:
      // The target's own conversion (sRGB encoding, UNORM of any width) rounds.
      out += "  // output: Saturate(r0), rounded by the target's conversion\n";
      out += "  precise vec4 o = " + num.Saturate("R0") + ";\n";
      if (r.post.modes.alpha != backend::AlphaFunc::kOff) {
        out += "  precise float ps1x_ak = roundEven(o.a * 255.0);\n";
        out += PrintAlphaTest(r, "ps1x_ak");
      }
      out += "  ps1x_out = o;\n";
      break;
    case backend::OutputConversion::kNone:
      out += "  // output: r0 as it is (a float target)\n";
      if (r.post.modes.alpha != backend::AlphaFunc::kOff) {
        out += "  precise vec4 ps1x_ao = " + num.Saturate("R0") + ";\n";
        out += "  precise float ps1x_ak = roundEven(ps1x_ao.a * 255.0);\n";
        out += PrintAlphaTest(r, "ps1x_ak");
      }
      out += "  ps1x_out = R0;\n";
      break;
  }
  return out;
}

}  // namespace ps1x::glsl
