// <ps1x/ps1x_pow.h>: the fit, the multiplier tables, program emission and the constants tuned
// on the reference interpreter. The expected values come from the construction in
// docs/power-function.md: the known fits (m = 2, n = 18: A = 6.645, error 0.063146; m = 4,
// n = 16: A about 3.525, error about 0.0253 with peaks near 0.84 and 0.97) and the table
// arithmetic K_0 = M_0, K_i = M_i K_(i-1)^2 worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ps1x/ps1x.h"
#include "ps1x/ps1x_pow.h"

namespace {

TEST(PowerApiTest, FitsTheKnownExponents) {
  ps1x::PowerFitResult r = ps1x::FitPower(18, 2);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.fit.a, 6.645, 5e-4);
  EXPECT_NEAR(r.fit.b, -5.645, 5e-4);
  EXPECT_DOUBLE_EQ(r.fit.a + r.fit.b, 1.0);
  // The chapter's figure is the error of the rounded A = 6.645; the optimum is a little lower.
  EXPECT_NEAR(r.fit.max_error, 0.063146, 2e-5);
  EXPECT_LE(r.fit.max_error, 0.063146);
  // f(x) = 0 below 1 - 1/A.
  EXPECT_NEAR(r.fit.cutoff, 1 - 1 / 6.645, 1e-4);

  r = ps1x::FitPower(16, 4);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.fit.a, 3.525, 5e-3);
  EXPECT_NEAR(r.fit.max_error, 0.0253, 5e-4);
  EXPECT_NEAR(r.fit.k, 0.92, 0.01);
  EXPECT_NEAR(r.fit.x_at_max[0], 0.84, 0.01);
  EXPECT_NEAR(r.fit.x_at_max[1], 0.97, 0.01);
  // Equal ripple: the two peaks are the same height.
  EXPECT_NEAR(r.fit.side_error[0], r.fit.side_error[1], 1e-6);
  // The crossing point is exact: (A k + B)^4 = k^16.
  EXPECT_NEAR(std::pow(r.fit.a * r.fit.k + r.fit.b, 4), std::pow(r.fit.k, 16), 1e-9);
}

TEST(PowerApiTest, RejectsAnExponentOrMOutsideTheRules) {
  EXPECT_EQ(ps1x::FitPower(1.0, 4).status, ps1x::PowerStatus::kInvalidRequest);
  EXPECT_EQ(ps1x::FitPower(NAN, 4).status, ps1x::PowerStatus::kInvalidRequest);
  EXPECT_EQ(ps1x::FitPower(2e6, 4).status, ps1x::PowerStatus::kInvalidRequest);
  ps1x::PowerFitResult bad_m = ps1x::FitPower(8, 3);
  EXPECT_EQ(bad_m.status, ps1x::PowerStatus::kInvalidRequest);
  EXPECT_NE(bad_m.error.find("power of two"), std::string::npos) << bad_m.error;
  EXPECT_FALSE(ps1x::IsValidPowerM(0));
  EXPECT_FALSE(ps1x::IsValidPowerM(256));
  EXPECT_TRUE(ps1x::IsValidPowerM(128));
  EXPECT_EQ(ps1x::PowerSquarings(8), 3);
  EXPECT_EQ(ps1x::PowerSquarings(6), -1);
}

TEST(PowerApiTest, ReadsVersionsTablesAndOperands) {
  EXPECT_EQ(ps1x::ParseShaderVersion("ps_1_4"), 14);
  EXPECT_EQ(ps1x::ParseShaderVersion("PS.1.0"), 10);
  EXPECT_EQ(ps1x::ParseShaderVersion("1.3"), 13);
  EXPECT_EQ(ps1x::ParseShaderVersion("ps.2.0"), std::nullopt);

  ps1x::MultiplierTableResult t = ps1x::ParseMultiplierTable("none,_X4,d2");
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.table.shifts, (std::vector<int>{0, 2, -1}));
  EXPECT_EQ(ps1x::MultiplierTableM(t.table), 4);
  EXPECT_EQ(ps1x::MultiplierTableText(t.table), "none,x4,d2");
  EXPECT_EQ(ps1x::ParseMultiplierTable("x8,x4", 11).status, ps1x::PowerStatus::kInvalidRequest);
  EXPECT_EQ(ps1x::ParseMultiplierTable("x8,x4", 14).table.shifts, (std::vector<int>{3, 2}));
  EXPECT_EQ(ps1x::ParseMultiplierTable("x4,x5").status, ps1x::PowerStatus::kInvalidRequest);
  EXPECT_EQ(ps1x::ParseMultiplierTable("x4,x4,x4,x4,x4,x4,x4,x4,x4").status,
            ps1x::PowerStatus::kInvalidRequest);
  EXPECT_EQ(ps1x::DefaultMultiplierTable(8).shifts, (std::vector<int>{2, 2, 2, 2}));
  EXPECT_TRUE(ps1x::DefaultMultiplierTable(5).shifts.empty());

  ps1x::PowerOperandResult op = ps1x::ParsePowerOperand("T2.w", 11);
  ASSERT_TRUE(op.ok()) << op.error;
  EXPECT_EQ(op.operand, (ps1x::PowerOperand{'t', 2, 'a'}));
  EXPECT_EQ(ps1x::PowerOperandText(op.operand), "t2.a");
  EXPECT_FALSE(ps1x::ParsePowerOperand("t4", 11).ok());  // t0-t3 below ps.1.4
  EXPECT_TRUE(ps1x::ParsePowerOperand("t4", 14).ok());
  EXPECT_FALSE(ps1x::ParsePowerOperand("v1.r", 11).ok());  // .r needs ps.1.4
  EXPECT_FALSE(ps1x::ParsePowerOperand("r0", 14).ok());
  EXPECT_FALSE(ps1x::ParsePowerOperand("t0", 20).ok());
}

TEST(PowerApiTest, DescribesWhatATableAdmits) {
  // x4,x4: K_0 = 4, K = K_1 = 4 * 4^2 = 64, K^(1/2) = 8; the mad alone peaks at 4 / 8.
  ps1x::MultiplierRange r = ps1x::DescribeMultiplierTable({{2, 2}});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.m, 2);
  EXPECT_DOUBLE_EQ(r.factor, 64);
  EXPECT_DOUBLE_EQ(r.ab_range, 8);
  EXPECT_DOUBLE_EQ(r.mad_peak, 0.5);
  EXPECT_DOUBLE_EQ(r.peak_intermediate, 1);
  ASSERT_TRUE(r.max_n.has_value());
  EXPECT_NEAR(*r.max_n, 21.8, 0.05);
  // At the largest exponent the fit's A is at the edge of the range.
  ps1x::PowerFitResult edge = ps1x::FitPower(*r.max_n, 2);
  ASSERT_TRUE(edge.ok());
  EXPECT_NEAR(edge.fit.a, 8, 1e-6);

  // x4,x4,x4 (m = 4): K = 4 * (4 * 4^2)^2 = 2^14, K^(1/4) = 2^3.5.
  r = ps1x::DescribeMultiplierTable({{2, 2, 2}});
  EXPECT_DOUBLE_EQ(r.factor, 16384);
  EXPECT_NEAR(r.ab_range, std::exp2(3.5), 1e-12);

  // x4,d2: K = 0.5 * 16 = 8, so the mad reaches 4 / sqrt(8) > 1.
  r = ps1x::DescribeMultiplierTable({{2, -1}});
  EXPECT_NEAR(r.mad_peak, 4 / std::sqrt(8.0), 1e-12);

  EXPECT_EQ(ps1x::DescribeMultiplierTable({}).status, ps1x::PowerStatus::kInvalidRequest);
  EXPECT_EQ(ps1x::DescribeMultiplierTable({{2, 9}}).status, ps1x::PowerStatus::kInvalidRequest);
}

TEST(PowerApiTest, EmitsAProgramThatCompilesAndRuns) {
  ps1x::PowerShaderRequest req;
  req.version_code = 11;
  req.m = 2;
  req.n = 18;
  req.input = {'t', 0, 0};
  ps1x::PowerShader s = ps1x::EmitPowerShader(req);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_NE(s.text.find("tex t0\n"), std::string::npos) << s.text;
  EXPECT_NE(s.text.find("mad_x4_sat r0, c0, t0, c1"), std::string::npos) << s.text;
  EXPECT_NE(s.text.find("mul_x4 r0, r0, r0"), std::string::npos) << s.text;
  EXPECT_EQ(s.arith_slots, 2);
  EXPECT_EQ(s.texture_slots, 1);
  EXPECT_DOUBLE_EQ(s.ab_range, 8);
  ASSERT_TRUE(s.fit.has_value());
  EXPECT_NEAR(s.a_prime, 6.645 / 8, 1e-4);
  EXPECT_NEAR(s.b_prime, -5.645 / 8, 1e-4);
  EXPECT_EQ(s.table.shifts, (std::vector<int>{2, 2}));

  // x = 0.9 in v0: 8 (A' 0.9 + B')^2 ... = (A 0.9 + B)^2 = (6.645 * 0.9 - 5.645)^2 = 0.1122.
  req.input = {'v', 0, 0};
  s = ps1x::EmitPowerShader(req);
  ASSERT_TRUE(s.ok()) << s.error;
  ps1x::CompileOptions options;
  options.precision = "float";
  options.emit_glsl = false;
  ps1x::CompileResult compiled = ps1x::Compile(s.text, "pow.psh", options);
  ASSERT_TRUE(compiled.ok()) << compiled.diagnostics;
  ps1x::DrawInputs in;
  in.colors[0] = ps1x::Varying::Constant({0.9f, 0.9f, 0.9f, 0.9f});
  ps1x::RunResult run = ps1x::RunReference(*compiled.shader, in);
  ASSERT_TRUE(run.ok()) << run.error;
  // The constants are written with 6 decimals, so allow for their rounding.
  EXPECT_NEAR(run.frame.color[0][0], std::pow(6.645 * 0.9 - 5.645, 2), 2e-3);
}

TEST(PowerApiTest, SaysWhyAnExponentDoesNotFit) {
  ps1x::PowerShaderRequest req;
  req.m = 2;
  req.n = 30;  // x4,x4 admits n up to about 21.8
  ps1x::PowerShader s = ps1x::EmitPowerShader(req);
  EXPECT_EQ(s.status, ps1x::PowerStatus::kDoesNotFit);
  EXPECT_NE(s.error.find("does not fit"), std::string::npos) << s.error;
  EXPECT_TRUE(s.text.empty());

  req.n = 4;
  req.table = ps1x::MultiplierTable{{2, -1}};  // the mad would reach 1.41
  EXPECT_EQ(ps1x::EmitPowerShader(req).status, ps1x::PowerStatus::kDoesNotFit);
  req.table = ps1x::MultiplierTable{{2, 2, 2}};  // three entries for m = 2
  EXPECT_EQ(ps1x::EmitPowerShader(req).status, ps1x::PowerStatus::kInvalidRequest);
  req.table = ps1x::MultiplierTable{{3, 2}};  // x8 in ps.1.1
  EXPECT_EQ(ps1x::EmitPowerShader(req).status, ps1x::PowerStatus::kInvalidRequest);
  req.table.reset();
  req.n.reset();  // neither n nor a per-pixel source
  EXPECT_EQ(ps1x::EmitPowerShader(req).status, ps1x::PowerStatus::kInvalidRequest);
}

TEST(PowerApiTest, PerPixelExponentReadsAPrimeAndWritesTheConstant) {
  ps1x::PowerShaderRequest req;
  req.m = 2;
  req.input = {'t', 0, 0};
  req.per_pixel = ps1x::PowerOperand{'t', 1, 'a'};
  ps1x::PowerShader s = ps1x::EmitPowerShader(req);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_DOUBLE_EQ(s.constant, 1.0 / 8);  // K^(-1/m) for x4,x4
  EXPECT_NE(s.text.find("t1.a"), std::string::npos) << s.text;
  EXPECT_FALSE(s.fit.has_value());
}

TEST(PowerApiTest, OptimizedConstantsAreNoWorseThanTheRealNumberOnes) {
  ps1x::PowerOptimizeRequest req;
  req.n = 16;
  req.m = 4;
  req.version_code = 11;
  req.precision = "fixed8";
  req.window = 2;
  ps1x::PowerOptimizeResult r = ps1x::OptimizePowerConstants(req);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.precision, "fixed8");
  EXPECT_DOUBLE_EQ(r.grid_step, 1.0 / 255);  // fixed8 quantizes constants to 1/255
  EXPECT_LE(r.best.measured_error, r.emitted.measured_error);
  EXPECT_GT(r.programs_run, 1);
  EXPECT_NEAR(r.fit.a, 3.525, 5e-3);
  EXPECT_EQ(r.emitted.table.shifts, (std::vector<int>{2, 2, 2}));
  EXPECT_GE(r.best.worst_code, 0);
  EXPECT_LE(r.best.worst_code, 255);
  ps1x::CompileOptions options;
  options.emit_glsl = false;
  EXPECT_TRUE(ps1x::Compile(r.best_text, "best.psh", options).ok()) << r.best_text;

  req.precision = "nonsense";
  EXPECT_EQ(ps1x::OptimizePowerConstants(req).status, ps1x::PowerStatus::kInvalidRequest);
  req.precision = "fixed8";
  req.window = 65;
  EXPECT_EQ(ps1x::OptimizePowerConstants(req).status, ps1x::PowerStatus::kInvalidRequest);
  req.window = 2;
  req.version_code = 9;
  EXPECT_EQ(ps1x::OptimizePowerConstants(req).status, ps1x::PowerStatus::kInvalidRequest);
}

}  // namespace
