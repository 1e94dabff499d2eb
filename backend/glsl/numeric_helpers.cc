#include "backend/glsl/numeric_helpers.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "frontend/ir/printer.h"
#include "frontend/semantics/semantics.h"

namespace ps1x::glsl {
namespace {

std::string Vec4(float value) {
  return "vec4(" + FloatLiteral(value) + ")";
}

// The rounding rule applied to `v`, as GLSL (semantics.h: Round).
std::string RoundExpr(Rounding r, std::string_view v) {
  std::string arg(v);
  switch (r) {
    case Rounding::kNearestEven:
      return "roundEven(" + arg + ")";
    case Rounding::kNearestUp:
      return "floor(" + arg + " + 0.5)";
    case Rounding::kTowardZero:
      return "trunc(" + arg + ")";
    case Rounding::kFloor:
      return "floor(" + arg + ")";
  }
  return "roundEven(" + arg + ")";
}

const char* RoundName(Rounding r) {
  switch (r) {
    case Rounding::kNearestEven:
      return "round half to even";
    case Rounding::kNearestUp:
      return "round half up, floor(v + 0.5)";
    case Rounding::kTowardZero:
      return "round toward zero";
    case Rounding::kFloor:
      return "round down";
  }
  return "";
}

}  // namespace

std::string DequantizeExpr(float scale, std::string_view k) {
  const sem::QuantizeStep step = sem::QuantizeStepOf(scale);
  const std::string v(k);
  if (step.lo == 0.0f) return v + " * " + FloatLiteral(step.hi);
  return "(" + v + " * " + FloatLiteral(step.hi) + ") + (" + v + " * " + FloatLiteral(step.lo) +
         ")";
}

std::string DequantizeComment(float scale) {
  const sem::QuantizeStep step = sem::QuantizeStepOf(scale);
  if (step.lo == 0.0f) return "the division is an exact multiply by the step (a power of two)";
  return "the division is (r * hi) + (r * lo), hi + lo = 1/" + FloatLiteral(scale) +
         ": no OpFDiv, which a device may round 2.5 ULP off";
}

std::string FloatLiteral(float value) {
  if (!std::isfinite(value)) {
    // GLSL has no infinity or NaN literal: spell the bits.
    char buf[48];
    std::snprintf(buf, sizeof buf, "uintBitsToFloat(0x%08Xu)", std::bit_cast<uint32_t>(value));
    return buf;
  }
  std::string s = ir::PrintFloat(value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  // glslang reads a literal as a double and then narrows it; make sure that path gives back
  // the same float, else spell the bits.
  if (static_cast<float>(std::strtod(s.c_str(), nullptr)) != value ||
      std::signbit(static_cast<float>(std::strtod(s.c_str(), nullptr))) != std::signbit(value)) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "uintBitsToFloat(0x%08Xu)", std::bit_cast<uint32_t>(value));
    return buf;
  }
  return s;
}

namespace {

/// Whether fma(k, hi, k * lo) is exact for every code a value within the model's range (or
/// [-1, 1] for constants and colours) rounds to.
bool FusedFormExact(const NumericModel& m) {
  if (!m.quantizes() || !m.clamp_range) return false;
  const double r = std::max({std::fabs(double(m.range_min)), std::fabs(double(m.range_max)), 1.0});
  if (!std::isfinite(r)) return false;
  const double codes = std::ceil(r * double(m.scale)) + 1;
  const double limit = sem::ExactHiProductLimit(sem::QuantizeStepOf(m.scale));
  return limit > 0 && codes <= limit;
}

}  // namespace

NumericEmitter::NumericEmitter(const NumericModel& model, bool fuse)
    : fused_(fuse && FusedFormExact(model)), model_(model) {}

std::string NumericEmitter::QuantizeInRange(std::string_view x) {
  return Call(fused_ ? &use_quantize_in_range_ : &use_quantize_, InRangeName(), x);
}

std::string NumericEmitter::Call(bool* used, std::string_view name, std::string_view arg) {
  *used = true;
  return std::string(name) + "(" + std::string(arg) + ")";
}

std::string NumericEmitter::Store(std::string_view x) {
  const bool quantize = QuantizeFor(model_.quantize_register_writes);
  if (!model_.clamp_range && !quantize) return std::string(x);
  if (quantize) UseInRange();
  return Call(&use_store_, "ps1x_store", x);
}

std::string NumericEmitter::StoreSteps(std::string_view x, bool clamp, bool quantize) {
  clamp = clamp && model_.clamp_range;
  quantize = quantize && QuantizeFor(model_.quantize_register_writes);
  if (clamp == model_.clamp_range && quantize == QuantizeFor(model_.quantize_register_writes))
    return Store(x);
  if (clamp) return Call(&use_range_, "ps1x_range", x);
  if (quantize) return QuantizeInRange(x);  // a value the analysis placed within the range
  return std::string(x);
}

std::string NumericEmitter::OmittedSteps(bool clamp, bool quantize) const {
  const bool no_clamp = model_.clamp_range && !clamp;
  const bool no_quantize = QuantizeFor(model_.quantize_register_writes) && !quantize;
  const std::string range =
      "[" + FloatLiteral(model_.range_min) + ", " + FloatLiteral(model_.range_max) + "]";
  if (no_clamp && no_quantize) return "stored as it is: within " + range + " and on the grid";
  if (no_clamp) return "no range clamp: within " + range;
  if (no_quantize) return "no quantization: on the grid";
  return "";
}

std::string NumericEmitter::LoadConstant(std::string_view x) {
  if (QuantizeFor(model_.quantize_constants)) UseInRange();
  return Call(&use_constant_, "ps1x_constant", x);
}

std::string NumericEmitter::LoadColor(std::string_view x) {
  if (QuantizeFor(model_.quantize_color_inputs)) UseInRange();
  use_saturate_ = true;
  return Call(&use_color_, "ps1x_color", x);
}

std::string NumericEmitter::Fetched(std::string_view x) {
  if (!QuantizeFor(model_.quantize_texture_fetches)) return std::string(x);
  return Call(&use_quantize_, "ps1x_quantize", x);
}

std::string NumericEmitter::TexcoordValue(std::string_view x) {
  if (!QuantizeFor(model_.quantize_texcoords)) return std::string(x);
  return Call(&use_quantize_, "ps1x_quantize", x);
}

std::string NumericEmitter::Saturate(std::string_view x) {
  return Call(&use_saturate_, "ps1x_saturate", x);
}

std::string NumericEmitter::SaturateScalar(std::string_view x) {
  return Call(&use_saturate_scalar_, "ps1x_saturate1", x);
}

std::string NumericEmitter::CodeOf(std::string_view x) const {
  return "roundEven(" + std::string(x) + " * " + FloatLiteral(model_.scale) + ")";
}

std::string NumericEmitter::ValueOf(std::string_view k) const {
  if (!fused_) return DequantizeExpr(model_.scale, k);
  const sem::QuantizeStep step = sem::QuantizeStepOf(model_.scale);
  const std::string v(k);
  return "fma(" + v + ", vec4(" + FloatLiteral(step.hi) + "), " + v + " * " +
         FloatLiteral(step.lo) + ")";
}

std::string NumericEmitter::Helpers() const {
  std::string out;
  const std::string scale = FloatLiteral(model_.scale);
  if (use_saturate_) {
    out +=
        "// Saturate(x) = min(max(x, 0), 1)\n"
        "vec4 ps1x_saturate(vec4 x) {\n"
        "  precise vec4 y = min(max(x, vec4(0.0)), vec4(1.0));\n"
        "  return y;\n"
        "}\n";
  }
  if (use_saturate_scalar_) {
    out +=
        "float ps1x_saturate1(float x) {\n"
        "  precise float y = min(max(x, 0.0), 1.0);\n"
        "  return y;\n"
        "}\n";
  }
  if (use_quantize_) {
    out += "// Quantize(x) = Round(x * " + scale + ") / " + scale + ", " +
           RoundName(model_.rounding) + ";\n// " + DequantizeComment(model_.scale) + "\n";
    out +=
        "vec4 ps1x_quantize(vec4 x) {\n"
        "  precise vec4 v = x * " +
        scale +
        ";\n"
        "  precise vec4 r = " +
        RoundExpr(model_.rounding, "v") +
        ";\n"
        "  precise vec4 q = " +
        DequantizeExpr(model_.scale, "r") +
        ";\n"
        "  return q;\n"
        "}\n";
  }
  if (use_quantize_in_range_) {
    const sem::QuantizeStep step = sem::QuantizeStepOf(model_.scale);
    out += std::string("// Quantize(x) for x within the register range, ") +
           RoundName(model_.rounding) + ". r * hi (hi = " + FloatLiteral(step.hi) +
           ") is exact\n// for every code r, so fma(r, hi, r * lo) = (r * hi) + (r * lo), "
           "fused or not\n";
    out += "vec4 ps1x_quantize_r(vec4 x) {\n  precise vec4 v = x * " + scale +
           ";\n  precise vec4 r = " + RoundExpr(model_.rounding, "v") +
           ";\n  precise vec4 q = fma(r, vec4(" + FloatLiteral(step.hi) + "), r * " +
           FloatLiteral(step.lo) + ");\n  return q;\n}\n";
  }
  if (use_range_) {
    out += "// RangeClamp(x): a register write whose value is on the grid\n";
    out += "vec4 ps1x_range(vec4 x) {\n  precise vec4 c = min(max(x, " + Vec4(model_.range_min) +
           "), " + Vec4(model_.range_max) + ");\n  return c;\n}\n";
  }
  if (use_store_) {
    const bool quantize = QuantizeFor(model_.quantize_register_writes);
    out += "// Store(x): every register write";
    if (model_.clamp_range)
      out += ", clamped to [" + FloatLiteral(model_.range_min) + ", " +
             FloatLiteral(model_.range_max) + "]";
    if (quantize) out += ", then quantized";
    out += "\nvec4 ps1x_store(vec4 x) {\n";
    std::string v = "x";
    if (model_.clamp_range) {
      out += "  precise vec4 c = min(max(x, " + Vec4(model_.range_min) + "), " +
             Vec4(model_.range_max) + ");\n";
      v = "c";
    }
    if (quantize) {
      out += "  precise vec4 q = " + std::string(InRangeName()) + "(" + v + ");\n";
      v = "q";
    }
    out += "  return " + v + ";\n}\n";
  }
  if (use_constant_) {
    const bool quantize = QuantizeFor(model_.quantize_constants);
    out += "// c#: clamped to [-1, 1]";
    out += quantize ? ", then quantized\n" : "\n";
    out += "vec4 ps1x_constant(vec4 x) {\n";
    out += "  precise vec4 c = min(max(x, vec4(-1.0)), vec4(1.0));\n";
    out += quantize ? "  precise vec4 q = " + std::string(InRangeName()) + "(c);\n  return q;\n}\n"
                    : "  return c;\n}\n";
  }
  if (use_color_) {
    const bool quantize = QuantizeFor(model_.quantize_color_inputs);
    out += "// v#: saturated";
    out += quantize ? ", then quantized\n" : "\n";
    out += "vec4 ps1x_color(vec4 x) {\n";
    out += "  precise vec4 c = ps1x_saturate(x);\n";
    out += quantize ? "  precise vec4 q = " + std::string(InRangeName()) + "(c);\n  return q;\n}\n"
                    : "  return c;\n}\n";
  }
  return out;
}

}  // namespace ps1x::glsl
