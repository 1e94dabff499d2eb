#include "frontend/semantics/code_domain.h"

#include <algorithm>
#include <cmath>

#include "frontend/semantics/semantics.h"

namespace ps1x::sem {
namespace {

using ir::Opcode;

constexpr double kU = 1.0 / 16777216.0;  // 2^-24, the unit roundoff of float32
constexpr double kWhole = 16777216.0;    // whole numbers below 2^24 are exact in float32

// A value as the bound of code_domain.h tracks it: magnitude and error bound, value units.
struct Term {
  double mag = 0;
  double err = 0;
};

Term Product(const Term& a, const Term& b) {
  return {a.mag * b.mag, a.mag * b.err + b.mag * a.err + a.err * b.err + a.mag * b.mag * kU};
}

Term Sum(const Term& a, const Term& b) {
  const double mag = a.mag + b.mag;
  return {mag, a.err + b.err + mag * kU};
}

// A source component after its modifier; false for the modifiers that leave whole codes. The
// magnitude is the modified interval's (each modifier is monotone, exact in double).
bool Modified(const ValueFacts& x, ir::SrcMod mod, Term* out) {
  if (x.maybe_nan || !std::isfinite(x.lo) || !std::isfinite(x.hi) || !x.on_grid) return false;
  const double lo = x.lo, hi = x.hi;
  const double m = std::max(std::fabs(lo), std::fabs(hi));
  const Term t{m, m * kU};
  auto mag = [&](double a, double b) { return std::max(std::fabs(a), std::fabs(b)); };
  switch (mod) {
    case ir::SrcMod::kNone:
    case ir::SrcMod::kNeg:
      *out = t;
      return true;
    case ir::SrcMod::kX2:
    case ir::SrcMod::kX2Neg:
      *out = {2 * t.mag, 2 * t.err};
      return true;
    case ir::SrcMod::kComp: {  // 1 - x, one rounding of the result
      const double r = mag(1 - lo, 1 - hi);
      *out = {r, t.err + r * kU};
      return true;
    }
    case ir::SrcMod::kBx2:
    case ir::SrcMod::kBx2Neg: {  // 2 (x - 0.5): x - 0.5 rounds, the doubling is exact
      const double r = mag(2 * (lo - 0.5), 2 * (hi - 0.5));
      *out = {r, 2 * t.err + r * kU};
      return true;
    }
    case ir::SrcMod::kBias:
    case ir::SrcMod::kBiasNeg:
    case ir::SrcMod::kDz:
    case ir::SrcMod::kDw:
      return false;
  }
  return false;
}

}  // namespace

bool GridAdmitsCodes(const NumericModel& m) {
  if (!m.quantizes() || !m.clamp_range || m.rounding != Rounding::kNearestEven) return false;
  const double s = m.scale;
  if (!std::isfinite(s) || s < 3 || s > 4095 || s != std::floor(s) || std::fmod(s, 2.0) != 1.0)
    return false;
  if (!std::isfinite(m.range_min) || !std::isfinite(m.range_max) ||
      !(m.range_min <= 0 && m.range_max >= 0))
    return false;
  const double kmin = double(m.range_min) * s, kmax = double(m.range_max) * s;
  if (kmin != std::floor(kmin) || kmax != std::floor(kmax)) return false;
  const double r = std::max({-double(m.range_min), double(m.range_max), 1.0});
  if (!((r * s + 1) * 4 * kU < 1 / (2 * s))) return false;
  // Every grid value is the float nearest to k / S (the error bound starts from that).
  const QuantizeStep step = QuantizeStepOf(m.scale);
  for (double k = std::min(kmin, -s); k <= std::max(kmax, s); ++k)
    if (Dequantize(float(k), step) != float(k / s)) return false;
  return true;
}

bool HasCodeDomain(const NumericModel& m) {
  return m.quantize_register_writes && CheckGrid(m).codes;
}

bool CodeResultIsWhole(ir::Opcode op) {
  switch (op) {
    case Opcode::kMov:
    case Opcode::kAdd:
    case Opcode::kSub:
    case Opcode::kCnd:
    case Opcode::kCmp:
      return true;
    default:
      return false;
  }
}

bool RunsOnCodes(const ir::Instruction& inst, const ValueFacts (&raw)[3][4],
                 const NumericModel& m) {
  switch (inst.op) {
    case Opcode::kMov:
    case Opcode::kAdd:
    case Opcode::kSub:
    case Opcode::kCnd:
    case Opcode::kCmp:
    case Opcode::kMul:
    case Opcode::kMad:
    case Opcode::kLrp:
    case Opcode::kDp3:
    case Opcode::kDp4:
      break;
    default:
      return false;
  }
  if (!inst.has_dst || inst.shift < 0 || inst.shift > 3 || inst.num_src > 3) return false;
  if (!HasCodeDomain(m)) return false;
  const double s = m.scale;
  const double r = std::max({-double(m.range_min), double(m.range_max), 1.0});
  const double scale = std::ldexp(1.0, inst.shift);
  const bool whole = CodeResultIsWhole(inst.op);
  const bool dot = inst.op == Opcode::kDp3 || inst.op == Opcode::kDp4;
  for (int c = 0; c < 4; ++c) {
    if (!dot && !(inst.dst.mask & (1u << c))) continue;
    // The sources' terms for result channel c (a dot product reads channels 0-3).
    Term src[3][4];
    for (int i = 0; i < inst.num_src; ++i)
      for (int k = 0; k < 4; ++k) {
        const int ch = dot ? k : c;
        if (dot && inst.op == Opcode::kDp3 && k == 3) continue;
        if (!Modified(raw[i][ch], inst.src[size_t(i)].mod, &src[i][k])) return false;
      }
    Term x;
    switch (inst.op) {
      case Opcode::kMov:
        x = src[0][c];
        break;
      case Opcode::kAdd:
      case Opcode::kSub:
        x = Sum(src[0][c], src[1][c]);
        break;
      case Opcode::kCnd:
      case Opcode::kCmp:
        // The test decides alike when src0's error stays below 1 / (2S) (0.5 and 0 lie at
        // least 1 / (2S) from every other code's value); the result is src1's or src2's value.
        if (!(src[0][c].err * (1 + 1.0 / 1024) < 0.5 / s)) return false;
        x = {std::max(src[1][c].mag, src[2][c].mag), std::max(src[1][c].err, src[2][c].err)};
        break;
      case Opcode::kMul:
        x = Product(src[0][c], src[1][c]);
        break;
      case Opcode::kMad:
        x = Sum(Product(src[0][c], src[1][c]), src[2][c]);
        break;
      case Opcode::kLrp: {
        const Term f = src[0][c];
        const Term g{1 + f.mag, f.err + (1 + f.mag) * kU};
        x = Sum(Product(f, src[1][c]), Product(g, src[2][c]));
        break;
      }
      default: {  // dp3, dp4
        x = Sum(Sum(Product(src[0][0], src[1][0]), Product(src[0][1], src[1][1])),
                Product(src[0][2], src[1][2]));
        if (inst.op == Opcode::kDp4) x = Sum(x, Product(src[0][3], src[1][3]));
        break;
      }
    }
    // Whole numbers formed on codes: codes of the sources (mag * S) and, for the second kind,
    // the numerator N (mag * S^2), every partial sum bounded by the terms' magnitudes.
    const double formed = whole ? x.mag * s : x.mag * s * s;
    if (!(formed < kWhole)) return false;
    // The float error in code units after the shift and the product by S, enlarged by
    // 2^-10 for the second-order terms the bound leaves out (each about u times a term).
    const double err = (x.err * scale * s + std::min(x.mag * scale, r) * s * kU) * (1 + 1.0 / 1024);
    const double limit = whole ? 0.5 : 0.5 / s;
    if (!(err < limit)) return false;
  }
  return true;
}

}  // namespace ps1x::sem
