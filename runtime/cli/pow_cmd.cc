// `ps1x pow fit|range|emit`: the non-integer power function x^n ~ max(A x + B, 0)^m.
//
//   ps1x pow fit   --n N --m M [--json]
//   ps1x pow range --modifiers LIST [--m M] [--version ps.1.x] [--json]
//   ps1x pow emit  --m M --version ps.1.x --input OPERAND [--n N] [--per-pixel SOURCE]
//                  [--modifiers LIST] [-o OUT]
//   ps1x pow optimize --n N --m M [--precision P] [--version ps.1.x] [--modifiers LIST]
//                  [--window W] [-o OUT] [--json]     (with the reference interpreter)
//
// Exit codes: 0 success, 1 the request cannot be met (the exponent does not fit the
// multiplier table or the slots), 2 bad usage (malformed or out-of-range arguments, an output
// file that cannot be written).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ps1x/ps1x_compile.h"
#include "ps1x/ps1x_pow.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

struct PowOptions {
  double n = 0;
  int m = 0;
  bool json = false;
  std::string modifiers;
  std::string version;
  std::string input;
  std::string per_pixel;
  std::string output;
  std::string precision = "default";
  int window = 6;
};

int UsageError(const std::string& message) {
  std::fprintf(stderr, "ps1x: error: %s\n", message.c_str());
  return kExitUsage;
}

void PrintJson(const nlohmann::json& j) {
  std::string s = j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  s += '\n';
  std::fwrite(s.data(), 1, s.size(), stdout);  // checked when the command ends (main.cc)
}

// A short aligned table: one "key  value" row per entry.
void PrintTable(const std::vector<std::pair<std::string, std::string>>& rows) {
  size_t width = 0;
  for (const auto& [key, value] : rows) width = std::max(width, key.size());
  for (const auto& [key, value] : rows)
    std::printf("%-*s  %s\n", static_cast<int>(width), key.c_str(), value.c_str());
}

std::string Num(double v, const char* format = "%.9g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

int RunFit(const PowOptions& o) {
  const PowerFitResult fitted = FitPower(o.n, o.m);
  if (!fitted.ok()) return UsageError(fitted.error);
  const PowerFit* fit = &fitted.fit;
  if (o.json) {
    PrintJson({{"n", fit->n},
               {"m", fit->m},
               {"A", fit->a},
               {"B", fit->b},
               {"k", fit->k},
               {"max_error", fit->max_error},
               {"x_at_max", {fit->x_at_max[0], fit->x_at_max[1]}}});
    return kExitOk;
  }
  PrintTable({{"n", Num(fit->n)},
              {"m", std::to_string(fit->m)},
              {"A", Num(fit->a)},
              {"B", Num(fit->b)},
              {"k", Num(fit->k)},
              {"cut-off", Num(fit->cutoff)},
              {"max_error", Num(fit->max_error)},
              {"x_at_max", Num(fit->x_at_max[0]) + "  " + Num(fit->x_at_max[1])}});
  return kExitOk;
}

// The table has one entry per instruction: the mad and log2(m) squarings.
std::optional<std::string> TableLengthError(const MultiplierTable& t, int m) {
  if (MultiplierTableM(t) == m) return std::nullopt;
  return "--m " + std::to_string(m) + " needs " + std::to_string(PowerSquarings(m) + 1) +
         " multipliers (the mad and log2(m) squarings), but the list has " +
         std::to_string(t.shifts.size());
}

std::string BadM(int m) {
  return "m must be a power of two from 1 to " + std::to_string(kMaxPowerM) + " (got " +
         std::to_string(m) + ")";
}

int RunRange(const PowOptions& o, bool has_m) {
  std::optional<int> version;
  if (!o.version.empty()) {
    version = ParseShaderVersion(o.version);
    if (!version) return UsageError("unknown version '" + o.version + "'; use ps.1.0 ... ps.1.4");
  }
  const MultiplierTableResult parsed = ParseMultiplierTable(o.modifiers, version.value_or(0));
  if (!parsed.ok()) return UsageError(parsed.error);
  const MultiplierTable& table = parsed.table;
  if (has_m && !IsValidPowerM(o.m)) return UsageError(BadM(o.m));
  if (has_m)
    if (std::optional<std::string> why = TableLengthError(table, o.m)) return UsageError(*why);
  const MultiplierRange range = DescribeMultiplierTable(table);
  if (!range.ok()) return UsageError(range.error);
  const std::optional<double>& max_n = range.max_n;
  const std::string list = MultiplierTableText(table);
  if (o.json) {
    nlohmann::json mods = nlohmann::json::array();
    for (size_t p = 0, c; p <= list.size(); p = c + 1) {
      c = list.find(',', p);
      if (c == std::string::npos) c = list.size();
      mods.push_back(list.substr(p, c - p));
    }
    PrintJson({{"m", range.m},
               {"modifiers", mods},
               {"K", range.factor},
               {"ab_range", range.ab_range},
               {"max_n", max_n ? nlohmann::json(*max_n) : nlohmann::json(nullptr)},
               {"peak_intermediate", range.peak_intermediate}});
    return kExitOk;
  }
  PrintTable({{"m", std::to_string(range.m)},
              {"modifiers", list},
              {"K", Num(range.factor)},
              {"ab_range", Num(range.ab_range)},
              {"max_n", max_n ? Num(*max_n) : std::string("none (no exponent fits)")},
              {"peak_intermediate", Num(range.peak_intermediate)}});
  return kExitOk;
}

int RunEmit(const PowOptions& o, bool has_n) {
  PowerShaderRequest req;
  std::optional<int> version = ParseShaderVersion(o.version);
  if (!version) return UsageError("unknown version '" + o.version + "'; use ps.1.0 ... ps.1.4");
  req.version_code = *version;
  req.m = o.m;
  if (has_n) req.n = o.n;
  const PowerOperandResult input = ParsePowerOperand(o.input, *version);
  if (!input.ok()) return UsageError("--input: " + input.error);
  req.input = input.operand;
  if (!o.per_pixel.empty()) {
    const PowerOperandResult pp = ParsePowerOperand(o.per_pixel, *version);
    if (!pp.ok()) return UsageError("--per-pixel: " + pp.error);
    req.per_pixel = pp.operand;
  }
  if (!IsValidPowerM(o.m)) return UsageError(BadM(o.m));
  if (!o.modifiers.empty()) {
    const MultiplierTableResult table = ParseMultiplierTable(o.modifiers, *version);
    if (!table.ok()) return UsageError("--modifiers: " + table.error);
    if (std::optional<std::string> why = TableLengthError(table.table, o.m))
      return UsageError("--modifiers: " + *why);
    req.table = table.table;
  }
  const PowerShader shader = EmitPowerShader(req);
  if (!shader.ok()) {
    std::fprintf(stderr, "ps1x: error: %s\n", shader.error.c_str());
    return shader.status == PowerStatus::kDoesNotFit ? kExitInvalidInput : kExitUsage;
  }
  return WriteOutput(o.output, shader.text) ? kExitOk : kExitUsage;
}

int RunOptimize(const PowOptions& o) {
  PowerOptimizeRequest req;
  req.n = o.n;
  req.m = o.m;
  req.precision = o.precision;
  req.window = o.window;
  std::optional<int> version = ParseShaderVersion(o.version.empty() ? "ps.1.1" : o.version);
  if (!version) return UsageError("unknown version '" + o.version + "'; use ps.1.0 ... ps.1.4");
  req.version_code = *version;
  if (!IsValidPowerM(o.m)) return UsageError(BadM(o.m));
  if (!o.modifiers.empty()) {
    const MultiplierTableResult table = ParseMultiplierTable(o.modifiers, *version);
    if (!table.ok()) return UsageError("--modifiers: " + table.error);
    if (std::optional<std::string> why = TableLengthError(table.table, o.m))
      return UsageError("--modifiers: " + *why);
    req.table = table.table;
  }
  if (std::string why; !ResolvePrecision(o.precision, *version, &why))
    return UsageError("invalid --precision '" + o.precision + "': " + why);
  if (const PowerFitResult fit = FitPower(o.n, o.m); !fit.ok()) return UsageError(fit.error);
  const PowerOptimizeResult optimized = OptimizePowerConstants(req);
  if (!optimized.ok()) {
    std::fprintf(stderr, "ps1x: error: %s\n", optimized.error.c_str());
    return kExitInvalidInput;
  }
  const PowerOptimizeResult* r = &optimized;
  auto side = [](const PowerCandidate& c) {
    return nlohmann::json{{"modifiers", MultiplierTableText(c.table)},
                          {"A_prime", c.a_prime},
                          {"B_prime", c.b_prime},
                          {"measured_error", c.measured_error},
                          {"worst_x", c.worst_code / 255.0}};
  };
  if (o.json) {
    PrintJson({{"n", o.n},
               {"m", o.m},
               {"version", "ps.1." + std::to_string(*version - 10)},
               {"precision", r->precision},
               {"fit_error", r->fit.max_error},
               {"grid_step", r->grid_step},
               {"programs_run", r->programs_run},
               {"emitted", side(r->emitted)},
               {"optimized", side(r->best)}});
  } else {
    auto row = [](const std::string& a, const std::string& b) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "%-24s %s", a.c_str(), b.c_str());
      return std::string(buf);
    };
    const PowerCandidate& e = r->emitted;
    const PowerCandidate& b = r->best;
    PrintTable(
        {{"precision", r->precision + " (" + std::to_string(r->programs_run) +
                           " programs measured, grid " + Num(r->grid_step, "%.6g") + ")"},
         {"", row("real-number constants", "optimized")},
         {"modifiers", row(MultiplierTableText(e.table), MultiplierTableText(b.table))},
         {"A'", row(Num(e.a_prime, "%.6f"), Num(b.a_prime, "%.6f"))},
         {"B'", row(Num(e.b_prime, "%.6f"), Num(b.b_prime, "%.6f"))},
         {"measured max_error",
          row(Num(e.measured_error, "%.6f") + " at x = " + Num(e.worst_code / 255.0, "%.4f"),
              Num(b.measured_error, "%.6f") + " at x = " + Num(b.worst_code / 255.0, "%.4f"))},
         {"fit max_error", Num(r->fit.max_error, "%.6f") + " (exact arithmetic, continuous x)"}});
  }
  if (!o.output.empty() && !WriteOutput(o.output, r->best_text)) return kExitUsage;
  return kExitOk;
}

}  // namespace

Action AddPowCommand(CLI::App& root) {
  auto o = std::make_shared<PowOptions>();
  CLI::App* pow = root.add_subcommand(
      "pow", "the non-integer power function x^n ~ max(A x + B, 0)^m (fit, ranges, shaders)");
  pow->require_subcommand(1);

  CLI::App* fit = pow->add_subcommand("fit", "equal-ripple A, B, crossing point and error");
  fit->add_option("--n", o->n, "exponent n > 1")->required();
  fit->add_option("--m", o->m, "power of two m = 2^L (L squarings)")->required();
  fit->add_flag("--json", o->json, "print one JSON object");

  CLI::App* range = pow->add_subcommand("range", "factor K, A/B range and largest n of a table");
  range->add_option("--modifiers", o->modifiers, "result modifiers, mad first: e.g. x4,x4,x4")
      ->required();
  CLI::Option* range_m = range->add_option("--m", o->m, "power of two m (must match the list)");
  range->add_option("--version", o->version, "reject modifiers the version lacks (ps.1.x)");
  range->add_flag("--json", o->json, "print one JSON object");

  CLI::App* emit = pow->add_subcommand("emit", "write a ps.1.x program computing OPERAND^n");
  CLI::Option* n_opt = emit->add_option("--n", o->n, "constant exponent n > 1");
  emit->add_option("--m", o->m, "power of two m = 2^L")->required();
  emit->add_option("--version", o->version, "ps.1.0 ... ps.1.4")->required();
  emit->add_option("--input", o->input, "x: t# (sampled texture) or v#, optional .a etc.")
      ->required();
  emit->add_option("--per-pixel", o->per_pixel, "read A' from this channel (e.g. t1.a)");
  emit->add_option("--modifiers", o->modifiers, "multiplier table (default x4 everywhere)");
  emit->add_option("-o,--output", o->output, "output file (default: standard output)");

  CLI::App* optimize = pow->add_subcommand(
      "optimize", "constants with the least error measured on the reference interpreter");
  optimize->add_option("--n", o->n, "exponent n > 1")->required();
  optimize->add_option("--m", o->m, "power of two m = 2^L")->required();
  optimize->add_option("--precision", o->precision, "numeric model (default: per version)");
  optimize->add_option("--version", o->version, "ps.1.0 ... ps.1.4 (default ps.1.1)");
  optimize->add_option("--modifiers", o->modifiers, "starting multiplier table");
  optimize->add_option("--window", o->window, "grid steps searched around A' and B'")
      ->check(CLI::Range(0, 64));
  optimize->add_option("-o,--output", o->output, "write the optimized program (x = v0)");
  optimize->add_flag("--json", o->json, "print one JSON object");

  return [=]() -> int {
    if (fit->parsed()) return RunFit(*o);
    if (range->parsed()) return RunRange(*o, range_m->count() > 0);
    if (emit->parsed()) return RunEmit(*o, n_opt->count() > 0);
    if (optimize->parsed()) return RunOptimize(*o);
    return kExitUsage;
  };
}

}  // namespace ps1x::cli
