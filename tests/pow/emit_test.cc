#include "runtime/pow/emit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::pow {
namespace {

Operand Op(std::string_view text, int version) {
  Result<Operand> op = ParseOperand(text, version);
  EXPECT_TRUE(op.ok()) << text << ": " << (op ? "" : op.error().message);
  return op ? *op : Operand{};
}

EmittedShader Emit(const EmitRequest& req) {
  Result<EmittedShader> s = EmitPowerShader(req);
  EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
  return s ? *s : EmittedShader{};
}

Error EmitFails(const EmitRequest& req) {
  Result<EmittedShader> s = EmitPowerShader(req);
  EXPECT_FALSE(s.ok()) << s->text;
  if (s) return Error{};
  EXPECT_FALSE(s.error().message.empty());
  return s.error();
}

// Parses and validates with the project's front end: no errors and no warnings.
std::optional<ir::Program> Compile(const std::string& text) {
  SourceFile file("pow.psh", text);
  FrontendResult r = CompileText(file);
  EXPECT_FALSE(r.diagnostics.HasErrors()) << r.diagnostics.Format(file) << text;
  EXPECT_EQ(r.diagnostics.warning_count(), 0u) << r.diagnostics.Format(file) << text;
  return r.program;
}

// Every version, m from 1 to 128, both variants and several operands: the emitted program
// parses and validates, writes r0 last, and uses log2(m) + 1 arithmetic instructions (one
// more when ps.1.0's single t#/v# read port forces a copy of A').
TEST(PowEmit, ProgramsValidate) {
  for (int v = 10; v <= 14; ++v) {
    for (int m = 1; m <= kMaxM; m *= 2) {
      for (const char* input : {"t0", "v0", "t2.a", "v1.a"}) {
        for (const char* pp : {"", "t1.a", "t3", "v1.a", "t2.a"}) {
          EmitRequest req;
          req.version_code = v;
          req.m = m;
          req.input = Op(input, v);
          if (*pp)
            req.per_pixel = Op(pp, v);
          else
            req.n = 1.5 * m + 0.25;  // inside every default table's range
          Result<EmittedShader> s = EmitPowerShader(req);
          if (!s) {
            // Only the copy of A' can overflow the 8 slots (m = 128 in ps.1.0).
            EXPECT_EQ(s.error().kind, ErrorKind::kLimit) << s.error().message;
            EXPECT_EQ(m, 128) << s.error().message;
            continue;
          }
          SCOPED_TRACE(s->text);
          std::optional<ir::Program> p = Compile(s->text);
          ASSERT_TRUE(p.has_value());
          int arith = 0, tex = 0;
          for (const ir::Instruction& ins : p->instructions) (ir::IsArith(ins.op) ? arith : tex)++;
          EXPECT_EQ(arith, s->arith_slots);
          EXPECT_EQ(tex, s->texture_slots);
          EXPECT_GE(arith, SquaringsOf(m) + 1);
          EXPECT_LE(arith, SquaringsOf(m) + 2);
          EXPECT_LE(arith, 8);
          const ir::Instruction& last = p->instructions.back();
          EXPECT_EQ(last.dst.reg.file, ir::RegFile::kTemp);
          EXPECT_EQ(last.dst.reg.index, 0);
          EXPECT_EQ(last.dst.mask, ir::kMaskAll);
        }
      }
    }
  }
}

// Reference evaluation of the emitted chain from its own `def` constants, in double:
// r = sat(M_0 (A' x + B')), then r = M_i r r.
double Chain(const MultiplierTable& t, double a, double b, double x) {
  double r = std::clamp(std::exp2(t.shifts[0]) * (a * x + b), 0.0, 1.0);
  for (size_t i = 1; i < t.shifts.size(); ++i) r = std::exp2(t.shifts[i]) * r * r;
  return r;
}

// Runs `text` over 256 pixels with v0 = c/255 (and v1 = `v1` everywhere) on the reference
// interpreter in the float profile; returns r0.r per pixel.
std::vector<float> RunOverCodes(const ir::Program& p, float v1) {
  Result<NumericModel> model = ResolveNumericModel("float", p.version.code());
  EXPECT_TRUE(model.ok()) << model.error().message;
  std::vector<tex::Float4> x(256);
  for (int c = 0; c < 256; ++c) x[c] = {c / 255.0f, c / 255.0f, c / 255.0f, c / 255.0f};
  interp::Inputs in;
  in.width = 256;
  in.height = 1;
  in.colors[0].pixels = x;
  in.colors[1].value = {v1, v1, v1, v1};
  interp::Output out;
  std::string error = interp::Run(p, *model, in, &out);
  EXPECT_EQ(error, "");
  std::vector<float> r(256);
  for (int c = 0; c < 256 && c < static_cast<int>(out.color.size()); ++c) r[c] = out.color[c][0];
  return r;
}

// Constant exponent: the `def` constants are A/K^(1/m) and B/K^(1/m) (to the 6 printed
// decimals); the interpreter's result equals the chain evaluated from those constants (float32
// rounding only), and x^n to within the fit's maximum error plus the effect of the printed
// rounding (|dA'| <= 5e-7, scaled by K^(1/m) <= 16 and the slope m <= 32: below 1e-3).
TEST(PowEmit, ConstantExponentComputesThePower) {
  struct Case {
    int version, m;
    double n;
  };
  for (const Case& c : {Case{11, 2, 18}, Case{10, 4, 16}, Case{13, 8, 60}, Case{14, 4, 30},
                        Case{12, 32, 400}, Case{11, 1, 3}}) {
    EmitRequest req;
    req.version_code = c.version;
    req.m = c.m;
    req.n = c.n;
    req.input = Op("v0", c.version);
    EmittedShader s = Emit(req);
    SCOPED_TRACE(s.text);
    ASSERT_TRUE(s.fit.has_value());
    std::optional<ir::Program> p = Compile(s.text);
    ASSERT_TRUE(p.has_value());
    ASSERT_EQ(p->defs.size(), 2u);
    double a = p->defs[0].value[0], b = p->defs[1].value[0];
    EXPECT_NEAR(a, s.fit->a / s.ab_range, 5e-7);
    EXPECT_NEAR(b, s.fit->b / s.ab_range, 5e-7);
    std::vector<float> r = RunOverCodes(*p, 0.0f);
    for (int code = 0; code < 256; ++code) {
      double x = code / 255.0;
      EXPECT_NEAR(r[code], Chain(s.table, a, b, x), 1e-5) << "code " << code;
      EXPECT_NEAR(r[code], std::pow(x, c.n), s.fit->max_error + 1e-3) << "code " << code;
      EXPECT_TRUE(std::isfinite(r[code]));
    }
    // Inputs below the cut-off 1 - 1/A give exactly 0 (the _sat on the mad).
    for (int code = 0; code < 256 && code / 255.0 < s.fit->cutoff - 1e-4; ++code)
      EXPECT_EQ(r[code], 0.0f) << "code " << code;
    // f(1) = 1 up to the printed rounding: A' + B' is 1/K^(1/m) within 1e-6, which the mad
    // scales by K^(1/m) and the squarings raise to the m-th power.
    EXPECT_NEAR(r[255], 1.0, c.m * s.ab_range * 1e-6 + 1e-6);
  }
}

// Per-pixel exponent: A' read from v1.a, one constant K^(-1/m); the result is x^n for the
// exponent whose A' was supplied.
TEST(PowEmit, PerPixelExponentComputesThePower) {
  for (auto [m, n] : std::vector<std::pair<int, double>>{{2, 18}, {4, 16}, {8, 100}}) {
    EmitRequest req;
    req.version_code = 11;
    req.m = m;
    req.input = Op("v0", 11);
    req.per_pixel = Op("v1.a", 11);
    EmittedShader s = Emit(req);
    SCOPED_TRACE(s.text);
    std::optional<ir::Program> p = Compile(s.text);
    ASSERT_TRUE(p.has_value());
    ASSERT_EQ(p->defs.size(), 1u);
    EXPECT_NEAR(p->defs[0].value[0], 1.0 / AbRange(DefaultTable(m)), 5e-7);
    Result<PowerFit> f = FitPower(n, m);
    ASSERT_TRUE(f.ok());
    double a_prime = f->a / AbRange(DefaultTable(m));
    std::vector<float> r = RunOverCodes(*p, static_cast<float>(a_prime));
    for (int code = 0; code < 256; ++code) {
      double x = code / 255.0;
      EXPECT_NEAR(r[code], std::pow(x, n), f->max_error + 1e-3) << "code " << code;
    }
  }
}

// An exponent beyond the table is refused with the largest n that fits and an alternative;
// at the largest n itself the program is emitted with A' at (not above) 1.
TEST(PowEmit, ExponentAtAndBeyondTheTable) {
  EmitRequest req;
  req.version_code = 11;
  req.m = 2;
  req.input = Op("t0", 11);
  req.n = 30;
  Error e = EmitFails(req);
  EXPECT_EQ(e.kind, ErrorKind::kLimit);
  EXPECT_NE(e.message.find("21.81"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("m = 4"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("ps.1.4"), std::string::npos) << e.message;

  std::optional<double> max_n = LargestExponent(DefaultTable(2));
  ASSERT_TRUE(max_n.has_value());
  req.n = *max_n;
  EmittedShader s = Emit(req);
  std::optional<ir::Program> p = Compile(s.text);
  ASSERT_TRUE(p.has_value());
  EXPECT_LE(p->defs[0].value[0], 1.0f);
  EXPECT_NEAR(p->defs[0].value[0], 1.0f, 1e-6);
  EXPECT_GE(p->defs[1].value[0], -1.0f);

  req.n = *max_n * (1 + 1e-6);
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kLimit);

  // m = 32 with all _x4 admits n up to about 499.9: 500 is just beyond it.
  req.m = 32;
  req.n = 500;
  e = EmitFails(req);
  EXPECT_EQ(e.kind, ErrorKind::kLimit);
  EXPECT_NE(e.message.find("m = 64"), std::string::npos) << e.message;
  // A lies just outside the range, so the message prints both with enough digits to differ.
  const size_t a_at = e.message.find("A = ");
  const size_t range_at = e.message.find("range +-");
  ASSERT_NE(a_at, std::string::npos) << e.message;
  ASSERT_NE(range_at, std::string::npos) << e.message;
  const std::string a = e.message.substr(a_at + 4, e.message.find(' ', a_at + 4) - a_at - 4);
  const std::string range =
      e.message.substr(range_at + 8, e.message.find(' ', range_at + 8) - range_at - 8);
  EXPECT_GT(std::stod(a), std::stod(range)) << e.message;
  req.version_code = 14;
  e = EmitFails(req);
  EXPECT_NE(e.message.find("x8"), std::string::npos) << e.message;
}

// Requests the library refuses as malformed.
TEST(PowEmit, BadRequests) {
  EmitRequest req;
  req.version_code = 11;
  req.m = 4;
  req.input = Op("t0", 11);
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kInvalidRequest);  // no n, no per-pixel source
  req.n = 10;
  req.table = MultiplierTable{{2, 2}};  // m = 2 table for m = 4
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kInvalidRequest);
  req.table = MultiplierTable{{3, 3, 3}};  // x8 below ps.1.4
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kInvalidRequest);
  req.table = std::nullopt;
  req.m = 3;
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kInvalidRequest);
  req.m = 4;
  req.n = 0.5;
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kInvalidRequest);
}

// Chains that would leave the register range or the slots are refused: x4,d2 makes the mad
// reach sqrt(2) (clamped by _sat); m = 128 with a copied A' needs 9 arithmetic slots.
TEST(PowEmit, ChainLimits) {
  EmitRequest req;
  req.version_code = 11;
  req.m = 2;
  req.n = 3;
  req.input = Op("t0", 11);
  req.table = MultiplierTable{{2, -1}};
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kLimit);
  req.table = MultiplierTable{{-1, -1}};  // K^(1/m) = 2^(-1.5): no exponent fits
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kLimit);
  req.per_pixel = Op("t1.a", 11);  // K^(-1/m) = 2.83 is no constant either
  req.n.reset();
  EXPECT_EQ(EmitFails(req).kind, ErrorKind::kLimit);

  req.version_code = 10;
  req.table.reset();
  req.m = 128;
  Error e = EmitFails(req);
  EXPECT_EQ(e.kind, ErrorKind::kLimit);
  EXPECT_NE(e.message.find("9 arithmetic"), std::string::npos) << e.message;
  req.per_pixel.reset();
  req.n = 1000;
  EXPECT_EQ(Emit(req).arith_slots, 8);
}

// Operands: t#/v# with one replicate selector; .r/.g/.b need ps.1.4.
TEST(PowEmit, Operands) {
  EXPECT_EQ(Op("t0", 11), (Operand{'t', 0, 0}));
  EXPECT_EQ(Op("V1.W", 11), (Operand{'v', 1, 'a'}));
  EXPECT_EQ(Op("t5.y", 14), (Operand{'t', 5, 'g'}));
  for (auto [text, v] : std::vector<std::pair<const char*, int>>{{"r0", 11},
                                                                 {"c0", 11},
                                                                 {"t4", 13},
                                                                 {"t6", 14},
                                                                 {"v2", 14},
                                                                 {"t0.g", 11},
                                                                 {"t0.b", 13},
                                                                 {"t0.xy", 14},
                                                                 {"t0.q", 14},
                                                                 {"t", 11},
                                                                 {"", 11},
                                                                 {"t99999999999", 11}}) {
    Result<Operand> op = ParseOperand(text, v);
    ASSERT_FALSE(op.ok()) << text;
    EXPECT_FALSE(op.error().message.empty());
  }
  EXPECT_EQ(ParseVersion("ps.1.4"), 14);
  EXPECT_EQ(ParseVersion("ps_1_0"), 10);
  EXPECT_EQ(ParseVersion("1.2"), 12);
  EXPECT_FALSE(ParseVersion("ps.2.0").has_value());
  EXPECT_FALSE(ParseVersion("ps.1.5").has_value());
}

// Constants are never written outside [-1, 1] (they would be clamped on load), and +-1 print
// exactly.
TEST(PowEmit, FormatConstant) {
  EXPECT_EQ(FormatConstant(1.0), "1.000000");
  EXPECT_EQ(FormatConstant(-1.0), "-1.000000");
  EXPECT_EQ(FormatConstant(0.9999996), "1.000000");
  EXPECT_EQ(FormatConstant(1.0000004), "1.000000");
  EXPECT_EQ(FormatConstant(-1.2), "-1.000000");
  EXPECT_EQ(FormatConstant(0.830613), "0.830613");
  EXPECT_EQ(FormatConstant(-1e-9), "0.000000");
}

}  // namespace
}  // namespace ps1x::pow
