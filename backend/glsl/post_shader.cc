#include "backend/glsl/post_shader.h"

#include "backend/glsl/instructions.h"

namespace ps1x::glsl {
namespace {

const char* Comparison(backend::AlphaFunc f) {
  switch (f) {
    case backend::AlphaFunc::kLess:
      return "<";
    case backend::AlphaFunc::kEqual:
      return "==";
    case backend::AlphaFunc::kLessEqual:
      return "<=";
    case backend::AlphaFunc::kGreater:
      return ">";
    case backend::AlphaFunc::kNotEqual:
      return "!=";
    case backend::AlphaFunc::kGreaterEqual:
      return ">=";
    default:
      return "";
  }
}

}  // namespace

const char* UniformBlockInstance(const backend::Reflection& r) {
  return r.has_push_constants && r.push_size == backend::kUniformSizeWithBump ? "ps1x_uf"
                                                                              : kUniformInstance;
}

std::string PrintPostShaderUniforms(const backend::Reflection& r) {
  const backend::PostShader& p = r.post.modes;
  std::string out;
  if (p.ReadsAlphaRef()) out += "  vec4 alpharef;     // ALPHAREF (0..255), 0, 0, 0\n";
  if (p.fog != backend::FogMode::kOff)
    out += "  vec4 fogcolor;     // FOGCOLOR's R, G, B codes (0..255), 0\n";
  if (p.ReadsFogParams()) out += "  vec4 fogparams;    // FOGSTART, FOGEND, FOGDENSITY, 0\n";
  return out;
}

std::string PrintFog(const backend::Reflection& r, const std::string& k) {
  const backend::FogMode mode = r.post.modes.fog;
  if (mode == backend::FogMode::kOff) return {};
  const std::string u = UniformBlockInstance(r);
  const std::string start = u + ".fogparams.x", end = u + ".fogparams.y",
                    density = u + ".fogparams.z";
  std::string out = "  // fog (" + std::string(backend::FogModeName(mode)) + "): ";
  std::string f;
  switch (mode) {
    case backend::FogMode::kLinear:
      out += "f = (FOGEND - d) / (FOGEND - FOGSTART)";
      f = "(" + end + " - ps1x_fd) / (" + end + " - " + start + ")";
      break;
    case backend::FogMode::kExp:
      out += "f = exp(-FOGDENSITY * d)";
      f = "exp(-ps1x_ft)";
      break;
    case backend::FogMode::kExp2:
      out += "f = exp(-(FOGDENSITY * d)^2)";
      f = "exp(-ps1x_ft2)";
      break;
    default:
      out += "f = d";
      f = "ps1x_fd";
      break;
  }
  out += " of the fog input d; its code\n";
  out +=
      "  // F = roundEven(255 * clamp(f, 0, 1)); rgb = (rgb F + FOGCOLOR (255 - F) + 127) / 255\n";
  out += "  precise float ps1x_fd = " + std::string(kFogInput) + ".x;\n";
  if (mode == backend::FogMode::kExp || mode == backend::FogMode::kExp2)
    out += "  precise float ps1x_ft = " + density + " * ps1x_fd;\n";
  if (mode == backend::FogMode::kExp2) out += "  precise float ps1x_ft2 = ps1x_ft * ps1x_ft;\n";
  out += "  precise float ps1x_f = " + f + ";\n";
  out += "  precise float ps1x_fq = ps1x_f > 0.0 ? roundEven(min(ps1x_f, 1.0) * 255.0) : 0.0;\n";
  out += "  uint ps1x_fk = uint(ps1x_fq);\n";
  out += "  " + k + ".rgb = vec3((uvec3(" + k + ".rgb) * ps1x_fk + uvec3(" + u +
         ".fogcolor.rgb) * (255u - ps1x_fk) + 127u) / 255u);\n";
  return out;
}

std::string PrintAlphaTest(const backend::Reflection& r, const std::string& alpha) {
  const backend::AlphaFunc f = r.post.modes.alpha;
  if (f == backend::AlphaFunc::kOff) return {};
  const std::string name(backend::AlphaFuncName(f));
  if (f == backend::AlphaFunc::kAlways) return "  // alpha test (always): every pixel passes\n";
  if (f == backend::AlphaFunc::kNever)
    return "  // alpha test (never): no pixel passes\n  discard;\n";
  return "  // alpha test (" + name + "): the pixel survives when its alpha code " + Comparison(f) +
         " ALPHAREF\n  if (!(" + alpha + " " + Comparison(f) + " " + UniformBlockInstance(r) +
         ".alpharef.x)) discard;\n";
}

}  // namespace ps1x::glsl
