#include "runtime/interpreter/post_shader.h"

#include <cmath>
#include <string>

#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/internal.h"

namespace ps1x::interp {

float FogFactor(backend::FogMode mode, float d, const backend::PostValues& v) {
  switch (mode) {
    case backend::FogMode::kLinear: {
      const float num = v.fog_end - d;
      const float den = v.fog_end - v.fog_start;
      return num / den;
    }
    case backend::FogMode::kExp: {
      const float t = v.fog_density * d;
      return float(std::exp(-double(t)));
    }
    case backend::FogMode::kExp2: {
      const float t = v.fog_density * d;
      const float t2 = t * t;
      return float(std::exp(-double(t2)));
    }
    case backend::FogMode::kFactor:
    case backend::FogMode::kOff:
      break;
  }
  return d;
}

uint8_t FogFactorCode(float f) {
  if (!(f > 0.0f)) return 0;
  return uint8_t(sem::RoundEven(std::fmin(f, 1.0f) * 255.0f));
}

std::string CheckPostShader(const Inputs& in) {
  const backend::PostShader& p = in.post;
  const backend::PostValues& v = in.post_values;
  if (!p.Valid()) return "the alpha-test function or the fog mode is not a known value";
  if (p.ReadsAlphaRef() && (v.alpha_ref < 0 || v.alpha_ref > 255))
    return "the alpha reference " + std::to_string(v.alpha_ref) + " is outside 0 to 255";
  if (p.ReadsFogParams()) {
    if (!std::isfinite(v.fog_start) || !std::isfinite(v.fog_end) || !std::isfinite(v.fog_density))
      return "the fog start, end and density must be finite";
    if (p.fog == backend::FogMode::kLinear && v.fog_start == v.fog_end)
      return "linear fog needs a fog end that differs from the fog start";
  }
  return {};
}

namespace detail {

void ApplyPostShader(const Inputs& in, size_t pixel, Float4* color, std::array<uint8_t, 4>* rgba8,
                     uint8_t* discarded) {
  if (*discarded) return;
  const backend::PostShader& p = in.post;
  if (p.fog != backend::FogMode::kOff) {
    const float d = InputAt(in, in.fog, pixel)[0];
    const int f = FogFactorCode(FogFactor(p.fog, d, in.post_values));
    for (int ch = 0; ch < 3; ++ch)
      (*rgba8)[size_t(ch)] =
          backend::FogBlend((*rgba8)[size_t(ch)], in.post_values.fog_color[size_t(ch)], f);
  }
  if (!backend::AlphaPasses(p.alpha, (*rgba8)[3], in.post_values.alpha_ref)) {
    *discarded = 1;
    *color = in.clear;
    for (int ch = 0; ch < 4; ++ch) (*rgba8)[size_t(ch)] = sem::OutputUnorm8(in.clear[size_t(ch)]);
  }
}

void ApplyPostShader(const Inputs& in, Output* out) {
  if (in.post == backend::PostShader{}) return;
  Float4 unused;  // where Options::write_color is off
  for (size_t i = 0; i < out->rgba8.size(); ++i)
    ApplyPostShader(in, i, out->color.empty() ? &unused : &out->color[i], &out->rgba8[i],
                    &out->discarded[i]);
}

}  // namespace detail
}  // namespace ps1x::interp
