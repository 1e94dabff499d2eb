// What a draw's texture stages let the value analysis assume of their fetches
// (sem::DrawFacts::fetch), derived from each stage's format, filter and border: one rule for
// the reference interpreter's plan and for the GLSL the scene runner compiles.
#pragma once

#include "frontend/semantics/numeric_model.h"
#include "frontend/semantics/value_analysis.h"
#include "runtime/texture/texture.h"

namespace ps1x::tex {

/// What a lookup in `stage` can return before the fetch's quantization: a fixed-point format
/// decodes to [0, 1] (unsigned channels) or [-1, 1] (a signed one), an unbound stage reads
/// (0, 0, 0, 1), a border axis adds its colour. A linear filter's weighted sums may round
/// beyond the texels' range by an ULP or two, so its range widens by 2^-20 (far more), and it
/// may return NaN: at an infinite or NaN coordinate its weights are NaN. rgba32f and a border
/// colour that is not finite bound nothing (the range is unknown).
/// tests/interpreter/fetch_range_test.cc checks these claims on random lookups of every kind.
sem::DrawFacts::Range SampledRange(const StageState& stage);
/// The same for a stage whose texture has `format` (null: no texture) and `sampler`.
sem::DrawFacts::Range SampledRange(const TexelFormat* format, const SamplerState& sampler);

/// What a fetch from `stage` returns under `model`: SampledRange, and for a quantized fetch
/// the Quantize of its ends (Quantize is monotone).
sem::DrawFacts::Range FetchRange(const StageState& stage, const NumericModel& model);
sem::DrawFacts::Range FetchRange(const TexelFormat* format, const SamplerState& sampler,
                                 const NumericModel& model);

/// FetchRange of every stage (the `fetch` part of sem::DrawFacts).
void SetFetchFacts(const StageArray& stages, const NumericModel& model, sem::DrawFacts* facts);

}  // namespace ps1x::tex
