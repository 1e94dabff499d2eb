#include "runtime/texture/fetch_range.h"

#include <algorithm>
#include <cmath>

#include "frontend/semantics/semantics.h"

namespace ps1x::tex {

sem::DrawFacts::Range SampledRange(const TexelFormat* format, const SamplerState& sampler) {
  sem::DrawFacts::Range unknown;
  float lo = 0.0f, hi = 1.0f;
  bool maybe_nan = false;
  if (format) {
    if (*format == TexelFormat::kRgba32f) return unknown;
    for (int i = 0; i < ComponentCount(*format); ++i)
      if (ComponentRange(*format, i).min < 0) lo = -1.0f;
    for (AddressMode mode : sampler.address) {
      if (mode != AddressMode::kBorder) continue;
      for (float c : sampler.border) {
        if (!std::isfinite(c)) return unknown;
        lo = std::min(lo, c);
        hi = std::max(hi, c);
      }
    }
    if (sampler.filter != Filter::kPoint) {
      constexpr float kMargin = 0x1p-20f;
      lo -= kMargin;
      hi += kMargin;
      maybe_nan = true;
    }
  }
  return {lo, hi, maybe_nan};
}

sem::DrawFacts::Range SampledRange(const StageState& stage) {
  return SampledRange(stage.texture ? &stage.texture->format : nullptr, stage.sampler);
}

sem::DrawFacts::Range FetchRange(const TexelFormat* format, const SamplerState& sampler,
                                 const NumericModel& model) {
  sem::DrawFacts::Range r = SampledRange(format, sampler);
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) return r;
  if (model.quantize_texture_fetches && model.quantizes()) {
    r.lo = sem::Quantize(r.lo, model);
    r.hi = sem::Quantize(r.hi, model);
  }
  return r;
}

sem::DrawFacts::Range FetchRange(const StageState& stage, const NumericModel& model) {
  return FetchRange(stage.texture ? &stage.texture->format : nullptr, stage.sampler, model);
}

void SetFetchFacts(const StageArray& stages, const NumericModel& model, sem::DrawFacts* facts) {
  for (size_t i = 0; i < facts->fetch.size() && i < stages.size(); ++i)
    facts->fetch[i] = FetchRange(stages[i], model);
}

}  // namespace ps1x::tex
