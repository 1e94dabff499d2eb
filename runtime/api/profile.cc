// The numeric profile of the public header: ResolvePrecision() and the check of an explicit
// profile's fields (the conversions to and from NumericModel are in numeric.cc).
#include <cmath>
#include <cstdio>
#include <string>

#include "ps1x/ps1x_compile.h"
#include "runtime/api/internal.h"

namespace ps1x {
namespace {

// The largest scale a profile may have: step = 1/N for an integer N up to 2^24, the
// custom-profile syntax's rule (docs/numeric-models.md), so that 1/scale splits exactly.
constexpr float kMaxScale = 16777216.0f;

std::string Number(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "infinity" : "-infinity";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", double(v));
  return buf;
}

// The first field of `p` outside its domain, as a sentence; empty when every field is valid.
std::string ProfileProblem(const NumericProfile& p) {
  if (p.name != "float" && p.name != "clamp" && p.name != "fixed8" && p.name != "fixed12" &&
      p.name != "custom")
    return "NumericProfile::name must be float, clamp, fixed8, fixed12 or custom, not '" + p.name +
           "'";
  if (int(p.rounding) > int(RoundingMode::kFloor))
    return "NumericProfile::rounding is not a RoundingMode value (" +
           std::to_string(int(p.rounding)) + ")";
  if (!(p.scale == 0 || (p.scale >= 1 && p.scale <= kMaxScale && p.scale == std::floor(p.scale))))
    return "NumericProfile::scale must be 0 (no quantization) or a whole number from 1 to "
           "16777216 (1 / step), not " +
           Number(p.scale);
  if (p.clamp_range) {
    // A bound may be infinite on its own side only (a one-sided clamp, as "min=0").
    if (std::isnan(p.range_min) || p.range_min == INFINITY)
      return "NumericProfile::range_min must be a number or -infinity, not " + Number(p.range_min);
    if (std::isnan(p.range_max) || p.range_max == -INFINITY)
      return "NumericProfile::range_max must be a number or infinity, not " + Number(p.range_max);
    if (!(p.range_min < p.range_max))
      return "NumericProfile::range_min (" + Number(p.range_min) + ") must be below range_max (" +
             Number(p.range_max) + ")";
    if (std::isinf(p.range_min) && std::isinf(p.range_max))
      return "NumericProfile::clamp_range is on but range_min and range_max are both infinite; "
             "give a finite bound or turn clamp_range off";
  }
  return "";
}

// Whether two models compute the same (the name aside; the range only when clamped).
bool SameArithmetic(const NumericModel& a, const NumericModel& b) {
  if (a.clamp_range != b.clamp_range) return false;
  if (a.clamp_range && (a.range_min != b.range_min || a.range_max != b.range_max)) return false;
  return a.scale == b.scale && a.rounding == b.rounding &&
         a.quantize_register_writes == b.quantize_register_writes &&
         a.quantize_constants == b.quantize_constants &&
         a.quantize_color_inputs == b.quantize_color_inputs &&
         a.quantize_texture_fetches == b.quantize_texture_fetches &&
         a.quantize_texcoords == b.quantize_texcoords &&
         a.quirk_coissued_cnd_selects_src1 == b.quirk_coissued_cnd_selects_src1 &&
         a.quirk_texbeml_clamp_luminance == b.quirk_texbeml_clamp_luminance && a.filter == b.filter;
}

}  // namespace

std::optional<NumericProfile> ResolvePrecision(std::string_view precision, int version_code,
                                               std::string* error) noexcept {
  return api::Guard([&] { return "resolving the precision '" + std::string(precision) + "'"; },
                    [&]() -> std::optional<NumericProfile> {
                      Result<NumericModel> m = ResolveNumericModel(precision, version_code);
                      if (!m) {
                        if (error) *error = m.error().message;
                        return std::nullopt;
                      }
                      return api::ToPublic(*m);
                    },
                    [&](api::Failure f) -> std::optional<NumericProfile> {
                      if (error) *error = std::move(f.sentence);
                      return std::nullopt;
                    },
                    []() -> std::optional<NumericProfile> { return std::nullopt; });
}

namespace api {

std::optional<NumericModel> CheckedModel(const NumericProfile& p, int version_code,
                                         std::string* error) {
  std::string problem = ProfileProblem(p);
  if (!problem.empty()) {
    *error = std::move(problem);
    return std::nullopt;
  }
  NumericModel m = FromPublic(p);
  if (!m.clamp_range) {
    // Unused without the clamp; the libraries' unbounded values.
    m.range_min = -INFINITY;
    m.range_max = INFINITY;
  }
  if (m.name != "custom") {
    Result<NumericModel> named = ResolveNumericModel(m.name, version_code);
    if (!named || !SameArithmetic(m, *named)) m.name = "custom";
  }
  return m;
}

// The public enumerators are declared in the libraries' order.
static_assert(int(RoundingMode::kFloor) == int(Rounding::kFloor));
static_assert(int(RoundingMode::kTowardZero) == int(Rounding::kTowardZero));

}  // namespace api
}  // namespace ps1x
