// The conversions between the public NumericProfile and the libraries' NumericModel. Both
// embedding libraries use them (Compile's result, the power toolkit's), so they form a small
// static library of their own that each one links: a shared build's libps1x_compile.so and
// libps1x.so then each hold a hidden copy, and a static build links one.
#include "ps1x/ps1x_compile.h"
#include "runtime/api/internal.h"

namespace ps1x::api {

NumericProfile ToPublic(const NumericModel& m) {
  NumericProfile p;
  p.name = m.name;
  p.clamp_range = m.clamp_range;
  p.range_min = m.range_min;
  p.range_max = m.range_max;
  p.scale = m.scale;
  p.rounding = static_cast<RoundingMode>(m.rounding);
  p.quantize_register_writes = m.quantize_register_writes;
  p.quantize_constants = m.quantize_constants;
  p.quantize_color_inputs = m.quantize_color_inputs;
  p.quantize_texture_fetches = m.quantize_texture_fetches;
  p.quantize_texcoords = m.quantize_texcoords;
  p.quirk_coissued_cnd_selects_src1 = m.quirk_coissued_cnd_selects_src1;
  p.quirk_texbeml_clamp_luminance = m.quirk_texbeml_clamp_luminance;
  return p;
}

NumericModel FromPublic(const NumericProfile& p) {
  NumericModel m;
  m.name = p.name;
  m.clamp_range = p.clamp_range;
  m.range_min = p.range_min;
  m.range_max = p.range_max;
  m.scale = p.scale;
  m.rounding = static_cast<Rounding>(p.rounding);
  m.quantize_register_writes = p.quantize_register_writes;
  m.quantize_constants = p.quantize_constants;
  m.quantize_color_inputs = p.quantize_color_inputs;
  m.quantize_texture_fetches = p.quantize_texture_fetches;
  m.quantize_texcoords = p.quantize_texcoords;
  m.quirk_coissued_cnd_selects_src1 = p.quirk_coissued_cnd_selects_src1;
  m.quirk_texbeml_clamp_luminance = p.quirk_texbeml_clamp_luminance;
  return m;
}

}  // namespace ps1x::api
