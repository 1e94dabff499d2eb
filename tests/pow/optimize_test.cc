#include "runtime/pow/optimize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "frontend/frontend.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::pow {
namespace {

// Independent re-measurement of a program text: compile it, run the 256 codes x = c/255
// through v0 on the interpreter under `model`, and take max |r0.r - x^n|.
double Remeasure(const std::string& text, const NumericModel& model, double n) {
  SourceFile file("opt.psh", text);
  FrontendResult r = CompileText(file);
  EXPECT_FALSE(r.diagnostics.HasErrors()) << r.diagnostics.Format(file);
  if (!r.program) return INFINITY;
  std::vector<tex::Float4> x(256);
  for (int c = 0; c < 256; ++c) x[c] = {c / 255.0f, c / 255.0f, c / 255.0f, c / 255.0f};
  interp::Inputs in;
  in.width = 256;
  in.colors[0].pixels = x;
  interp::Output out;
  EXPECT_EQ(interp::Run(*r.program, model, in, &out), "");
  double worst = 0;
  for (int c = 0; c < 256 && c < static_cast<int>(out.color.size()); ++c)
    worst = std::max(worst, std::fabs(out.color[c][0] - std::pow(c / 255.0, n)));
  return worst;
}

// Under fixed8 the search never does worse than the real-number constants (they are one of
// its candidates), the best program it prints has exactly the error it reports, and its
// constants lie on the model's 1/255 grid.
TEST(PowOptimize, Fixed8NeverWorseAndHonest) {
  for (auto [n, m] : std::vector<std::pair<double, int>>{{18, 2}, {16, 4}}) {
    OptimizeRequest req;
    req.n = n;
    req.m = m;
    req.version_code = 11;
    req.precision = "fixed8";
    req.window = 4;
    Result<OptimizeResult> r = OptimizeConstants(req);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->model.name, "fixed8");
    EXPECT_DOUBLE_EQ(r->grid_step, 1.0 / 255);
    EXPECT_GT(r->programs_run, 81);
    EXPECT_LE(r->best.measured_error, r->emitted.measured_error);
    EXPECT_TRUE(std::isfinite(r->best.measured_error));
    EXPECT_NEAR(Remeasure(r->best_text, r->model, n), r->best.measured_error, 1e-12);
    EXPECT_NEAR(r->best.a_prime * 255, std::round(r->best.a_prime * 255), 1e-3);
    EXPECT_NEAR(r->best.b_prime * 255, std::round(r->best.b_prime * 255), 1e-3);
    // fixed8 rounds every register write to the 1/255 grid, so at code c no program can beat
    // the distance from (c/255)^n to the nearest grid point.
    double floor_error = 0;
    for (int c = 0; c < 256; ++c) {
      double y = std::pow(c / 255.0, n) * 255;
      floor_error = std::max(floor_error, std::fabs(y - std::round(y)) / 255);
    }
    EXPECT_GE(r->best.measured_error, floor_error - 1e-7);
    EXPECT_LT(r->best.measured_error, r->fit.max_error + 0.05);
  }
}

// In the float profile the emitted real-number constants measure at most the fit's
// continuous maximum error (the 256 codes are a subset of [0, 1]) plus the effect of printing
// the constants with 6 decimals (below 1e-4 for m = 2, K^(1/m) = 8).
TEST(PowOptimize, FloatMatchesTheFit) {
  OptimizeRequest req;
  req.n = 18;
  req.m = 2;
  req.precision = "float";
  req.window = 2;
  Result<OptimizeResult> r = OptimizeConstants(req);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_LE(r->emitted.measured_error, r->fit.max_error + 1e-4);
  EXPECT_GT(r->emitted.measured_error, r->fit.max_error - 5e-3);
  EXPECT_LE(r->best.measured_error, r->emitted.measured_error);
}

TEST(PowOptimize, Refusals) {
  OptimizeRequest req;
  req.n = 30;
  req.m = 2;  // beyond x4,x4
  Result<OptimizeResult> beyond = OptimizeConstants(req);
  ASSERT_FALSE(beyond.ok());
  EXPECT_NE(beyond.error().message.find("21.81"), std::string::npos) << beyond.error().message;
  req.n = 10;
  req.precision = "no-such-profile";
  Result<OptimizeResult> unknown = OptimizeConstants(req);
  ASSERT_FALSE(unknown.ok());
  EXPECT_FALSE(unknown.error().message.empty());
}

}  // namespace
}  // namespace ps1x::pow
