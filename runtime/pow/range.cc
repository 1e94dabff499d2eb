#include "runtime/pow/range.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <mutex>

namespace ps1x::pow {
namespace {

struct ModifierName {
  std::string_view name;
  int shift;
};

constexpr ModifierName kModifierNames[] = {
    {"none", 0}, {"x1", 0}, {"x2", 1}, {"x4", 2}, {"x8", 3}, {"d2", -1}, {"d4", -2}, {"d8", -3},
};

std::string Trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  std::string out(s.substr(b, e - b));
  for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

// Relative precision of LargestExponent.
constexpr double kExponentPrecision = 1e-9;

std::optional<double> SearchLargestExponent(const MultiplierTable& t);

}  // namespace

std::string MultiplierTable::ToString() const {
  std::string out;
  for (size_t i = 0; i < shifts.size(); ++i) {
    if (i) out += ',';
    out += shifts[i] == 0 ? std::string("none") : std::string(ShiftSuffix(shifts[i]).substr(1));
  }
  return out;
}

MultiplierTable UniformTable(int m, int shift) {
  return MultiplierTable{std::vector<int>(SquaringsOf(m) + 1, shift)};
}

int MaxShift(int version_code) {
  return version_code >= 14 ? 3 : 2;
}

std::string_view ShiftSuffix(int shift) {
  switch (shift) {
    case 1:
      return "_x2";
    case 2:
      return "_x4";
    case 3:
      return "_x8";
    case -1:
      return "_d2";
    case -2:
      return "_d4";
    case -3:
      return "_d8";
    default:
      return "";
  }
}

Result<MultiplierTable> ParseMultiplierTable(std::string_view list,
                                             std::optional<int> version_code) {
  auto fail = [](std::string message) {
    return Error{ErrorKind::kInvalidInput, std::move(message)};
  };
  MultiplierTable t;
  size_t pos = 0;
  while (true) {
    size_t comma = list.find(',', pos);
    std::string item =
        Trim(list.substr(pos, comma == std::string_view::npos ? list.npos : comma - pos));
    if (!item.empty() && item[0] == '_') item.erase(0, 1);
    const ModifierName* found = nullptr;
    for (const ModifierName& mn : kModifierNames)
      if (mn.name == item) found = &mn;
    if (!found)
      return fail("unknown multiplier '" + item +
                  "' in the multiplier table; use none, x2, x4, x8, d2, d4 or d8 separated by "
                  "commas");
    if (version_code && (found->shift > 2 || found->shift < -1) && *version_code < 14)
      return fail("the multiplier " + item + " needs ps.1.4; ps.1.0-1.3 allow none, x2, x4, d2");
    t.shifts.push_back(found->shift);
    if (t.shifts.size() > static_cast<size_t>(SquaringsOf(kMaxM) + 1))
      return fail(
          "the multiplier table has more than 8 entries (one mad and at most 7 "
          "squarings fit the 8 arithmetic slots)");
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return t;
}

double Log2Factor(const MultiplierTable& t) {
  // log2 K_i = s_i + 2 log2 K_(i-1).
  double l = 0;
  for (int s : t.shifts) l = 2 * l + s;
  return l;
}

double Factor(const MultiplierTable& t) {
  return std::exp2(Log2Factor(t));
}

double AbRange(const MultiplierTable& t) {
  return std::exp2(Log2Factor(t) / t.m());
}

double PeakIntermediate(const MultiplierTable& t) {
  // Register i holds K_i (A'x + B')^(2^i) = K_i / K^(2^i/m) * (Ax + B)^(2^i), and
  // 0 <= Ax + B <= 1 on [0, 1] when A >= 0 and A + B = 1.
  double log2_k = Log2Factor(t);
  double li = 0, peak = -1e300;
  for (size_t i = 0; i < t.shifts.size(); ++i) {
    li = 2 * li + t.shifts[i];
    peak = std::max(peak, li - log2_k * std::exp2(static_cast<double>(i)) / t.m());
  }
  return std::exp2(peak);
}

double MadPeak(const MultiplierTable& t) {
  return std::exp2(t.shifts.front() - Log2Factor(t) / t.m());
}

bool FitsRange(const PowerFit& fit, double ab_range) {
  return std::fabs(fit.a) <= ab_range && std::fabs(fit.b) <= ab_range;
}

std::optional<double> LargestExponent(const MultiplierTable& t) {
  // A pure function of the table costing about a hundred fits: remembered per table.
  static std::mutex mutex;
  static std::map<std::vector<int>, std::optional<double>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(t.shifts);
    if (it != cache.end()) return it->second;
  }
  std::optional<double> n = SearchLargestExponent(t);
  std::lock_guard<std::mutex> lock(mutex);
  cache.emplace(t.shifts, n);
  return n;
}

namespace {

std::optional<double> SearchLargestExponent(const MultiplierTable& t) {
  const int m = t.m();
  const double range = AbRange(t);
  auto fits = [&](double n) {
    Result<PowerFit> f = FitPower(n, m);
    return f && FitsRange(*f, range);
  };
  double lo = 1.0 + 1e-9;
  if (!fits(lo)) return std::nullopt;
  // Bracket: A grows roughly like n/m, so doubling finds a failing n quickly.
  double hi = 2.0;
  while (fits(hi)) {
    lo = hi;
    if (hi >= kMaxExponent) return kMaxExponent;
    hi = std::min(2 * hi, kMaxExponent);
  }
  while (hi - lo > kExponentPrecision * hi) {
    double mid = 0.5 * (lo + hi);
    if (fits(mid))
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace

}  // namespace ps1x::pow
