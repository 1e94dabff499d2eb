// The GLSL 450 writer: a valid ir::Program, a NumericModel and a sampler variant to a Vulkan
// GLSL fragment shader that evaluates exactly the float32 operations of the reference
// interpreter (frontend/semantics/semantics.h), plus the Reflection of what it uses.
//
// Each ps.1.x instruction becomes one commented block (the comment is the instruction in the
// IR printer's canonical text). Register variables keep stable names: R0..R5, T0..T3 (ps.1.0-1.3
// texture registers), V0/V1 (loaded colours), C0..C7 (loaded constants).
//
// Generate() runs three steps: Check (reject what cannot be generated, with a diagnostic),
// Lower (issue groups for co-issued pairs, folded `def` constants, register use) and Print.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "backend/reflection.h"
#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/semantics/value_analysis.h"

namespace ps1x::glsl {

/// The traced variant: the same shader plus stores of its registers, after every
/// instruction, into the trace buffer (backend/reflection.h kTraceBinding), made only by the
/// fragment whose gl_FragCoord.xy is (x + 0.5, y + 0.5). The arithmetic is unchanged, so the
/// traced draw produces the same image. Needs the device feature fragmentStoresAndAtomics.
struct TraceOptions {
  uint32_t x = 0;
  uint32_t y = 0;
};

struct Options {
  NumericModel model;
  backend::SamplerVariant variant;
  /// Where the resources are bound (one backend::CheckLayout accepts).
  backend::Layout layout = {};
  /// The alpha test and fog after the shader (backend::CheckPostShader accepts them).
  backend::PostShader post = {};
  std::optional<TraceOptions> trace = std::nullopt;
  /// Drop the steps of a register write's Store (range clamp, quantization) that provably
  /// cannot change the value (frontend/semantics/value_analysis.h). Off: every write is
  /// the model's whole Store, the literal form of semantics.h.
  bool optimize = true;
  /// c# values known when the shader is compiled (the API's SetPixelShaderConstant values of
  /// a scene): each set one that the program does not `def` is compiled in as a `def` would be
  /// (loaded: clamped and quantized), so the shader does not read it from the uniform block
  /// and the value analysis knows it exactly. The draw must set the same values.
  std::array<std::optional<std::array<float, 4>>, 8> constants{};
  /// What the draw states of its textures and inputs (sem::DrawFacts). The value analysis
  /// assumes them: a fetch from a stage with a known range keeps only the clamp sides that
  /// range needs. Each known input the shader reads is compiled in (v# loaded, t# as given)
  /// and is no shader input: the reflection leaves it out and the draw binds no varying for
  /// it. The draw must have the same textures and input values.
  sem::DrawFacts facts{};
};

struct Output {
  std::string glsl;
  backend::Reflection reflection;
};

/// Translates `program`. Errors (E30xx) are added to `diags` and nullopt is returned.
std::optional<Output> Generate(const ir::Program& program, const Options& options,
                               Diagnostics& diags);

}  // namespace ps1x::glsl
