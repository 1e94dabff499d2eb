// The GLSL numeric helpers generated from a NumericModel (backend/glsl/numeric_helpers.h).
// Expected texts follow semantics.h: Store = Quantize(RangeClamp(x)), Quantize = Round(x *
// scale) / scale, constants clamp to [-1, 1], colours saturate.
#include "backend/glsl/numeric_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "frontend/semantics/semantics.h"

namespace ps1x::glsl {
namespace {

NumericModel Model(const char* spec, int version = 11) {
  auto m = ResolveNumericModel(spec, version);
  EXPECT_TRUE(m) << m.error().message;
  return m ? *m : NumericModel{};
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(FloatLiteral, IsShortAndAlwaysAFloat) {
  EXPECT_EQ(FloatLiteral(0.5f), "0.5");
  EXPECT_EQ(FloatLiteral(1.0f), "1.0");
  EXPECT_EQ(FloatLiteral(-2.0f), "-2.0");
  EXPECT_EQ(FloatLiteral(-0.0f), "-0.0");
  EXPECT_EQ(FloatLiteral(255.0f), "255.0");
}

TEST(FloatLiteral, ReadsBackExactlyThroughADouble) {
  // glslang parses a literal as a double and narrows it to float; every value must survive.
  for (float v : {1.0f / 255.0f, 128.0f / 255.0f, 8.0f - 1.0f / 4096.0f, 1e-5f, 3.4e38f,
                  1.17549435e-38f, 0.1f, -0.3f}) {
    std::string s = FloatLiteral(v);
    EXPECT_EQ(static_cast<float>(std::strtod(s.c_str(), nullptr)), v) << s;
  }
}

TEST(FloatLiteral, SpellsInfinityAsBits) {
  // +inf is 0x7F800000, -inf 0xFF800000 (IEEE 754 binary32).
  EXPECT_EQ(FloatLiteral(INFINITY), "uintBitsToFloat(0x7F800000u)");
  EXPECT_EQ(FloatLiteral(-INFINITY), "uintBitsToFloat(0xFF800000u)");
}

TEST(NumericEmitter, FloatProfileStoresWithoutAnyHelper) {
  NumericEmitter e(Model("float"));
  EXPECT_EQ(e.Store("x"), "x");
  EXPECT_EQ(e.Fetched("f"), "f");
  EXPECT_EQ(e.TexcoordValue("t"), "t");
  EXPECT_EQ(e.Helpers(), "");
}

TEST(NumericEmitter, FloatProfileStillClampsConstantsAndSaturatesColours) {
  NumericEmitter e(Model("float"));
  EXPECT_EQ(e.LoadConstant("u"), "ps1x_constant(u)");
  EXPECT_EQ(e.LoadColor("v"), "ps1x_color(v)");
  const std::string h = e.Helpers();
  EXPECT_TRUE(Has(h, "precise vec4 c = min(max(x, vec4(-1.0)), vec4(1.0));")) << h;
  EXPECT_TRUE(Has(h, "precise vec4 y = min(max(x, vec4(0.0)), vec4(1.0));")) << h;
  EXPECT_FALSE(Has(h, "ps1x_quantize")) << h;
  EXPECT_FALSE(Has(h, "ps1x_store")) << h;
}

TEST(NumericEmitter, ClampProfileClampsToTheVersionRange) {
  // clamp: range 1 below ps.1.4, 8 for ps.1.4; no quantization.
  NumericEmitter e11(Model("clamp", 11));
  EXPECT_EQ(e11.Store("x"), "ps1x_store(x)");
  EXPECT_TRUE(Has(e11.Helpers(), "min(max(x, vec4(-1.0)), vec4(1.0))"));
  EXPECT_FALSE(Has(e11.Helpers(), "ps1x_quantize"));
  NumericEmitter e14(Model("clamp", 14));
  e14.Store("x");
  EXPECT_TRUE(Has(e14.Helpers(), "min(max(x, vec4(-8.0)), vec4(8.0))")) << e14.Helpers();
}

TEST(NumericEmitter, Fixed8QuantizesBy255WithoutADivision) {
  NumericEmitter e(Model("fixed8"));
  EXPECT_EQ(e.Store("x"), "ps1x_store(x)");
  EXPECT_EQ(e.Fetched("f"), "ps1x_quantize(f)");
  EXPECT_EQ(e.TexcoordValue("t"), "ps1x_quantize(t)");
  const std::string h = e.Helpers();
  EXPECT_TRUE(Has(h, "precise vec4 v = x * 255.0;")) << h;
  EXPECT_TRUE(Has(h, "precise vec4 r = roundEven(v);")) << h;
  // k / 255 as (k * hi) + (k * lo): OpFDiv may be 2.5 ULP off on a device, a multiply and
  // an add are correctly rounded (semantics.h Quantize). A fetch or a texture coordinate
  // may lie outside the register range: the general helper.
  const sem::QuantizeStep step = sem::QuantizeStepOf(255.0f);
  const std::string hi = FloatLiteral(step.hi), lo = FloatLiteral(step.lo);
  EXPECT_TRUE(Has(h,
                  "vec4 ps1x_quantize(vec4 x) {\n  precise vec4 v = x * 255.0;\n  precise "
                  "vec4 r = roundEven(v);\n  precise vec4 q = (r * " +
                      hi + ") + (r * " + lo + ");"))
      << h;
  // A register write is clamped first, so its codes are -255..255, for which r * hi is exact
  // (hi = 2056 * 2^-19, 255 * 257 < 2^24): one fma, fused or not the same sum.
  EXPECT_TRUE(Has(h,
                  "vec4 ps1x_quantize_r(vec4 x) {\n  precise vec4 v = x * 255.0;\n  precise "
                  "vec4 r = roundEven(v);\n  precise vec4 q = fma(r, vec4(" +
                      hi + "), r * " + lo + ");"))
      << h;
  EXPECT_FALSE(Has(h, "r / ")) << h;
  // The clamp comes before the quantization (Store = Quantize(RangeClamp(x))).
  EXPECT_LT(h.find("precise vec4 c = min(max(x, vec4(-1.0)), vec4(1.0));\n"
                   "  precise vec4 q = ps1x_quantize_r(c);"),
            h.size())
      << h;
  // The quantize helpers are defined before ps1x_store uses them.
  EXPECT_LT(h.find("vec4 ps1x_quantize("), h.find("vec4 ps1x_store("));
  EXPECT_LT(h.find("vec4 ps1x_quantize_r("), h.find("vec4 ps1x_store("));
}

TEST(NumericEmitter, TheFusedFormOnlyWhereEveryCodeIsExact) {
  // 1/255's hi is 2056 * 2^-19 = 257 * 2^-16: r * hi is exact for |r| <= 2^24 / 257 = 65280.
  // A range of 255 has codes up to 255 * 255 + 1 = 65026: fused. A range of 256 has codes up
  // to 65281: two products.
  struct Case {
    const char* spec;
    bool fused;
  } cases[] = {{"fixed8", true},
               {"range=255,step=1/255", true},
               {"range=256,step=1/255", false},
               {"step=1/255", false},  // no range clamp: a write may have any code
               // 1/1000: hi = 2097 * 2^-21, limit floor(2^24 / 2097) = 8000: range 7 has
               // codes up to 7001, range 8 up to 8001.
               {"range=7,step=1/1000", true},
               {"range=8,step=1/1000", false},
               {"fixed12", false}};  // 1/4096: one exact multiply, nothing to fuse
  for (const Case& c : cases) {
    NumericEmitter e(Model(c.spec));
    EXPECT_EQ(e.LoadConstant("x"), "ps1x_constant(x)");
    e.Store("x");
    EXPECT_EQ(Has(e.Helpers(), "fma("), c.fused) << c.spec << "\n" << e.Helpers();
  }
  // Without fusing (--no-optimize) every quantization uses the two products.
  NumericEmitter literal(Model("fixed8"), /*fuse=*/false);
  literal.Store("x");
  literal.LoadColor("v");
  EXPECT_FALSE(Has(literal.Helpers(), "fma(")) << literal.Helpers();
  EXPECT_FALSE(Has(literal.Helpers(), "ps1x_quantize_r")) << literal.Helpers();
}

TEST(NumericEmitter, Fixed12UsesTheSigned4Dot12Range) {
  // fixed12: [-8, 8 - 1/4096] = [-8, 7.999755859375], step 1/4096.
  NumericEmitter e(Model("fixed12", 14));
  e.Store("x");
  const std::string h = e.Helpers();
  EXPECT_TRUE(Has(h, "vec4(" + FloatLiteral(7.999755859375f) + ")")) << h;
  EXPECT_TRUE(Has(h, "x * 4096.0;")) << h;
  EXPECT_TRUE(Has(h, "precise vec4 q = r * " + FloatLiteral(1.0f / 4096.0f) + ";")) << h;  // exact
}

TEST(NumericEmitter, EachRoundingRule) {
  struct Case {
    const char* spec;
    const char* round;
  } cases[] = {{"step=1/16,round=even", "roundEven(v)"},
               {"step=1/16,round=up", "floor(v + 0.5)"},
               {"step=1/16,round=zero", "trunc(v)"},
               {"step=1/16,round=floor", "floor(v)"}};
  for (const Case& c : cases) {
    NumericEmitter e(Model(c.spec));
    e.Store("x");
    EXPECT_TRUE(Has(e.Helpers(), std::string("precise vec4 r = ") + c.round + ";"))
        << c.spec << "\n"
        << e.Helpers();
    EXPECT_TRUE(Has(e.Helpers(), "x * 16.0;"));
  }
}

TEST(NumericEmitter, QuantizesOnlyTheSelectedValues) {
  NumericEmitter e(Model("step=1/255,quantize=writes"));
  EXPECT_EQ(e.Fetched("f"), "f");
  EXPECT_EQ(e.TexcoordValue("t"), "t");
  EXPECT_EQ(e.Store("x"), "ps1x_store(x)");
  e.LoadConstant("u");
  e.LoadColor("v");
  const std::string h = e.Helpers();
  // Constants and colours are clamped but not quantized.
  EXPECT_TRUE(Has(h,
                  "vec4 ps1x_constant(vec4 x) {\n"
                  "  precise vec4 c = min(max(x, vec4(-1.0)), vec4(1.0));\n"
                  "  return c;\n}"))
      << h;
  EXPECT_TRUE(Has(h,
                  "vec4 ps1x_color(vec4 x) {\n"
                  "  precise vec4 c = ps1x_saturate(x);\n"
                  "  return c;\n}"))
      << h;
}

TEST(NumericEmitter, OneSidedRangeSpellsInfinity) {
  // min=-2 sets clamp_range with the maximum left at +infinity.
  NumericEmitter e(Model("min=-2"));
  e.Store("x");
  EXPECT_TRUE(Has(e.Helpers(), "min(max(x, vec4(-2.0)), vec4(uintBitsToFloat(0x7F800000u)))"))
      << e.Helpers();
}

}  // namespace
}  // namespace ps1x::glsl
