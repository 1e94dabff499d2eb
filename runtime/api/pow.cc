// <ps1x/ps1x_pow.h>: the power-function toolkit of runtime/pow behind the public types.
#include <string>
#include <utility>

#include "ps1x/ps1x_pow.h"
#include "runtime/api/internal.h"
#include "runtime/pow/emit.h"
#include "runtime/pow/fit.h"
#include "runtime/pow/optimize.h"
#include "runtime/pow/range.h"

namespace ps1x {
namespace {

PowerStatus StatusOf(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kInvalidInput:
    case ErrorKind::kInvalidRequest:
      return PowerStatus::kInvalidRequest;
    case ErrorKind::kLimit:
      return PowerStatus::kDoesNotFit;
    default:
      return PowerStatus::kInternal;
  }
}

// Runs `body` through api::Guard: an exception becomes a kInternal result saying what the call
// was doing.
template <typename R, typename Body>
R GuardPower(const char* action, Body&& body) noexcept {
  return api::Guard([action] { return std::string(action); }, body,
                    [](api::Failure f) {
                      R r;
                      r.status = PowerStatus::kInternal;
                      r.error = std::move(f.sentence);
                      return r;
                    },
                    [] {
                      R r;
                      r.status = PowerStatus::kInternal;
                      return r;
                    });
}

template <typename R>
R Failed(PowerStatus status, std::string error) {
  R r;
  r.status = status;
  r.error = std::move(error);
  return r;
}

bool ValidTable(const MultiplierTable& t) {
  if (t.shifts.empty() || t.shifts.size() > size_t(pow::SquaringsOf(pow::kMaxM) + 1)) return false;
  for (int s : t.shifts)
    if (s < -3 || s > 3) return false;
  return true;
}

const char* const kBadTable =
    "the multiplier table must have 1 to 8 entries, each a shift from -3 (d8) to 3 (x8)";

bool ValidVersion(int version_code) {
  return version_code >= 10 && version_code <= 14;
}

pow::MultiplierTable ToInternal(const MultiplierTable& t) {
  return pow::MultiplierTable{t.shifts};
}

MultiplierTable ToPublic(const pow::MultiplierTable& t) {
  return MultiplierTable{t.shifts};
}

PowerFit ToPublic(const pow::PowerFit& f) {
  PowerFit p;
  p.n = f.n;
  p.m = f.m;
  p.a = f.a;
  p.b = f.b;
  p.k = f.k;
  p.cutoff = f.cutoff;
  p.max_error = f.max_error;
  p.x_at_max = f.x_at_max;
  p.side_error = f.side_error;
  return p;
}

pow::Operand ToInternal(const PowerOperand& o) {
  return pow::Operand{o.file, o.index, o.channel};
}

PowerCandidate ToPublic(const pow::Candidate& c) {
  PowerCandidate p;
  p.table = ToPublic(c.table);
  p.a_prime = c.a_prime;
  p.b_prime = c.b_prime;
  p.measured_error = c.measured_error;
  p.worst_code = c.worst_code;
  return p;
}

}  // namespace

bool IsValidPowerM(int m) noexcept {
  return pow::IsValidM(m);
}

int PowerSquarings(int m) noexcept {
  return pow::IsValidM(m) ? pow::SquaringsOf(m) : -1;
}

std::optional<int> ParseShaderVersion(std::string_view text) noexcept {
  return api::Guard([] { return std::string("reading a shader version"); },
                    [&] { return pow::ParseVersion(text); },
                    [](api::Failure) -> std::optional<int> { return std::nullopt; },
                    []() -> std::optional<int> { return std::nullopt; });
}

PowerFitResult FitPower(double n, int m) noexcept {
  return GuardPower<PowerFitResult>("fitting the power function", [&] {
    Result<pow::PowerFit> fit = pow::FitPower(n, m);
    if (!fit) return Failed<PowerFitResult>(StatusOf(fit.error().kind), fit.error().message);
    PowerFitResult r;
    r.fit = ToPublic(*fit);
    return r;
  });
}

int MultiplierTableM(const MultiplierTable& table) noexcept {
  return table.shifts.empty() || table.shifts.size() > 8 ? 0 : 1 << (table.shifts.size() - 1);
}

std::string MultiplierTableText(const MultiplierTable& table) noexcept {
  return api::Guard([] { return std::string("printing a multiplier table"); },
                    [&] { return ToInternal(table).ToString(); },
                    [](api::Failure) { return std::string(); }, [] { return std::string(); });
}

MultiplierTable DefaultMultiplierTable(int m) noexcept {
  return api::Guard(
      [] { return std::string("making a multiplier table"); },
      [&] { return pow::IsValidM(m) ? ToPublic(pow::DefaultTable(m)) : MultiplierTable{}; },
      [](api::Failure) { return MultiplierTable{}; }, [] { return MultiplierTable{}; });
}

MultiplierTableResult ParseMultiplierTable(std::string_view list, int version_code) noexcept {
  return GuardPower<MultiplierTableResult>("reading a multiplier table", [&] {
    if (version_code != 0 && !ValidVersion(version_code))
      return Failed<MultiplierTableResult>(PowerStatus::kInvalidRequest,
                                           "the version code must be 0 (any) or 10 to 14");
    std::optional<int> version;
    if (version_code != 0) version = version_code;
    Result<pow::MultiplierTable> t = pow::ParseMultiplierTable(list, version);
    if (!t) return Failed<MultiplierTableResult>(StatusOf(t.error().kind), t.error().message);
    MultiplierTableResult r;
    r.table = ToPublic(*t);
    return r;
  });
}

MultiplierRange DescribeMultiplierTable(const MultiplierTable& table) noexcept {
  return GuardPower<MultiplierRange>("describing a multiplier table", [&] {
    if (!ValidTable(table)) return Failed<MultiplierRange>(PowerStatus::kInvalidRequest, kBadTable);
    const pow::MultiplierTable t = ToInternal(table);
    MultiplierRange r;
    r.m = t.m();
    r.factor = pow::Factor(t);
    r.ab_range = pow::AbRange(t);
    r.max_n = pow::LargestExponent(t);
    r.peak_intermediate = pow::PeakIntermediate(t);
    r.mad_peak = pow::MadPeak(t);
    return r;
  });
}

PowerOperandResult ParsePowerOperand(std::string_view text, int version_code) noexcept {
  return GuardPower<PowerOperandResult>("reading an operand", [&] {
    if (!ValidVersion(version_code))
      return Failed<PowerOperandResult>(PowerStatus::kInvalidRequest,
                                        "the version code must be 10 to 14");
    Result<pow::Operand> op = pow::ParseOperand(text, version_code);
    if (!op) return Failed<PowerOperandResult>(StatusOf(op.error().kind), op.error().message);
    PowerOperandResult r;
    r.operand = {op->file, op->index, op->channel};
    return r;
  });
}

std::string PowerOperandText(const PowerOperand& operand) noexcept {
  return api::Guard([] { return std::string("printing an operand"); },
                    [&] { return ToInternal(operand).ToString(); },
                    [](api::Failure) { return std::string(); }, [] { return std::string(); });
}

PowerShader EmitPowerShader(const PowerShaderRequest& request) noexcept {
  return GuardPower<PowerShader>("emitting a power-function program", [&] {
    if (request.table && !ValidTable(*request.table))
      return Failed<PowerShader>(PowerStatus::kInvalidRequest, kBadTable);
    pow::EmitRequest req;
    req.version_code = request.version_code;
    req.m = request.m;
    req.n = request.n;
    req.input = ToInternal(request.input);
    if (request.per_pixel) req.per_pixel = ToInternal(*request.per_pixel);
    if (request.table) req.table = ToInternal(*request.table);
    req.constants = request.constants;
    Result<pow::EmittedShader> shader = pow::EmitPowerShader(req);
    if (!shader) return Failed<PowerShader>(StatusOf(shader.error().kind), shader.error().message);
    PowerShader r;
    r.text = std::move(shader->text);
    r.table = ToPublic(shader->table);
    r.ab_range = shader->ab_range;
    if (shader->fit) r.fit = ToPublic(*shader->fit);
    r.a_prime = shader->a_prime;
    r.b_prime = shader->b_prime;
    r.constant = shader->constant;
    r.arith_slots = shader->arith_slots;
    r.texture_slots = shader->texture_slots;
    return r;
  });
}

PowerOptimizeResult OptimizePowerConstants(const PowerOptimizeRequest& request) noexcept {
  return GuardPower<PowerOptimizeResult>("optimizing power-function constants", [&] {
    if (!ValidVersion(request.version_code))
      return Failed<PowerOptimizeResult>(PowerStatus::kInvalidRequest,
                                         "the version code must be 10 to 14");
    if (request.window < 0 || request.window > 64)
      return Failed<PowerOptimizeResult>(PowerStatus::kInvalidRequest,
                                         "the window must be 0 to 64 grid steps");
    if (request.table && !ValidTable(*request.table))
      return Failed<PowerOptimizeResult>(PowerStatus::kInvalidRequest, kBadTable);
    pow::OptimizeRequest req;
    req.n = request.n;
    req.m = request.m;
    req.version_code = request.version_code;
    req.precision = request.precision;
    if (request.table) req.table = ToInternal(*request.table);
    req.window = request.window;
    Result<pow::OptimizeResult> o = pow::OptimizeConstants(req);
    if (!o) return Failed<PowerOptimizeResult>(StatusOf(o.error().kind), o.error().message);
    PowerOptimizeResult r;
    r.fit = ToPublic(o->fit);
    r.numeric = api::ToPublic(o->model);
    r.precision = Describe(o->model);
    r.grid_step = o->grid_step;
    r.emitted = ToPublic(o->emitted);
    r.best = ToPublic(o->best);
    r.programs_run = o->programs_run;
    r.best_text = std::move(o->best_text);
    return r;
  });
}

}  // namespace ps1x
