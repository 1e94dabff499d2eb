// GLSL for the NumericModel: the value pipeline of frontend/semantics/semantics.h (Store,
// LoadConstant, LoadColor, Fetched, TexcoordValue, Saturate) as GLSL expressions and the
// helper functions they call. Only the helpers a shader calls are emitted, and a step the
// model disables emits nothing (in `float` a register write is a plain assignment).
#pragma once

#include <string>
#include <string_view>

#include "frontend/semantics/numeric_model.h"

namespace ps1x::glsl {

/// A GLSL float literal that reads back as exactly `value` (finite values only):
/// `0.5`, `-1.0`, `0.00392156886`, `1e-05`, `-0.0`.
std::string FloatLiteral(float value);

/// `k` (a vec4 of codes Round(x * scale)) turned back into values without a division:
/// `(k * hi) + (k * lo)` (semantics.h Dequantize), or `k * step` when the step is a power of
/// two.
std::string DequantizeExpr(float scale, std::string_view k);
/// One line describing DequantizeExpr's form, for the helper's comment.
std::string DequantizeComment(float scale);

/// Builds the expressions of one shader and remembers which helper functions they use.
class NumericEmitter {
 public:
  /// With `fuse`, a quantization whose input lies within the register range turns its codes
  /// back into values with one fma where that is exact (sem::ExactHiProductLimit);
  /// otherwise, and always without `fuse`, with DequantizeExpr's two products.
  NumericEmitter(const NumericModel& model, bool fuse = true);

  /// Register write: Quantize(RangeClamp(x)) as far as the model enables each part.
  std::string Store(std::string_view vec4_expr);
  /// A register write with only the steps that can change the value (sem::StorePlan).
  std::string StoreSteps(std::string_view vec4_expr, bool clamp, bool quantize);
  /// Why StoreSteps leaves out a step the model enables, as a one-line comment text; empty
  /// when it leaves out none.
  std::string OmittedSteps(bool clamp, bool quantize) const;
  /// c#: Clamp(c, -1, 1), then Quantize when the model quantizes constants.
  std::string LoadConstant(std::string_view vec4_expr);
  /// v#: Saturate(v), then Quantize when the model quantizes colour inputs.
  std::string LoadColor(std::string_view vec4_expr);
  /// A sampled texel: Quantize when the model quantizes texture fetches.
  std::string Fetched(std::string_view vec4_expr);
  /// texcoord / texcrd results: Quantize when the model quantizes texture coordinates.
  std::string TexcoordValue(std::string_view vec4_expr);
  /// Clamp to [0, 1] of a vec4 (`_sat`, colour inputs, texcoord, the output).
  std::string Saturate(std::string_view vec4_expr);
  /// Clamp to [0, 1] of a float (depth, texbeml luminance).
  std::string SaturateScalar(std::string_view float_expr);

  /// Code domain (frontend/semantics/code_domain.h): the code of a grid value,
  /// `roundEven(x * S)`, which is exact for every grid value of the range.
  std::string CodeOf(std::string_view vec4_expr) const;
  /// The grid value of codes `k`, as the in-range quantization computes it (the fused form
  /// where it is exact, else DequantizeExpr).
  std::string ValueOf(std::string_view k) const;

  /// The helper function definitions used so far, in a fixed order, each preceded by a
  /// comment stating its contract. Empty when none is used.
  std::string Helpers() const;

  const NumericModel& model() const { return model_; }

 private:
  bool QuantizeFor(bool which) const { return which && model_.quantizes(); }
  std::string Call(bool* used, std::string_view name, std::string_view arg);
  /// Quantize of a value within [-R, R], R = max(|range_min|, |range_max|, 1): the fused form
  /// when it applies, else ps1x_quantize.
  std::string QuantizeInRange(std::string_view arg);
  const char* InRangeName() const { return fused_ ? "ps1x_quantize_r" : "ps1x_quantize"; }
  void UseInRange() { (fused_ ? use_quantize_in_range_ : use_quantize_) = true; }
  bool use_range_ = false;
  bool fused_ = false;
  bool use_quantize_in_range_ = false;

  NumericModel model_;
  bool use_store_ = false;
  bool use_quantize_ = false;
  bool use_saturate_ = false;
  bool use_saturate_scalar_ = false;
  bool use_constant_ = false;
  bool use_color_ = false;
};

}  // namespace ps1x::glsl
