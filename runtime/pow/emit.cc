#include "runtime/pow/emit.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ps1x::pow {
namespace {

std::string Lower(std::string_view s) {
  std::string out;
  for (char ch : s)
    if (!std::isspace(static_cast<unsigned char>(ch)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// a and b with the fewest significant digits (at least 4) that tell them apart.
std::pair<std::string, std::string> Distinct(double a, double b) {
  for (int digits = 4; digits < 17; ++digits) {
    char fa[64], fb[64];
    std::snprintf(fa, sizeof fa, "%.*g", digits, a);
    std::snprintf(fb, sizeof fb, "%.*g", digits, b);
    if (std::string(fa) != fb || digits == 16) return {fa, fb};
  }
  return {};
}

std::string VersionName(int code) {
  return "ps.1." + std::to_string(code - 10);
}

// Register range of ps.1.x temporaries a driver must at least provide (§2.4).
double RegisterRange(int version_code) {
  return version_code >= 14 ? 8.0 : 1.0;
}

// Read-port limits (§2.2): how many different t# / v# one instruction may read.
int TexturePorts(int version_code) {
  switch (version_code) {
    case 10:
      return 1;
    case 11:
      return 2;
    case 14:
      return 1;
    default:
      return 3;
  }
}
int ColorPorts(int version_code) {
  return version_code == 10 ? 1 : 2;
}

bool Fits(double n, const MultiplierTable& t) {
  Result<PowerFit> f = FitPower(n, t.m());
  return f && FitsRange(*f, AbRange(t));
}

// "n up to 52.87" for a table.
std::string Admits(const MultiplierTable& t) {
  std::optional<double> max_n = LargestExponent(t);
  return max_n ? "n up to " + Fmt("%.4g", *max_n) : std::string("no exponent");
}

// "4 (what)" for the mad's comment; the factor M_0.
std::string Scaled(int shift, const std::string& what) {
  return shift ? Fmt("%g", std::exp2(shift)) + " (" + what + ")" : what;
}

// The chain's register names: in ps.1.0-1.3 the texture of stage i is t<i>; in ps.1.4 a texld
// loads it into r<i>.
std::string RegisterOf(const Operand& op, int version_code) {
  std::string name;
  if (op.file == 't' && version_code >= 14)
    name = "r" + std::to_string(op.index);
  else
    name = std::string(1, op.file) + std::to_string(op.index);
  if (op.channel) name += std::string(".") + op.channel;
  return name;
}

}  // namespace

std::optional<int> ParseVersion(std::string_view text) {
  std::string s = Lower(text);
  if (s.rfind("ps.", 0) == 0 || s.rfind("ps_", 0) == 0) s.erase(0, 3);
  if (s.size() != 3 || s[0] != '1' || (s[1] != '.' && s[1] != '_') || s[2] < '0' || s[2] > '4')
    return std::nullopt;
  return 10 + (s[2] - '0');
}

std::string Operand::ToString() const {
  std::string s = std::string(1, file) + std::to_string(index);
  if (channel) s += std::string(".") + channel;
  return s;
}

Result<Operand> ParseOperand(std::string_view text, int version_code) {
  auto fail = [](std::string message) {
    return Error{ErrorKind::kInvalidInput, std::move(message)};
  };
  std::string s = Lower(text);
  Operand op;
  if (s.size() < 2 || (s[0] != 't' && s[0] != 'v') ||
      !std::isdigit(static_cast<unsigned char>(s[1])))
    return fail("operand '" + std::string(text) +
                "' is not a texture (t#) or colour (v#) register, e.g. t0 or v0.a");
  op.file = s[0];
  size_t i = 1;
  int index = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && index < 100)
    index = index * 10 + (s[i++] - '0');
  op.index = index;
  int limit = op.file == 'v' ? 2 : (version_code >= 14 ? 6 : 4);
  if (op.index >= limit)
    return fail("register " + std::string(1, op.file) + std::to_string(op.index) +
                " does not exist in " + VersionName(version_code) + " (" + op.file + "0-" +
                op.file + std::to_string(limit - 1) + ")");
  if (i < s.size()) {
    if (s[i] != '.' || i + 2 != s.size())
      return fail("operand '" + std::string(text) +
                  "' must be a register with at most one replicate selector, e.g. t0.a");
    char c = s[i + 1];
    switch (c) {
      case 'x':
        c = 'r';
        break;
      case 'y':
        c = 'g';
        break;
      case 'z':
        c = 'b';
        break;
      case 'w':
        c = 'a';
        break;
      default:
        break;
    }
    if (c != 'r' && c != 'g' && c != 'b' && c != 'a')
      return fail("unknown selector '." + std::string(1, s[i + 1]) + "'; use .r, .g, .b or .a");
    if (c != 'a' && version_code < 14)
      return fail("the selector ." + std::string(1, c) + " needs ps.1.4 here (ps.1.0-1.3 " +
                  "replicate only .a onto a full destination); use .a or --version ps.1.4");
    op.channel = c;
  }
  return op;
}

std::string FormatConstant(double v) {
  // Clamped first, so the 6-decimal rounding cannot leave [-1, 1] (+-1 print exactly).
  std::string s = Fmt("%.6f", std::clamp(v, -1.0, 1.0));
  if (s == "-0.000000") s = "0.000000";
  return s;
}

std::string SuggestFit(double n, const MultiplierTable& t, int version_code) {
  const int max_shift = MaxShift(version_code);
  // Same m with the strongest uniform table of the version.
  MultiplierTable strongest = UniformTable(t.m(), max_shift);
  if (strongest != t && Fits(n, strongest))
    return "use " + strongest.ToString() + " (" + Admits(strongest) + ")";
  std::string out;
  for (int m = t.m() * 2; m <= kMaxM; m *= 2) {
    MultiplierTable c = UniformTable(m, std::min(2, max_shift));
    if (!Fits(n, c)) c = UniformTable(m, max_shift);
    if (Fits(n, c)) {
      out = "use m = " + std::to_string(m) + " with " + c.ToString() + " (" + Admits(c) + ")";
      break;
    }
  }
  if (version_code < 14) {
    MultiplierTable x8 = UniformTable(t.m(), 3);
    if (Fits(n, x8))
      out += std::string(out.empty() ? "use" : ", or") + " ps.1.4 with " + x8.ToString() + " (" +
             Admits(x8) + ")";
  }
  if (out.empty()) out = "no multiplier table of " + VersionName(version_code) + " admits it";
  return out;
}

Result<EmittedShader> EmitPowerShader(const EmitRequest& req) {
  auto fail = [](ErrorKind kind, std::string message) { return Error{kind, std::move(message)}; };
  const int v = req.version_code;
  if (v < 10 || v > 14) return fail(ErrorKind::kInvalidRequest, "the version must be ps.1.0-1.4");
  if (!IsValidM(req.m))
    return fail(ErrorKind::kInvalidRequest, "m must be a power of two from 1 to " +
                                                std::to_string(kMaxM) + " (got " +
                                                std::to_string(req.m) + ")");
  EmittedShader out;
  out.table = req.table ? *req.table : DefaultTable(req.m);
  const MultiplierTable& table = out.table;
  if (table.m() != req.m)
    return fail(ErrorKind::kInvalidRequest, "the multiplier table " + table.ToString() + " has " +
                                                std::to_string(table.shifts.size()) +
                                                " entries but m = " + std::to_string(req.m) +
                                                " needs " + std::to_string(SquaringsOf(req.m) + 1) +
                                                " (the mad and log2(m) squarings)");
  for (int s : table.shifts)
    if (s > MaxShift(v) || s < (v >= 14 ? -3 : -1))
      return fail(ErrorKind::kInvalidRequest, "the multiplier table " + table.ToString() +
                                                  " uses a modifier that " + VersionName(v) +
                                                  " does not have (x8, d4 and d8 need ps.1.4)");
  if (!req.n && !req.per_pixel)
    return fail(ErrorKind::kInvalidRequest,
                "a constant exponent needs n; give n or a per-pixel exponent source");
  if (req.n) {
    Result<PowerFit> fit = FitPower(*req.n, req.m);
    if (!fit) return fail(ErrorKind::kInvalidRequest, fit.error().message);
    out.fit = *fit;
  }

  // The chain must stay inside the register range: the `mad` carries _sat (it clamps to
  // [0, 1]) and every squaring must stay within the version's range.
  out.ab_range = AbRange(table);
  if (MadPeak(table) > 1.0 + 1e-12)
    return fail(ErrorKind::kLimit,
                "the multiplier table " + table.ToString() + " makes the mad reach " +
                    Fmt("%.4g", MadPeak(table)) +
                    ", which _sat clamps to 1; put the larger multipliers on later instructions");
  if (PeakIntermediate(table) > RegisterRange(v) * (1.0 + 1e-12))
    return fail(ErrorKind::kLimit,
                "the multiplier table " + table.ToString() + " makes a squaring reach " +
                    Fmt("%.4g", PeakIntermediate(table)) + ", outside the register range +-" +
                    Fmt("%g", RegisterRange(v)) + " of " + VersionName(v));

  if (out.fit && !FitsRange(*out.fit, out.ab_range)) {
    std::optional<double> max_n = LargestExponent(table);
    std::string largest =
        max_n ? "the largest exponent it admits is " + Distinct(*max_n, *req.n).first
              : "it admits no exponent";
    const auto [a, range] = Distinct(out.fit->a, out.ab_range);
    return fail(ErrorKind::kLimit, "exponent " + Fmt("%.10g", *req.n) +
                                       " does not fit the multiplier table " + table.ToString() +
                                       ": A = " + a + " is outside the range +-" + range +
                                       " that constants in [-1, 1] reach; " + largest + "; " +
                                       SuggestFit(*req.n, table, v));
  }
  if (req.per_pixel && out.ab_range < 1.0)
    return fail(
        ErrorKind::kLimit,
        "a per-pixel exponent needs the constant K^(-1/m) = " + Fmt("%.4g", 1.0 / out.ab_range) +
            " within [-1, 1]; the multiplier table " + table.ToString() + " scales down too much");

  // Texture loads: each stage read once, in increasing register order (ps.1.0-1.3 rule).
  std::vector<int> stages;
  for (const Operand* op : {&req.input, req.per_pixel ? &*req.per_pixel : nullptr})
    if (op && op->file == 't') stages.push_back(op->index);
  std::sort(stages.begin(), stages.end());
  stages.erase(std::unique(stages.begin(), stages.end()), stages.end());

  std::vector<std::string> tex_lines, arith_lines;
  for (int s : stages) {
    std::string i = std::to_string(s);
    tex_lines.push_back(v >= 14 ? "texld r" + i + ", t" + i : "tex t" + i);
  }

  const int l = SquaringsOf(req.m);
  const std::string mad = "mad" + std::string(ShiftSuffix(table.shifts[0])) + "_sat";
  std::string x = RegisterOf(req.input, v);
  const double s = 1.0 / out.ab_range;  // K^(-1/m)
  std::string defs;
  if (!req.per_pixel) {
    out.a_prime = req.constants ? (*req.constants)[0] : out.fit->a * s;
    out.b_prime = req.constants ? (*req.constants)[1] : out.fit->b * s;
    std::string a = FormatConstant(out.a_prime), b = FormatConstant(out.b_prime);
    defs = "def c0, " + a + ", " + a + ", " + a + ", " + a + " ; A'\n" + "def c1, " + b + ", " + b +
           ", " + b + ", " + b + " ; B'\n";
    arith_lines.push_back(mad + " r0, c0, " + x + ", c1 ; " + Scaled(table.shifts[0], "A'x + B'") +
                          ", _sat makes it 0 below the cut-off");
  } else {
    out.constant = s;
    if (out.fit) out.a_prime = out.fit->a * s;
    std::string c = FormatConstant(s);
    defs = "def c0, " + c + ", " + c + ", " + c + ", " + c + " ; K^(-1/m)\n";
    // In ps.1.0 (one t# and one v# port) A' and x may not both be read by one instruction;
    // a copy into r1 frees the port.
    const Operand& pp = *req.per_pixel;
    bool two_registers = pp.file == req.input.file && pp.index != req.input.index;
    bool needs_copy =
        v < 14 && two_registers && (pp.file == 't' ? TexturePorts(v) : ColorPorts(v)) < 2;
    std::string a_src = RegisterOf(pp, v);
    if (needs_copy) {
      arith_lines.push_back("mov r1, " + Operand{pp.file, pp.index, 0}.ToString() +
                            " ; one read port: copy A' first");
      a_src = "r1" + (pp.channel ? std::string(".") + pp.channel : std::string());
    }
    arith_lines.push_back(mad + " r0, -" + a_src + ", 1-" + x + ", c0 ; " +
                          Scaled(table.shifts[0], "K^(-1/m) - A'(1 - x) = A'x + B'") +
                          ", 0 below the cut-off");
  }
  for (int i = 1; i <= l; ++i)
    arith_lines.push_back("mul" + std::string(ShiftSuffix(table.shifts[i])) + " r0, r0, r0");

  out.arith_slots = static_cast<int>(arith_lines.size());
  out.texture_slots = static_cast<int>(tex_lines.size());
  if (out.arith_slots > 8)
    return fail(ErrorKind::kLimit,
                "the program needs " + std::to_string(out.arith_slots) +
                    " arithmetic instructions but ps.1.x has 8 arithmetic slots; use a smaller m");

  std::string t;
  t += VersionName(v) + "\n";
  t += "; x^n ~ max(A x + B, 0)^m, m = " + std::to_string(req.m) + " (" + std::to_string(l) +
       " squaring" + (l == 1 ? "" : "s") + "), x = " + req.input.ToString() + "\n";
  if (out.fit)
    t += "; n = " + Fmt("%.10g", out.fit->n) + ": A = " + Fmt("%.6f", out.fit->a) +
         ", B = " + Fmt("%.6f", out.fit->b) + ", max |error| " + Fmt("%.6f", out.fit->max_error) +
         " (real-number constants)\n";
  t += "; multipliers " + table.ToString() + ": K = " + Fmt("%g", Factor(table)) +
       ", constants are A/K^(1/m), B/K^(1/m) with K^(1/m) = " + Fmt("%.6f", out.ab_range) + "\n";
  if (req.per_pixel) {
    t += "; A' = A/K^(1/m) per pixel in " + req.per_pixel->ToString() + "; this table admits " +
         Admits(table) + "\n";
    if (out.fit) {
      long code = std::lround(std::clamp(out.a_prime, 0.0, 1.0) * 255.0);
      t += "; for n = " + Fmt("%.10g", out.fit->n) + " store A' = " + Fmt("%.6f", out.a_prime) +
           " (8-bit code " + std::to_string(code) + ")\n";
    }
  }
  t += defs;
  for (const std::string& line : tex_lines) t += line + "\n";
  for (const std::string& line : arith_lines) t += line + "\n";
  t += "; " + std::to_string(out.arith_slots) + " arithmetic, " +
       std::to_string(out.texture_slots) + " texture slots\n";
  out.text = std::move(t);
  return out;
}

}  // namespace ps1x::pow
