#include "frontend/semantics/numeric_model.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace ps1x {
namespace {

NumericModel Float() {
  return NumericModel{};
}

NumericModel Clamp(int version_code) {
  NumericModel m;
  m.name = "clamp";
  m.clamp_range = true;
  float r = version_code >= 14 ? 8.0f : 1.0f;
  m.range_min = -r;
  m.range_max = r;
  return m;
}

void QuantizeEverything(NumericModel& m) {
  m.quantize_register_writes = true;
  m.quantize_constants = true;
  m.quantize_color_inputs = true;
  m.quantize_texture_fetches = true;
  m.quantize_texcoords = true;
}

// GeForce3-class register combiners: signed 9-bit codes -255..255 over [-1, 1].
NumericModel Fixed8() {
  NumericModel m;
  m.name = "fixed8";
  m.clamp_range = true;
  m.range_min = -1.0f;
  m.range_max = 1.0f;
  m.scale = 255.0f;
  QuantizeEverything(m);
  m.quirk_coissued_cnd_selects_src1 = true;
  return m;
}

// Signed 4.12 (SwiftShader's ps.1.x pipeline): a ps.1.4-class model.
NumericModel Fixed12() {
  NumericModel m;
  m.name = "fixed12";
  m.clamp_range = true;
  m.range_min = -8.0f;
  m.range_max = 8.0f - 1.0f / 4096.0f;
  m.scale = 4096.0f;
  QuantizeEverything(m);
  m.quirk_coissued_cnd_selects_src1 = true;
  return m;
}

bool ParseNumber(std::string_view s, double* out) {
  // Accepts "0.25", "8", "1/4096".
  auto slash = s.find('/');
  if (slash != std::string_view::npos) {
    double a, b;
    if (!ParseNumber(s.substr(0, slash), &a) || !ParseNumber(s.substr(slash + 1), &b) || b == 0)
      return false;
    *out = a / b;
    return std::isfinite(*out);
  }
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(*out);
}

std::vector<std::string_view> Split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    size_t pos = s.find(sep, start);
    parts.push_back(s.substr(start, pos == std::string_view::npos ? s.npos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return parts;
}

Error Invalid(std::string message) {
  return Error{ErrorKind::kInvalidInput, std::move(message)};
}

bool ParseBool(std::string_view v, bool* out) {
  if (v == "on" || v == "true" || v == "1") return *out = true, true;
  if (v == "off" || v == "false" || v == "0") return *out = false, true;
  return false;
}

Result<NumericModel> ParseCustom(std::string_view spec, int version_code) {
  NumericModel m = Float();
  m.name = "custom";
  bool quantize_given = false;
  for (std::string_view item : Split(spec, ',')) {
    auto eq = item.find('=');
    if (eq == std::string_view::npos) {
      return Invalid("precision item '" + std::string(item) + "' is not of the form key=value");
    }
    std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    double num = 0;
    if (key == "base") {
      auto base = ResolveNumericModel(value, version_code);
      if (!base) return base.error();
      if (value.find('=') != std::string_view::npos) return Invalid("base must be a profile name");
      m = *base;
      m.name = "custom";
    } else if (key == "range") {
      if (value == "inf" || value == "none") {
        m.clamp_range = false;
        m.range_min = -INFINITY;
        m.range_max = INFINITY;
      } else if (ParseNumber(value, &num) && num > 0) {
        m.clamp_range = true;
        m.range_min = -float(num);
        m.range_max = float(num);
      } else {
        return Invalid("range must be a positive number or 'inf', got '" + std::string(value) +
                       "'");
      }
    } else if (key == "max" || key == "min") {
      if (!ParseNumber(value, &num)) {
        return Invalid(std::string(key) + " must be a number, got '" + std::string(value) + "'");
      }
      m.clamp_range = true;
      (key == "max" ? m.range_max : m.range_min) = float(num);
    } else if (key == "step") {
      if (value == "none" || value == "0") {
        m.scale = 0;
      } else if (ParseNumber(value, &num) && num > 0 && num <= 1) {
        double scale = 1.0 / num;
        // The scale must be an exactly representable float so both executors agree.
        if (std::fabs(scale - std::round(scale)) > 1e-9 || scale > (1 << 24)) {
          return Invalid("step must be 1/N for an integer N up to 2^24, got '" +
                         std::string(value) + "'");
        }
        m.scale = float(std::round(scale));
      } else {
        return Invalid("step must be 1/N (for example 1/255), got '" + std::string(value) + "'");
      }
    } else if (key == "round") {
      if (value == "even")
        m.rounding = Rounding::kNearestEven;
      else if (value == "up" || value == "half-up")
        m.rounding = Rounding::kNearestUp;
      else if (value == "zero" || value == "trunc")
        m.rounding = Rounding::kTowardZero;
      else if (value == "floor")
        m.rounding = Rounding::kFloor;
      else {
        return Invalid("round must be even, up, zero or floor, got '" + std::string(value) + "'");
      }
    } else if (key == "quantize") {
      quantize_given = true;
      m.quantize_register_writes = m.quantize_constants = m.quantize_color_inputs =
          m.quantize_texture_fetches = m.quantize_texcoords = false;
      for (std::string_view what : Split(value, '+')) {
        if (what == "all")
          QuantizeEverything(m);
        else if (what == "none")
          continue;
        else if (what == "writes")
          m.quantize_register_writes = true;
        else if (what == "constants")
          m.quantize_constants = true;
        else if (what == "colors")
          m.quantize_color_inputs = true;
        else if (what == "fetches")
          m.quantize_texture_fetches = true;
        else if (what == "texcoords")
          m.quantize_texcoords = true;
        else {
          return Invalid(
              "quantize takes writes, constants, colors, fetches, texcoords, all or none "
              "joined by '+', got '" +
              std::string(what) + "'");
        }
      }
    } else if (key == "cnd_quirk" || key == "texbeml_clamp") {
      bool b;
      if (!ParseBool(value, &b)) {
        return Invalid(std::string(key) + " must be on or off, got '" + std::string(value) + "'");
      }
      (key == "cnd_quirk" ? m.quirk_coissued_cnd_selects_src1 : m.quirk_texbeml_clamp_luminance) =
          b;
    } else if (key == "filter") {
      if (value == "lavapipe")
        m.filter.math = FilterMath::kLavapipe;
      else if (value == "float")
        m.filter.math = FilterMath::kFloat;
      else if (value == "fixed")
        m.filter.math = FilterMath::kFixed;
      else {
        return Invalid("filter must be lavapipe, float or fixed, got '" + std::string(value) + "'");
      }
    } else if (key == "subtexel") {
      if (!ParseNumber(value, &num) || num != std::floor(num) || num < 1 || num > 16) {
        return Invalid("subtexel must be a number of bits from 1 to 16, got '" +
                       std::string(value) + "'");
      }
      m.filter.subtexel_bits = int(num);
    } else if (key == "cube_ties") {
      if (value == "zyx")
        m.filter.cube_ties = CubeTieRule::kZYX;
      else if (value == "xyz")
        m.filter.cube_ties = CubeTieRule::kXYZ;
      else {
        return Invalid("cube_ties must be zyx or xyz, got '" + std::string(value) + "'");
      }
    } else {
      return Invalid("unknown precision key '" + std::string(key) +
                     "' (expected base, range, min, max, step, round, quantize, cnd_quirk, "
                     "texbeml_clamp, filter, subtexel or cube_ties)");
    }
  }
  if (m.clamp_range && !(m.range_min < m.range_max)) {
    return Invalid("the range minimum must be below its maximum");
  }
  if (m.quantizes() && !quantize_given && !m.quantize_register_writes) QuantizeEverything(m);
  return m;
}

}  // namespace

Result<NumericModel> ResolveNumericModel(std::string_view spec, int version_code) {
  if (spec == "float") return Float();
  if (spec == "clamp") return Clamp(version_code);
  if (spec == "fixed8") return Fixed8();
  if (spec == "fixed12") return Fixed12();
  if (spec == "default" || spec.empty()) return version_code >= 14 ? Fixed12() : Fixed8();
  if (spec.find('=') != std::string_view::npos) return ParseCustom(spec, version_code);
  return Invalid("unknown precision '" + std::string(spec) +
                 "' (expected float, clamp, fixed8, fixed12, default or key=value,...)");
}

std::string Describe(const NumericModel& m) {
  if (m.name != "custom") return m.name;
  // Every field, in the key=value syntax ParseCustom reads back to the same model.
  auto number = [](float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(v));
    return std::string(buf);
  };
  std::string out;
  if (!m.clamp_range) {
    out = "range=inf";
  } else {
    if (std::isfinite(m.range_min)) out += "min=" + number(m.range_min);
    if (std::isfinite(m.range_max))
      out += (out.empty() ? "" : ",") + ("max=" + number(m.range_max));
  }
  out += m.quantizes() ? ",step=1/" + std::to_string(long(m.scale)) : ",step=none";
  out += ",round=";
  out += m.rounding == Rounding::kNearestEven  ? "even"
         : m.rounding == Rounding::kNearestUp  ? "up"
         : m.rounding == Rounding::kTowardZero ? "zero"
                                               : "floor";
  std::string what;
  auto add = [&](bool on, const char* name) {
    if (on) what += (what.empty() ? "" : "+") + std::string(name);
  };
  add(m.quantize_register_writes, "writes");
  add(m.quantize_constants, "constants");
  add(m.quantize_color_inputs, "colors");
  add(m.quantize_texture_fetches, "fetches");
  add(m.quantize_texcoords, "texcoords");
  out += ",quantize=" + (what.empty() ? std::string("none") : what);
  out += m.quirk_coissued_cnd_selects_src1 ? ",cnd_quirk=on" : ",cnd_quirk=off";
  out += m.quirk_texbeml_clamp_luminance ? ",texbeml_clamp=on" : ",texbeml_clamp=off";
  // The filter keys only when they differ from the default, so the text of every model
  // that leaves them alone is unchanged.
  const FilterModel def;
  if (m.filter.math != def.math)
    out += m.filter.math == FilterMath::kFloat ? ",filter=float" : ",filter=fixed";
  if (m.filter.math == FilterMath::kFixed && m.filter.subtexel_bits != def.subtexel_bits)
    out += ",subtexel=" + std::to_string(m.filter.subtexel_bits);
  if (m.filter.cube_ties != def.cube_ties) out += ",cube_ties=xyz";
  return out;
}

}  // namespace ps1x
