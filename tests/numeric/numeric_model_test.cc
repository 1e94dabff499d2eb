// Profiles and the --precision parser (architecture.md "The numeric model").
#include <gtest/gtest.h>

#include <cmath>

#include "frontend/semantics/numeric_model.h"

namespace ps1x {
namespace {

NumericModel Resolve(std::string_view spec, int version = 11) {
  auto m = ResolveNumericModel(spec, version);
  EXPECT_TRUE(m.ok()) << spec << ": " << m.error().message;
  return m ? *m : NumericModel{};
}

std::string ErrorOf(std::string_view spec) {
  auto m = ResolveNumericModel(spec, 11);
  EXPECT_FALSE(m.ok()) << spec;
  return m ? std::string() : m.error().message;
}

TEST(NumericModelTest, Profiles) {
  NumericModel f = Resolve("float");
  EXPECT_FALSE(f.clamp_range);
  EXPECT_FALSE(f.quantizes());
  NumericModel c11 = Resolve("clamp", 11);
  EXPECT_TRUE(c11.clamp_range);
  EXPECT_EQ(c11.range_max, 1.0f);
  EXPECT_EQ(Resolve("clamp", 14).range_min, -8.0f);
  NumericModel f8 = Resolve("fixed8");
  EXPECT_EQ(f8.scale, 255.0f);
  EXPECT_EQ(f8.range_min, -1.0f);
  EXPECT_TRUE(f8.quantize_register_writes && f8.quantize_constants && f8.quantize_color_inputs &&
              f8.quantize_texture_fetches && f8.quantize_texcoords);
  NumericModel f12 = Resolve("fixed12");
  EXPECT_EQ(f12.scale, 4096.0f);
  EXPECT_EQ(f12.range_max, 8.0f - 1.0f / 4096.0f);
  // default: fixed8 for ps.1.0-1.3, fixed12 for ps.1.4.
  EXPECT_EQ(Resolve("default", 13).name, "fixed8");
  EXPECT_EQ(Resolve("default", 14).name, "fixed12");
}

TEST(NumericModelTest, CustomRangeAndStep) {
  NumericModel m = Resolve("range=8,step=1/4096");
  EXPECT_EQ(m.name, "custom");
  EXPECT_TRUE(m.clamp_range);
  EXPECT_EQ(m.range_min, -8.0f);
  EXPECT_EQ(m.range_max, 8.0f);
  EXPECT_EQ(m.scale, 4096.0f);
  EXPECT_EQ(m.rounding, Rounding::kNearestEven);
  // A step without an explicit quantize list quantizes everything.
  EXPECT_TRUE(m.quantize_register_writes && m.quantize_constants && m.quantize_texcoords);
  // Decimal steps that are 1/N.
  EXPECT_EQ(Resolve("step=0.25").scale, 4.0f);
  EXPECT_EQ(Resolve("step=1/255").scale, 255.0f);
  // min/max separately.
  NumericModel mm = Resolve("min=-2,max=1.5");
  EXPECT_EQ(mm.range_min, -2.0f);
  EXPECT_EQ(mm.range_max, 1.5f);
  EXPECT_FALSE(Resolve("range=inf").clamp_range);
}

TEST(NumericModelTest, CustomRoundingQuantizeAndQuirks) {
  EXPECT_EQ(Resolve("step=1/4,round=up").rounding, Rounding::kNearestUp);
  EXPECT_EQ(Resolve("step=1/4,round=zero").rounding, Rounding::kTowardZero);
  EXPECT_EQ(Resolve("step=1/4,round=floor").rounding, Rounding::kFloor);
  NumericModel q = Resolve("step=1/255,quantize=writes+constants");
  EXPECT_TRUE(q.quantize_register_writes);
  EXPECT_TRUE(q.quantize_constants);
  EXPECT_FALSE(q.quantize_color_inputs);
  EXPECT_FALSE(q.quantize_texture_fetches);
  EXPECT_FALSE(q.quantize_texcoords);
  NumericModel b = Resolve("base=fixed8,cnd_quirk=off");
  EXPECT_EQ(b.scale, 255.0f);
  EXPECT_FALSE(b.quirk_coissued_cnd_selects_src1);
  EXPECT_TRUE(Resolve("texbeml_clamp=on").quirk_texbeml_clamp_luminance);
}

TEST(NumericModelTest, CustomErrors) {
  EXPECT_NE(ErrorOf("nonsense"), "");
  EXPECT_NE(ErrorOf("step=0.3").find("1/N"), std::string::npos);
  EXPECT_NE(ErrorOf("step=2"), "");
  EXPECT_NE(ErrorOf("range=-1"), "");
  EXPECT_NE(ErrorOf("foo=1").find("unknown precision key"), std::string::npos);
  EXPECT_NE(ErrorOf("quantize=bogus"), "");
  EXPECT_NE(ErrorOf("min=1,max=0"), "");
  EXPECT_NE(ErrorOf("round=sideways"), "");
  EXPECT_NE(ErrorOf("cnd_quirk=maybe"), "");
  EXPECT_NE(ErrorOf("range"), "");
  EXPECT_NE(ErrorOf("base=range=1"), "");
  EXPECT_NE(ErrorOf("step=1/0"), "");
}

TEST(NumericModelTest, FilterKeys) {
  // Every named profile filters as lavapipe does and breaks cube ties Z, then Y.
  for (const char* name : {"float", "clamp", "fixed8", "fixed12", "default"}) {
    NumericModel m = Resolve(name);
    EXPECT_EQ(m.filter.math, FilterMath::kLavapipe) << name;
    EXPECT_EQ(m.filter.cube_ties, CubeTieRule::kZYX) << name;
  }
  NumericModel f = Resolve("base=fixed8,filter=fixed,subtexel=6,cube_ties=xyz");
  EXPECT_EQ(f.filter.math, FilterMath::kFixed);
  EXPECT_EQ(f.filter.subtexel_bits, 6);
  EXPECT_EQ(f.filter.cube_ties, CubeTieRule::kXYZ);
  EXPECT_EQ(f.scale, 255.0f);  // the base profile's other fields stay
  EXPECT_EQ(Resolve("filter=float").filter.math, FilterMath::kFloat);
  EXPECT_EQ(Resolve("base=fixed8,filter=fixed").filter.subtexel_bits, 8);
  EXPECT_NE(ErrorOf("filter=bilinear").find("lavapipe, float or fixed"), std::string::npos);
  EXPECT_NE(ErrorOf("subtexel=0").find("1 to 16"), std::string::npos);
  EXPECT_NE(ErrorOf("subtexel=17"), "");
  EXPECT_NE(ErrorOf("subtexel=2.5"), "");
  EXPECT_NE(ErrorOf("cube_ties=yxz").find("zyx or xyz"), std::string::npos);
  // The default filter keys are left out of the description.
  EXPECT_EQ(Describe(Resolve("base=fixed8,cnd_quirk=off")).find("filter"), std::string::npos);
  EXPECT_NE(
      Describe(Resolve("base=fixed8,filter=fixed,subtexel=6")).find(",filter=fixed,subtexel=6"),
      std::string::npos);
}

TEST(NumericModelTest, DescribeRoundTrips) {
  for (const char* spec :
       {"range=8,step=1/4096", "min=-2,max=1.5,step=1/16,round=floor",
        "step=1/255,quantize=writes+constants", "base=fixed8,cnd_quirk=off", "texbeml_clamp=on",
        "max=8,min=-8,step=1/4096,round=up,quantize=fetches+texcoords",
        "base=fixed8,filter=fixed,subtexel=6", "base=fixed12,filter=float,cube_ties=xyz",
        "base=fixed8,cube_ties=zyx,filter=lavapipe"}) {
    NumericModel a = Resolve(spec);
    std::string text = Describe(a);
    NumericModel b = Resolve(text);
    EXPECT_EQ(a.clamp_range, b.clamp_range) << spec << " -> " << text;
    EXPECT_EQ(a.range_min, b.range_min) << text;
    EXPECT_EQ(a.range_max, b.range_max) << text;
    EXPECT_EQ(a.scale, b.scale) << text;
    EXPECT_EQ(a.rounding, b.rounding) << text;
    EXPECT_EQ(a.quantize_register_writes, b.quantize_register_writes) << text;
    EXPECT_EQ(a.quantize_constants, b.quantize_constants) << text;
    EXPECT_EQ(a.quantize_color_inputs, b.quantize_color_inputs) << text;
    EXPECT_EQ(a.quantize_texture_fetches, b.quantize_texture_fetches) << text;
    EXPECT_EQ(a.quantize_texcoords, b.quantize_texcoords) << text;
    EXPECT_EQ(a.quirk_coissued_cnd_selects_src1, b.quirk_coissued_cnd_selects_src1) << text;
    EXPECT_EQ(a.quirk_texbeml_clamp_luminance, b.quirk_texbeml_clamp_luminance) << text;
    EXPECT_TRUE(a.filter == b.filter) << text;
  }
  EXPECT_EQ(Describe(Resolve("fixed8")), "fixed8");
}

}  // namespace
}  // namespace ps1x
