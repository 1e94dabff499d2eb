#include "bench/article/article_cases.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "runtime/pow/fit.h"
#include "runtime/texture/sampler.h"

namespace ps1x::article {
namespace {

using Rgb = std::array<double, 3>;

// K^(1/4) of the table _x4, _x4, _x4: K = 4 * (4 * 4^2)^2 = 16384, 16384^(1/4) = 8 sqrt(2).
const double kRoot4 = 8.0 * std::sqrt(2.0);

double Sat(double v) {
  return std::clamp(v, 0.0, 1.0);
}

double FitError(double n) {
  auto fit = pow::FitPower(n, 4);
  return fit ? fit->max_error : 1.0;
}

// The scene's inputs at one pixel, evaluated in double from the analytic gradients (the
// values the rasterizer approximates), and its textures sampled as the shader samples them.
// Inputs that a mesh supplies ("geometry" outputs) are the reference rasterizer's
// perspective-correct interpolation at the pixel, the values the shader reads.
class PixelInputs {
 public:
  PixelInputs(const scene::LoadedScene& s, int x, int y) : s_(s), x_(x), y_(y) {}

  std::array<double, 4> Input(const std::map<int, scene::Input>& inputs,
                              const std::vector<tex::Float4>& pixels, int index) const {
    std::array<double, 4> out{0, 0, 0, 1};
    auto it = inputs.find(index);
    if (it == inputs.end()) return out;
    const scene::Input& in = it->second;
    if (in.from_geometry) {
      const tex::Float4& p = pixels[size_t(y_) * size_t(s_.scene.width) + size_t(x_)];
      for (int i = 0; i < 4; ++i) out[i] = p[i];
      return out;
    }
    double u = (x_ + 0.5) / s_.scene.width;
    double v = (y_ + 0.5) / s_.scene.height;
    for (int i = 0; i < 4; ++i) {
      double tl = in.top_left[i];
      out[i] = in.gradient
                   ? tl + u * (double(in.top_right[i]) - tl) + v * (double(in.bottom_left[i]) - tl)
                   : tl;
    }
    return out;
  }
  std::array<double, 4> Color(int i) const {
    return Input(s_.scene.colors, s_.color_pixels[size_t(i)], i);
  }
  std::array<double, 4> Texcoord(int i) const {
    return Input(s_.scene.texcoords, s_.texcoord_pixels[size_t(i)], i);
  }
  /// The texel the shader's `tex t#` reads (the interpreter's sampler at the same coordinate).
  std::array<double, 4> Texture(int stage) const {
    std::array<double, 4> tc = Texcoord(stage);
    float coord[4] = {float(tc[0]), float(tc[1]), float(tc[2]), float(tc[3])};
    tex::Float4 t = tex::Sample(s_.stages[stage], coord);
    return {t[0], t[1], t[2], t[3]};
  }
  std::array<double, 4> Constant(int i) const {
    std::array<double, 4> out{};
    auto it = s_.scene.constants.find(i);
    if (it != s_.scene.constants.end())
      for (int k = 0; k < 4; ++k) out[k] = std::clamp(double(it->second[k]), -1.0, 1.0);
    return out;
  }

 private:
  const scene::LoadedScene& s_;
  int x_, y_;
};

Rgb Grey(double v) {
  return {v, v, v};
}

// Symmetric smooth conditional of the chapter, x in [-1, 1].
double SmoothStep(double x, double n) {
  double p = 0.5 * std::pow(1.0 - std::abs(x), n);
  return x <= 0 ? p : 1.0 - p;
}

// Exponent stored per band in pow_per_pixel.json: A' code -> n.
double PerPixelExponent(double alpha) {
  int code = int(std::lround(alpha * 255.0));
  switch (code) {
    case 32:
      return 6;
    case 60:
      return 12;
    case 118:
      return 24;
    default:
      return 48;  // 232
  }
}

// Exponent per texel of the diffuse map of phong.json: A' code -> n.
double PhongExponent(double alpha) {
  int code = int(std::lround(alpha * 255.0));
  switch (code) {
    case 41:
      return 8;
    case 79:
      return 16;
    case 156:
      return 32;
    default:
      return 48;  // 232
  }
}

using IdealFn = std::function<Rgb(const PixelInputs&)>;

Rgb VolumeLight(const PixelInputs& in);
Rgb Phong(const PixelInputs& in);

// The scenes by stem; the `_sphere` scenes run the same shader as their namesake on a mesh.
const std::map<std::string, IdealFn>& Ideals() {
  static const std::map<std::string, IdealFn> ideals = {
      {"pow_const", [](const PixelInputs& in) { return Grey(std::pow(Sat(in.Color(0)[0]), 16)); }},
      {"pow_per_pixel",
       [](const PixelInputs& in) {
         double n = PerPixelExponent(in.Texture(1)[3]);
         return Grey(std::pow(Sat(in.Color(0)[0]), n));
       }},
      {"smooth_asymmetric",
       [](const PixelInputs& in) { return Grey(1.0 - std::pow(1.0 - Sat(in.Color(0)[0]), 12)); }},
      {"smooth_symmetric",
       [](const PixelInputs& in) { return Grey(SmoothStep(2.0 * Sat(in.Color(0)[0]) - 1.0, 16)); }},
      {"smooth_select",
       [](const PixelInputs& in) {
         double s = SmoothStep(2.0 * Sat(in.Color(0)[0]) - 1.0, 16);
         auto c2 = in.Constant(2), c3 = in.Constant(3);
         Rgb out;
         for (int i = 0; i < 3; ++i) out[i] = c2[i] + s * (c3[i] - c2[i]);
         return out;
       }},
      {"volume_light", VolumeLight},
      {"volume_light_sphere", VolumeLight},
      {"phong", Phong},
      {"phong_sphere", Phong},
  };
  return ideals;
}

Rgb VolumeLight(const PixelInputs& in) {
  // R = 2 t0 - 1 (t0 = R/2 + 1/2, saturated by texcoord), d = min(|R|^2, 1),
  // F = 1 - d^8; colour = t1 * (F * (v0 + t2) + c2).
  auto t0 = in.Texcoord(0);
  double d = 0;
  for (int i = 0; i < 3; ++i) d += (2 * Sat(t0[i]) - 1) * (2 * Sat(t0[i]) - 1);
  double f = 1.0 - std::pow(std::min(d, 1.0), 8);
  auto v0 = in.Color(0), t1 = in.Texture(1), t2 = in.Texture(2), c2 = in.Constant(2);
  Rgb out;
  for (int i = 0; i < 3; ++i) out[i] = Sat(t1[i] * (f * (Sat(v0[i]) + t2[i]) + c2[i]));
  return out;
}

Rgb Phong(const PixelInputs& in) {
  // The shading equation on the shader's own vectors: N' and H as the normal map and
  // the normalization cube map hold them, L = 2 v0 - 1 (interpolated, not
  // renormalized), with the exact power max(N'.H, 0)^n of the texel's intended n.
  auto t0 = in.Texture(0), t1 = in.Texture(1), t2 = in.Texture(2), t3 = in.Texture(3);
  auto v0 = in.Color(0), c1 = in.Constant(1), c2 = in.Constant(2), c3 = in.Constant(3);
  double nl = 0, nh = 0;
  for (int i = 0; i < 3; ++i) {
    nl += (2 * t0[i] - 1) * (2 * Sat(v0[i]) - 1);
    nh += (2 * t0[i] - 1) * (2 * t3[i] - 1);
  }
  double p = std::pow(Sat(nh), PhongExponent(t1[3]));
  Rgb out;
  for (int i = 0; i < 3; ++i)
    out[i] = Sat(t1[i] * Sat(c1[i] * Sat(nl) + c2[i]) + t2[i] * c3[i] * p);
  return out;
}

// Error bound of the power chain r_0 = M_0 (A' y + B') (clamped at 0), r_i = M_i r_(i-1)^2,
// against the same chain in exact arithmetic on the exact input:
//   - the input y is off by at most dy, A' by at most ha and B' by at most hb (constant
//     rounding), and every register write rounds by at most hs;
//   - e_0 <= M_0 (|A'| dy + y_max ha + ha dy + hb) + hs;
//   - (r + e)^2 - r^2 = 2 r e + e^2, so e_i <= M_i (2 R_(i-1) e_(i-1) + e_(i-1)^2) + hs, where
//     R_i is the largest exact value of stage i: R_0 = M_0 (A' + B') (the chain peaks at
//     y = 1), R_i = M_i R_(i-1)^2;
//   - clamping to [0, 1] (_sat, the fixed8 range) never moves a value away from an exact
//     value inside [0, 1], so it does not enter the bound.
double ChainBound(const std::vector<double>& mods, double a, double b, double dy, double ha,
                  double hb, double hs) {
  double e = mods[0] * (std::abs(a) * dy + ha + ha * dy + hb) + hs;
  double r = mods[0] * (a + b);
  for (size_t i = 1; i < mods.size(); ++i) {
    e = mods[i] * (2 * r * e + e * e) + hs;
    r = mods[i] * r * r;
  }
  return e;
}

}  // namespace

std::array<double, 2> ChapterConstants(double n) {
  auto fit = pow::FitPower(n, 4);
  if (!fit) return {0, 0};
  return {fit->a / kRoot4, fit->b / kRoot4};
}

std::vector<std::string> CaseNames() {
  std::vector<std::string> names;
  for (const auto& [name, fn] : Ideals()) names.push_back(name);
  return names;
}

std::optional<std::vector<Rgb>> IdealImage(const std::string& name,
                                           const scene::LoadedScene& scene) {
  auto it = Ideals().find(name);
  if (it == Ideals().end()) return std::nullopt;
  std::vector<Rgb> out;
  out.reserve(size_t(scene.scene.width) * scene.scene.height);
  const scene::Vec4& clear = scene.scene.clear;
  for (int y = 0; y < scene.scene.height; ++y)
    for (int x = 0; x < scene.scene.width; ++x) {
      // Pixels a mesh does not cover keep the clear colour.
      size_t i = size_t(y) * size_t(scene.scene.width) + size_t(x);
      if (scene.mesh && !scene.covered[i])
        out.push_back({Sat(clear[0]), Sat(clear[1]), Sat(clear[2])});
      else
        out.push_back(it->second(PixelInputs(scene, x, y)));
    }
  return out;
}

std::optional<double> Allowance(const std::string& name, const scene::LoadedScene& scene,
                                const NumericModel& model) {
  (void)scene;
  // h: half a quantization step (0 when the model does not quantize). Constants, colour
  // inputs, texture coordinates and register writes are each off by at most h; textures hold
  // 8-bit codes, exact in every profile.
  const double h = model.quantizes() ? 0.5 / model.scale : 0.0;
  const double hc = model.quantize_constants ? h : 0.0;
  const double hs = model.quantize_register_writes ? h : 0.0;
  const double hv = model.quantize_color_inputs ? h : 0.0;
  const double ht = model.quantize_texcoords ? h : 0.0;
  // Every image ends in a UNORM8 write (half a code), and float32 arithmetic plus the
  // 7-digit constants of the scene files stay far below 1e-4.
  const double output = 0.5 / 255.0 + 1e-4;
  const std::vector<double> x4{4, 4, 4};

  if (name == "pow_const") {
    auto [a, b] = ChapterConstants(16);
    return FitError(16) + ChainBound(x4, a, b, hv, hc, hc, hs) + output;
  }
  if (name == "pow_per_pixel") {
    // A' = a/255 is exact (a texel); only c0 = K^(-1/4) is rounded, so B' = c0 - A' is off by
    // hc. The shader's exponent is the one of A = K^(1/4) a/255, so the fit term is the
    // real-number error of that A against the intended n.
    const std::array<std::pair<int, double>, 4> bands{{{32, 6}, {60, 12}, {118, 24}, {232, 48}}};
    double worst = 0;
    for (auto [code, n] : bands) {
      double a_eff = kRoot4 * code / 255.0;
      double fit = pow::MaxAbsError(a_eff, 1.0 - a_eff, 4, n);
      double ap = code / 255.0;
      // y = 1 - x enters as A' y with y off by hv (the invert is exact).
      worst = std::max(worst, fit + ChainBound(x4, ap, 1.0 / kRoot4 - ap, hv, 0, hc, hs));
    }
    return worst + output;
  }
  if (name == "smooth_asymmetric") {
    auto [a, b] = ChapterConstants(12);
    // s = 1 - p: the invert adds one register write.
    return FitError(12) + ChainBound(x4, a, b, hv, hc, hc, hs) + hs + output;
  }
  if (name == "smooth_symmetric" || name == "smooth_select") {
    // Actual table _x4, _x4, _x2: p = 0.5 (A y + B)^4, whose fit error is half that of x^16.
    // y = 1 - |2 v0 - 1| is off by 2 hv (plus the write of |x|, hs); s = p or 1 - p adds one
    // write (s is continuous at x = 0, so the sign test cannot flip it by more).
    auto [a, b] = ChapterConstants(16);
    double s = 0.5 * FitError(16) + ChainBound({4, 4, 2}, a, b, 2 * hv + hs, hc, hc, hs) + hs;
    // lrp: c2 + s (c3 - c2) with |c3 - c2| <= 1 per channel (0.8 here), one more write and
    // the rounding of c2, c3 (hc each, weighted by 1 - s and s).
    if (name == "smooth_select") s = s + hc + hs;
    return s + output;
  }
  if (name == "volume_light" || name == "volume_light_sphere") {
    // d = |R|^2 with R_i = 2 t0_i - 1: each t0_i off by ht moves R_i by 2 ht and R_i^2 by at
    // most 4 |R_i| ht + 4 ht^2 <= 4 ht + 4 ht^2, and the dp3 write adds hs:
    // dd <= 12 ht + 12 ht^2 + hs. F = 1 - p is off by the chain error; the colour
    // t1 (F D + c2) with D = v0 + t2 <= 0.6 and t1 <= 1 is off by 0.6 dF plus two writes.
    auto [a, b] = ChapterConstants(8);
    double dd = 12 * ht + 12 * ht * ht + hs;
    double df = FitError(8) + ChainBound(x4, a, b, dd, hc, hc, hs);
    return 0.6 * df + 2 * hs + output;
  }
  if (name == "phong" || name == "phong_sphere") {
    // Specular: x = N'.H is a dp3 write (hs) of exact texels; the power chain reads A' from
    // the diffuse map's alpha exactly and c0 = K^(-1/4) rounded (hc); the fit term is the
    // real-number error of A = K^(1/4) a/255 against the texel's n. Times MSpec LSpec <= 1,
    // whose product is off by hc + hs, plus the final mad's write.
    const std::array<std::pair<int, double>, 4> texels{{{41, 8}, {79, 16}, {156, 32}, {232, 48}}};
    double dp = 0;
    for (auto [code, n] : texels) {
      double a_eff = kRoot4 * code / 255.0;
      double ap = code / 255.0;
      dp = std::max(dp, pow::MaxAbsError(a_eff, 1.0 - a_eff, 4, n) +
                            ChainBound(x4, ap, 1.0 / kRoot4 - ap, hs, 0, hc, hs));
    }
    // Diffuse: L = 2 v0 - 1 is off by 2 hv per channel, so N'.L by 2 hv |N'|_1 <= 2 sqrt(3) hv,
    // plus the dp3 write; LDiff (0.7) times that, the rounding of c1 and c2, the mad's write,
    // then MDiff <= 1 and the mul's write.
    double dnl = 2 * std::sqrt(3.0) * hv + hs;
    double diffuse = 0.7 * dnl + 2 * hc + 2 * hs;
    return diffuse + dp + (hc + hs) + hs + output;
  }
  return std::nullopt;
}

}  // namespace ps1x::article
