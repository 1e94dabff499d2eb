#include "frontend/semantics/value_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>
#include <vector>

#include "frontend/ir/opcodes.h"
#include "frontend/semantics/code_domain.h"
#include "frontend/semantics/semantics.h"

namespace ps1x::sem {
namespace {

using ir::Opcode;

constexpr float kInf = std::numeric_limits<float>::infinity();

bool Bounded(const ValueFacts& a) {
  return !a.maybe_nan && std::isfinite(a.lo) && std::isfinite(a.hi);
}

// A result computed from bounds: unknown when a bound overflowed or is NaN.
ValueFacts Range(float lo, float hi, bool on_grid) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return ValueFacts::Unknown();
  return ValueFacts::Within(lo, hi, on_grid);
}

// The float operations of semantics.h at the interval ends: each is monotone in each
// argument, so its round-to-nearest results at the ends bound its results inside.
// A grid value inside the band of [-1, 1] for which GridFacts::addition holds.
bool InBand(const ValueFacts& a, const GridFacts& g) {
  return a.on_grid && Bounded(a) && a.lo >= -g.band && a.hi <= g.band;
}

// The sum of two grid values of the band is a grid value (GridFacts::addition); their
// difference too, a - b being a + (-b) bit for bit and -b a grid value (GridFacts::negation).
ValueFacts Add(const ValueFacts& a, const ValueFacts& b, const GridFacts& g = {}) {
  if (!Bounded(a) || !Bounded(b)) return ValueFacts::Unknown();
  ValueFacts r = Range(a.lo + b.lo, a.hi + b.hi, false);
  r.on_grid = g.addition && InBand(a, g) && InBand(b, g) && !r.maybe_nan;
  return r;
}

ValueFacts Sub(const ValueFacts& a, const ValueFacts& b, const GridFacts& g = {}) {
  if (!Bounded(a) || !Bounded(b)) return ValueFacts::Unknown();
  ValueFacts r = Range(a.lo - b.hi, a.hi - b.lo, false);
  r.on_grid = g.addition && g.negation && InBand(a, g) && InBand(b, g) && !r.maybe_nan;
  return r;
}

ValueFacts Mul(const ValueFacts& a, const ValueFacts& b) {
  if (!Bounded(a) || !Bounded(b)) return ValueFacts::Unknown();
  const float c[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return Range(*std::min_element(c, c + 4), *std::max_element(c, c + 4), false);
}

bool InRange(const ValueFacts& a, const NumericModel& m) {
  return Bounded(a) && a.lo >= m.range_min && a.hi <= m.range_max;
}

// x * 2^shift (the result shift): exact, so a grid value stays on the grid for the positive
// shifts when GridFacts::doubling holds (a product beyond the range clamps to its bound).
ValueFacts Scale(const ValueFacts& a, float factor, const GridFacts& g) {
  if (!Bounded(a)) return ValueFacts::Unknown();
  const float lo = a.lo * factor, hi = a.hi * factor;
  ValueFacts r = Range(std::min(lo, hi), std::max(lo, hi), false);
  r.on_grid = a.on_grid && factor > 1.0f && g.doubling && !r.maybe_nan;
  return r;
}

ValueFacts Union(const ValueFacts& a, const ValueFacts& b) {
  if (!Bounded(a) || !Bounded(b)) return ValueFacts::Unknown();
  return ValueFacts::Within(std::min(a.lo, b.lo), std::max(a.hi, b.hi), a.on_grid && b.on_grid);
}

// Saturate: monotone; NaN becomes 0. Keeps the grid (0 and 1 are grid values).
ValueFacts Saturated(const ValueFacts& a, const GridFacts& g) {
  if (a.maybe_nan || !std::isfinite(a.lo) || !std::isfinite(a.hi))
    return ValueFacts::Within(0.0f, 1.0f, false);
  return ValueFacts::Within(Saturate(a.lo), Saturate(a.hi), a.on_grid && g.fixed_point);
}

// ValueFacts::Exactly with the model's GridFacts already at hand.
ValueFacts ExactlyOn(float x, const NumericModel& m, const GridFacts& g) {
  if (std::isnan(x)) return ValueFacts::Unknown();
  const bool on_grid = g.fixed_point && x >= m.range_min && x <= m.range_max && Quantize(x, m) == x;
  return ValueFacts{x, x, false, on_grid};
}

// What a register holds after Store(x) under the model.
ValueFacts Stored(const ValueFacts& x, const NumericModel& m, const GridFacts& g) {
  ValueFacts r = x;
  if (m.clamp_range) {
    const bool finite = std::isfinite(x.lo) && std::isfinite(x.hi);
    float lo = finite ? Clamp(x.lo, m.range_min, m.range_max) : m.range_min;
    const float hi = finite ? Clamp(x.hi, m.range_min, m.range_max) : m.range_max;
    // The clamp turns NaN into range_min (semantics.h Max), a grid value on a fixed-point grid.
    if (x.maybe_nan) lo = m.range_min;
    r = ValueFacts::Within(lo, hi, x.on_grid && (!x.maybe_nan || g.fixed_point));
  }
  if (m.quantize_register_writes && m.quantizes()) {
    if (Bounded(r)) r = ValueFacts::Within(Quantize(r.lo, m), Quantize(r.hi, m), g.fixed_point);
  }
  return r;
}

class Analysis {
 public:
  Analysis(const ir::Program& p, const NumericModel& m, const DrawFacts& facts)
      : p_(p),
        m_(m),
        facts_(facts),
        grid_(CheckGrid(m)),
        codes_(m.quantize_register_writes && grid_.codes),
        v14_(p.version.code() >= 14) {
    const ValueFacts zero = ExactlyOn(0.0f, m_, grid_);
    for (auto& reg : temps_) reg.fill(zero);
    for (auto& reg : textures_) reg.fill(zero);
    // The loads are monotone, so their results at the ends of the input's domain bound them
    // (a quantized end may lie an ULP beyond +-1 when +-1 is off the grid).
    const bool qc = m_.quantize_constants && m_.quantizes() && grid_.fixed_point;
    for (auto& reg : constants_)
      reg.fill(ValueFacts::Within(LoadConstant(-1.0f, m_), LoadConstant(1.0f, m_), qc));
    for (const ir::Constant& c : p_.defs)
      for (int i = 0; i < 4; ++i)
        constants_[c.index][size_t(i)] = ExactlyOn(LoadConstant(c.value[i], m_), m_, grid_);
    const bool qv = m_.quantize_color_inputs && m_.quantizes() && grid_.fixed_point;
    for (auto& reg : colors_)
      reg.fill(ValueFacts::Within(LoadColor(0.0f, m_), LoadColor(1.0f, m_), qv));
    for (size_t i = 0; i < colors_.size(); ++i)
      if (const auto& v = facts_.colors[i])
        for (size_t c = 0; c < 4; ++c) colors_[i][c] = ExactlyOn(LoadColor((*v)[c], m_), m_, grid_);
  }

  using Reg = std::array<ValueFacts, 4>;

  std::vector<StorePlan> Run() {
    std::vector<StorePlan> plans(p_.instructions.size(),
                                 StorePlan{false, false, false, false, false});
    size_t i = 0;
    while (i < p_.instructions.size()) {
      const size_t count = i + 1 < p_.instructions.size() && p_.instructions[i + 1].coissue ? 2 : 1;
      // A co-issued pair reads the registers before either half writes.
      std::array<Reg, 2> results{};
      for (size_t k = 0; k < count; ++k) plans[i + k] = Plan(p_.instructions[i + k], &results[k]);
      for (size_t k = 0; k < count; ++k) Write(p_.instructions[i + k], results[k]);
      i += count;
    }
    return plans;
  }

  /// r#`index` after Run.
  const Reg& Temp(int index) const { return temps_[size_t(index)]; }

 private:
  const ir::Program& p_;
  const NumericModel& m_;
  const DrawFacts facts_;
  const GridFacts grid_;
  const bool codes_;  // HasCodeDomain(m_), once per program
  const bool v14_;
  std::array<Reg, 6> temps_{};
  std::array<Reg, 6> textures_{};
  std::array<Reg, 8> constants_{};
  std::array<Reg, 2> colors_{};

  Reg* File(ir::Register r) {
    switch (r.file) {
      case ir::RegFile::kTemp:
        return r.index < temps_.size() ? &temps_[r.index] : nullptr;
      case ir::RegFile::kTexture:
        return !v14_ && r.index < textures_.size() ? &textures_[r.index] : nullptr;
      case ir::RegFile::kConst:
        return r.index < constants_.size() ? &constants_[r.index] : nullptr;
      case ir::RegFile::kInput:
        return r.index < colors_.size() ? &colors_[r.index] : nullptr;
    }
    return nullptr;
  }

  // The register component source `s` reads for result channel `channel`, before the modifier.
  ValueFacts Raw(const ir::SrcOperand& s, int channel) {
    const Reg* reg = File(s.reg);
    if (!reg) return ValueFacts::Unknown();
    return (*reg)[size_t(ir::SwizzleComponent(s.swizzle, channel))];
  }

  ValueFacts Source(const ir::SrcOperand& s, int channel) {
    return ModifiedFacts(Raw(s, channel), s.mod, m_, grid_);
  }

  // A texture instruction whose result is a quantized fetch or texture coordinate (semantics.h
  // Fetched, TexcoordValue: Dequantize(Round(x * S)), a grid value or +-inf/NaN) keeps only its
  // clamp: the range's bounds are grid values, so the clamped result is one and the Store's
  // quantization returns it unchanged. The others keep the whole Store.
  StorePlan TexturePlan(Opcode op, StorePlan full) const {
    bool quantized = false;
    if (IsPlainFetch(op))
      quantized = m_.quantize_texture_fetches;
    else if (op == Opcode::kTexcoord || op == Opcode::kTexcrd)
      quantized = m_.quantize_texcoords;
    if (quantized && m_.quantizes() && m_.clamp_range && grid_.fixed_point) full.quantize = false;
    return full;
  }

  // Whether `op`'s result is a fetch from the stage of its destination and nothing more (not
  // texbeml, whose luminance scales it): what quantize_texture_fetches quantizes.
  static bool IsPlainFetch(Opcode op) {
    switch (op) {
      case Opcode::kTex:
      case Opcode::kTexbem:
      case Opcode::kTexreg2ar:
      case Opcode::kTexreg2gb:
      case Opcode::kTexreg2rgb:
      case Opcode::kTexm3x2tex:
      case Opcode::kTexm3x3tex:
      case Opcode::kTexm3x3spec:
      case Opcode::kTexm3x3vspec:
      case Opcode::kTexdp3tex:
      case Opcode::kTexld:
        return true;
      default:
        return false;
    }
  }

  // The result of a `texcoord` or `texcrd` (without _dz/_dw) whose coordinate the draw states
  // (DrawFacts::texcoords), as the executors compute it: texcoord saturates x, y, z and gives
  // w = 1, texcrd swizzles; both then take TexcoordValue. False when it is not known.
  bool KnownCoordinate(const ir::Instruction& inst, Reg* result) const {
    float v[4];
    if (inst.op == Opcode::kTexcoord) {
      const auto& t = facts_.texcoords[inst.dst.reg.index % facts_.texcoords.size()];
      if (!t) return false;
      for (int c = 0; c < 4; ++c) v[c] = c < 3 ? Saturate((*t)[size_t(c)]) : 1.0f;
    } else if (inst.op == Opcode::kTexcrd && inst.num_src > 0 &&
               inst.src[0].mod == ir::SrcMod::kNone &&
               inst.src[0].reg.file == ir::RegFile::kTexture) {
      const auto& t = facts_.texcoords[inst.src[0].reg.index % facts_.texcoords.size()];
      if (!t) return false;
      for (int c = 0; c < 4; ++c) v[c] = (*t)[size_t(ir::SwizzleComponent(inst.src[0].swizzle, c))];
    } else {
      return false;
    }
    for (int c = 0; c < 4; ++c)
      (*result)[size_t(c)] = ExactlyOn(TexcoordValue(v[c], m_), m_, grid_);
    return true;
  }

  // TexturePlan, and for a plain fetch from a stage the draw's facts bound, or a texture
  // coordinate they state, the facts of the result (in `result`) and the steps they leave.
  StorePlan FetchPlan(const ir::Instruction& inst, StorePlan full, Reg* result) const {
    StorePlan plan = TexturePlan(inst.op, full);
    if (KnownCoordinate(inst, result)) {
      bool below = false, above = false, off_grid = false;
      for (int c = 0; c < 4; ++c) {
        if (!(inst.dst.mask & (1u << c))) continue;
        const ValueFacts& x = (*result)[size_t(c)];
        below |= m_.clamp_range && (x.maybe_nan || x.lo < m_.range_min);
        above |= m_.clamp_range && (x.maybe_nan || x.hi > m_.range_max);
        off_grid |= !x.on_grid;
      }
      plan.clamp_below = below;
      plan.clamp_above = above;
      plan.clamp = below || above;
      plan.quantize = plan.quantize && off_grid;
      return plan;
    }
    if (!IsPlainFetch(inst.op)) return plan;
    const DrawFacts::Range r = facts_.fetch[inst.dst.reg.index % facts_.fetch.size()];
    if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo <= r.hi)) return plan;
    const bool on_grid = m_.quantize_texture_fetches && m_.quantizes() && grid_.fixed_point;
    ValueFacts x = ValueFacts::Within(r.lo, r.hi, on_grid);
    x.maybe_nan = r.maybe_nan;
    result->fill(x);
    // The lower side, Max(x, range_min), also turns NaN into range_min (semantics.h Max).
    plan.clamp_below = m_.clamp_range && (x.maybe_nan || x.lo < m_.range_min);
    plan.clamp_above = m_.clamp_range && x.hi > m_.range_max;
    plan.clamp = plan.clamp_below || plan.clamp_above;
    return plan;
  }

  StorePlan Plan(const ir::Instruction& inst, Reg* result) {
    const bool quantize = m_.quantize_register_writes && m_.quantizes();
    const StorePlan full{m_.clamp_range, quantize};
    result->fill(ValueFacts::Unknown());
    if (!inst.has_dst || inst.op == Opcode::kNop)
      return StorePlan{false, false, false, false, false};
    if (ir::IsTexture(inst.op)) return FetchPlan(inst, full, result);
    ValueFacts src[3][4], raw[3][4];
    for (int s = 0; s < inst.num_src && s < 3; ++s)
      for (int c = 0; c < 4; ++c) {
        raw[s][c] = Raw(inst.src[size_t(s)], c);
        src[s][c] = Source(inst.src[size_t(s)], c);
      }
    StorePlan plan{false, false, codes_ && RunsOnCodes(inst, raw, m_), false, false};
    for (int c = 0; c < 4; ++c) {
      const ValueFacts x = ResultFacts(inst, src, c, grid_);
      (*result)[size_t(c)] = x;
      if (!(inst.dst.mask & (1u << c))) continue;
      if (m_.clamp_range && (!Bounded(x) || x.lo < m_.range_min)) plan.clamp_below = true;
      if (m_.clamp_range && (!Bounded(x) || x.hi > m_.range_max)) plan.clamp_above = true;
      if (quantize && !x.on_grid) plan.quantize = true;
    }
    plan.clamp = plan.clamp_below || plan.clamp_above;
    return plan;
  }

  void Write(const ir::Instruction& inst, const Reg& result) {
    if (!inst.has_dst || inst.op == Opcode::kNop) return;
    Reg* reg = File(inst.dst.reg);
    if (!reg || inst.dst.reg.file == ir::RegFile::kConst ||
        inst.dst.reg.file == ir::RegFile::kInput)
      return;
    // Only the instructions that write their destination change it (texkill, texdepth and
    // the texm pads read or reserve it). A texture instruction's value is a Store result
    // (unknown but for a fetch the draw's facts bound).
    const ir::DstUse use = ir::Info(inst.op).dst;
    if (use != ir::DstUse::kMasked && use != ir::DstUse::kWhole) return;
    for (int c = 0; c < 4; ++c) {
      if (!(inst.dst.mask & (1u << c))) continue;
      (*reg)[size_t(c)] = Stored(result[size_t(c)], m_, grid_);
    }
  }
};

}  // namespace

ValueFacts ValueFacts::Unknown() {
  return ValueFacts{-kInf, kInf, true, false};
}

ValueFacts ValueFacts::Exactly(float x, const NumericModel& m) {
  return ExactlyOn(x, m, CheckGrid(m));
}

ValueFacts ValueFacts::Within(float lo, float hi, bool on_grid) {
  return ValueFacts{lo, hi, false, on_grid};
}

namespace {

GridFacts ComputeGrid(const NumericModel& m) {
  GridFacts g;
  if (!m.quantizes() || !m.clamp_range || !std::isfinite(m.range_min) ||
      !std::isfinite(m.range_max) || !(m.range_min < m.range_max))
    return g;
  const double kmin = std::ceil(double(m.range_min) * m.scale);
  const double kmax = std::floor(double(m.range_max) * m.scale);
  if (!(kmax - kmin < double(1 << 18))) return g;
  const QuantizeStep step = QuantizeStepOf(m.scale);
  auto on_grid = [&](float x) {
    const double k = double(x) * m.scale;
    return k == std::round(k) && Dequantize(float(k), step) == x;
  };
  bool fixed = on_grid(m.range_min) && on_grid(m.range_max) && on_grid(0.0f) && on_grid(1.0f);
  bool neg = true, dbl = true;
  for (double k = kmin; k <= kmax && fixed; ++k) {
    const float d = Dequantize(float(k), step);
    if (Quantize(d, m) != d) fixed = false;
    if (-k >= kmin && -k <= kmax && Dequantize(float(-k), step) != -d) neg = false;
    for (double f = 2; f <= 8; f *= 2)
      if (k * f >= kmin && k * f <= kmax && Dequantize(float(k * f), step) != d * float(f))
        dbl = false;
  }
  g.fixed_point = fixed;
  g.negation = fixed && neg;
  g.doubling = fixed && dbl;
  if (!fixed) return g;
  // Whether the float value y is what a register holds for code e once clamped: the grid
  // value of e inside the range, beyond the bound outside it.
  auto is_code = [&](float y, double e) {
    if (e > kmax) return y >= m.range_max;
    if (e < kmin) return y <= m.range_min;
    return y == Dequantize(float(e), step);
  };
  // With a step of a power of two every grid value is k * step exactly.
  const bool exact = step.lo == 0.0f && std::max(kmax, -kmin) < double(1 << 22);
  // The source modifiers, each an affine map of the code where the scale is a whole number.
  const double scale = m.scale;
  const bool whole = scale == std::floor(scale);
  const bool even = whole && std::fmod(scale, 2.0) == 0.0;
  for (int mod = 0; mod < int(g.modifier.size()); ++mod) {
    const auto sm = ir::SrcMod(mod);
    double a = 1, b = 0;  // e = a * k + b
    bool defined = true;
    switch (sm) {
      case ir::SrcMod::kBias:
      case ir::SrcMod::kBiasNeg:
        defined = even;
        b = -scale / 2;
        break;
      case ir::SrcMod::kBx2:
      case ir::SrcMod::kBx2Neg:
        defined = whole;
        a = 2, b = -scale;
        break;
      case ir::SrcMod::kComp:
        defined = whole;
        a = -1, b = scale;
        break;
      case ir::SrcMod::kX2:
      case ir::SrcMod::kX2Neg:
        a = 2;
        break;
      default:
        defined = false;  // none, neg, dz, dw: handled by the other facts
        break;
    }
    if (sm == ir::SrcMod::kBiasNeg || sm == ir::SrcMod::kBx2Neg || sm == ir::SrcMod::kX2Neg)
      a = -a, b = -b;
    bool holds = defined;
    // With a step of a power of two, k * step, 0.5 and 1 are multiples of the step below 2^24
    // of it: x - 0.5, 2 * x, 1 - x and their negations are exact, and so is every mapped code.
    for (double k = kmin; k <= kmax && holds && !exact; ++k)
      holds = is_code(ApplySrcMod(Dequantize(float(k), step), sm), a * k + b);
    g.modifier[size_t(mod)] = holds;
  }
  // Sums of two grid values of [-1, 1] (fixed8: 511 codes, so 261,121 pairs). With a step of
  // a power of two every grid value is k * step exactly, and so is the sum of two of them (a
  // whole number of steps below 2^24): no pair needs checking.
  const double band = std::min({std::floor(scale), kmax, -kmin});
  if (exact) {
    g.addition = true;
    g.band = std::min(m.range_max, -m.range_min);
  } else if (band >= 1 && 2 * band + 1 <= 1025) {
    std::vector<float> d(size_t(2 * band + 1));
    for (size_t i = 0; i < d.size(); ++i) d[i] = Dequantize(float(double(i) - band), step);
    bool add = true;
    for (size_t i = 0; i < d.size() && add; ++i)
      for (size_t j = 0; j < d.size() && add; ++j)
        add = is_code(d[i] + d[j], double(i) + double(j) - 2 * band);
    g.addition = add;
    if (add) g.band = d.back();
  }
  g.codes = GridAdmitsCodes(m);
  return g;
}

}  // namespace

GridFacts CheckGrid(const NumericModel& m) {
  // The exhaustive check takes up to a millisecond (fixed12: 65,536 codes); a process sees few
  // distinct grids, so each is checked once.
  if (std::isnan(m.scale) || std::isnan(m.range_min) || std::isnan(m.range_max))
    return ComputeGrid(m);  // no order for the key; such a model has no grid facts anyway
  using Key = std::tuple<float, float, float, Rounding, bool>;
  static std::mutex mutex;
  static std::map<Key, GridFacts> known;
  const Key key{m.scale, m.range_min, m.range_max, m.rounding, m.clamp_range};
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = known.find(key); it != known.end()) return it->second;
  }
  const GridFacts g = ComputeGrid(m);
  std::lock_guard<std::mutex> lock(mutex);
  if (known.size() < 64) known.emplace(key, g);
  return g;
}

ValueFacts ModifiedFacts(ValueFacts x, ir::SrcMod mod, const NumericModel& m,
                         const GridFacts& grid) {
  if (!Bounded(x)) return ValueFacts::Unknown();
  const float a = ApplySrcMod(x.lo, mod), b = ApplySrcMod(x.hi, mod);
  ValueFacts r = Range(std::min(a, b), std::max(a, b), false);
  switch (mod) {
    case ir::SrcMod::kNone:
    case ir::SrcMod::kDz:
    case ir::SrcMod::kDw:
      r.on_grid = x.on_grid;
      break;
    case ir::SrcMod::kNeg:
      // -x of a value beyond an asymmetric range may land inside it, off the grid.
      r.on_grid = x.on_grid && grid.negation && InRange(x, m);
      break;
    default:
      // bias, bx2, comp, x2 and their negations: grid values where GridFacts::modifier proves
      // it for every code of the range (a result beyond the range lies beyond its bound).
      r.on_grid = x.on_grid && grid.modifier[size_t(mod)] && InRange(x, m);
      break;
  }
  return r;
}

ValueFacts ResultFacts(const ir::Instruction& inst, const ValueFacts (&src)[3][4], int channel,
                       const GridFacts& grid) {
  const int c = channel;
  ValueFacts x;
  switch (inst.op) {
    case Opcode::kMov:
      x = src[0][c];
      break;
    case Opcode::kAdd:
      x = Add(src[0][c], src[1][c], grid);
      break;
    case Opcode::kSub:
      x = Sub(src[0][c], src[1][c], grid);
      break;
    case Opcode::kMul:
      x = Mul(src[0][c], src[1][c]);
      break;
    case Opcode::kMad:
      x = Add(Mul(src[0][c], src[1][c]), src[2][c]);
      break;
    case Opcode::kLrp: {
      const ValueFacts one = ValueFacts::Within(1.0f, 1.0f, false);
      x = Add(Mul(src[0][c], src[1][c]), Mul(Sub(one, src[0][c]), src[2][c]));
      break;
    }
    case Opcode::kDp3:
    case Opcode::kDp4:
      x = Add(Add(Mul(src[0][0], src[1][0]), Mul(src[0][1], src[1][1])), Mul(src[0][2], src[1][2]));
      if (inst.op == Opcode::kDp4) x = Add(x, Mul(src[0][3], src[1][3]));
      break;
    case Opcode::kCnd:
    case Opcode::kCmp:
      x = Union(src[1][c], src[2][c]);
      break;
    default:
      return ValueFacts::Unknown();
  }
  if (inst.shift != 0) x = Scale(x, ShiftFactor(inst.shift), grid);
  if (inst.saturate) x = Saturated(x, grid);
  return x;
}

ProgramPlan PlanProgram(const ir::Program& program, const NumericModel& model,
                        const DrawFacts& facts) {
  Analysis analysis(program, model, facts);
  ProgramPlan plan;
  plan.stores = analysis.Run();
  const auto& r0 = analysis.Temp(0);
  plan.output_on_grid =
      model.scale == 255.0f && model.quantize_register_writes && model.quantizes() &&
      std::all_of(r0.begin(), r0.end(), [](const ValueFacts& f) { return f.on_grid; });
  return plan;
}

std::vector<StorePlan> PlanStores(const ir::Program& program, const NumericModel& model,
                                  const DrawFacts& facts) {
  return PlanProgram(program, model, facts).stores;
}

bool EndsOnOutputGrid(const ir::Program& program, const NumericModel& model) {
  return PlanProgram(program, model).output_on_grid;
}

}  // namespace ps1x::sem
