// The tiled executor's plan (tiled_plan.h) takes the value analysis's proofs: each side of a
// range clamp and each quantization that cannot change a value is left out of the step's
// kernel, with the draw's API constants known; without `optimize` every step runs. The
// expected kernels are derived by hand from the intervals of the operands (fixed8: range
// [-1, 1], a step of 1/255, colour inputs saturated).
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/semantics/numeric_model.h"
#include "runtime/interpreter/internal.h"
#include "runtime/interpreter/tiled_plan.h"
#include "tests/interpreter/test_util.h"

namespace ps1x::interp::tiled {
namespace {

constexpr const char* kProgram =
    "ps.1.1\n"
    "def c0, 0.5, 0.25, 1, 0\n"
    "mul r0, v0, c0\n"    // [0, 1] * [0, 1]: inside the range, off the grid
    "mov r1, r0\n"        // a stored register: inside the range, on the grid
    "add r0, r0, c1\n"    // c1 = 1 (an API constant): [1, 2], only the upper side can act
    "add r1, -r1, -c2\n"  // c2 = 1: [-2, -1], only the lower side can act
    "sub r0, r0, c1\n";   // [1, 1] - 1 = 0: inside the range

std::shared_ptr<const Texture> Shared(std::optional<Texture> t) {
  EXPECT_TRUE(t.has_value());
  return t ? std::make_shared<const Texture>(std::move(*t)) : nullptr;
}

// The finish kernel's [shift][sat][sides][quantizer] indices, for failure messages.
std::string Which(const KernelTable& k, FinishKernel f) {
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < kNumClampSides; ++c)
        for (int q = 0; q < kNumQuantizers; ++q)
          if (k.finish[a][b][c][q] == f)
            return "finish[" + std::to_string(a) + "][" + std::to_string(b) + "][" +
                   std::to_string(c) + "][" + std::to_string(q) + "]";
  return "another kernel";
}

// A program planned for the inputs set on `inputs` before Make (the prepared program points
// into this struct, which outlives the plan).
struct Planned {
  ir::Program program;
  NumericModel model;
  Inputs inputs;
  detail::Prepared prep;

  Plan Make(const char* text, const char* profile, bool optimize = true) {
    program = testing::Compile(text);
    model = testing::Model(profile, program);
    const std::string err = detail::Prepare(program, model, inputs, &prep);
    EXPECT_EQ(err, "");
    return err.empty() ? MakePlan(prep, BaselineKernels(), optimize) : Plan{};
  }
};

// kProgram with c1 = c2 = 1.
Plan PlanWithKnownOnes(Planned* p, bool optimize) {
  p->inputs.constants[1] = {1, 1, 1, 1};
  p->inputs.constants[2] = {1, 1, 1, 1};
  return p->Make(kProgram, "fixed8", optimize);
}

TEST(TiledPlanTest, LeavesOutTheClampSidesAndQuantizationsTheAnalysisProvesIdle) {
  Planned p;
  const Plan plan = PlanWithKnownOnes(&p, true);
  const KernelTable& k = BaselineKernels();
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_EQ(plan.steps[0].finish, k.finish[0][0][kClampNone][kEvenBounded]) << "mul";
  EXPECT_EQ(plan.steps[1].finish, k.finish[0][0][kClampNone][0]) << "mov";
  EXPECT_EQ(plan.steps[2].finish == k.finish[0][0][kClampAbove][0] ||
                plan.steps[2].finish == k.finish[0][0][kClampAbove][kEvenBounded],
            true)
      << "add: only the upper side";
  EXPECT_EQ(plan.steps[3].finish == k.finish[0][0][kClampBelow][0] ||
                plan.steps[3].finish == k.finish[0][0][kClampBelow][kEvenBounded],
            true)
      << "add: only the lower side";
  EXPECT_EQ(plan.steps[4].finish == k.finish[0][0][kClampNone][0] ||
                plan.steps[4].finish == k.finish[0][0][kClampNone][kEvenBounded],
            true)
      << "sub: no side";
  // The fused kernels agree with the finish kernels.
  EXPECT_EQ(plan.steps[0].fused, k.fused[int(Op::kMul)][0][0][kClampNone][1]);
  EXPECT_EQ(plan.steps[1].fused, k.fused[int(Op::kMov)][0][0][kClampNone][0]);
}

TEST(TiledPlanTest, WithoutOptimizeEveryStepRuns) {
  Planned p;
  const Plan plan = PlanWithKnownOnes(&p, false);
  const KernelTable& k = BaselineKernels();
  ASSERT_EQ(plan.steps.size(), 5u);
  for (const Step& st : plan.steps) EXPECT_EQ(st.finish, k.finish[0][0][kClampBoth][kEvenBounded]);
}

TEST(TiledPlanTest, UnknownConstantsAreNotAssumed) {
  // The same program with c1 = c2 = 0 (the default): `add r0, r0, c1` is [0, 1], no side.
  Planned p;
  const Plan plan = p.Make(kProgram, "fixed8");
  const KernelTable& k = BaselineKernels();
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_EQ(plan.steps[2].finish == k.finish[0][0][kClampNone][0] ||
                plan.steps[2].finish == k.finish[0][0][kClampNone][kEvenBounded],
            true);
}

TEST(TiledPlanTest, AStagesTextureFormatBoundsItsFetches) {
  // tex t0 from an rgba8 texture reads [0, 1] (point: its codes / 255, quantized unchanged;
  // linear: sums within an ULP of [0, 1], which the fixed8 quantization rounds back into it),
  // inside fixed8's [-1, 1]: no clamp side and, the fetch being quantized, no quantization;
  // t0 - c1 with c1 = 1 is in [-1, 0]. A linear fetch may also be NaN (at an infinite
  // coordinate), which only the lower side, Max(x, -1), turns into -1: it keeps that side, and
  // the stored t0 in [-1, 1] gives t0 - 1 in [-2, 0], the lower side again. From an rgba32f
  // texture nothing is known: its fetch keeps both sides, and the sub the lower one.
  const char* program_text =
      "ps.1.1\n"
      "tex t0\n"
      "sub r0, t0, c1\n";
  for (Filter filter : {Filter::kPoint, Filter::kLinear}) {
    for (TexelFormat format : {TexelFormat::kRgba8, TexelFormat::kRgba32f}) {
      Planned p;
      p.inputs.constants[1] = {1, 1, 1, 1};
      p.inputs.stages[0].texture =
          format == TexelFormat::kRgba8
              ? Shared(
                    MakeTexture(TextureType::k2d, 2, 2, 1, format, std::vector<double>(16, 255.0)))
              : Shared(MakeFloatTexture(TextureType::k2d, 2, 2, 1,
                                        std::vector<Float4>(4, Float4{0.5f, 0, 0, 1})));
      p.inputs.stages[0].sampler.filter = filter;
      const Plan plan = p.Make(program_text, "fixed8");
      const KernelTable& k = BaselineKernels();
      ASSERT_EQ(plan.steps.size(), 2u);
      const bool known = format == TexelFormat::kRgba8 && filter == Filter::kPoint;
      const int fetch_sides = format == TexelFormat::kRgba32f ? kClampBoth
                              : known                         ? kClampNone
                                                              : kClampBelow;
      EXPECT_EQ(plan.steps[0].finish, k.finish[0][0][fetch_sides][0])
          << "tex, format " << int(format) << ", filter " << int(filter) << ": "
          << Which(k, plan.steps[0].finish);
      const int sides = known ? kClampNone : kClampBelow;
      EXPECT_TRUE(plan.steps[1].finish == k.finish[0][0][sides][0] ||
                  plan.steps[1].finish == k.finish[0][0][sides][kEvenBounded])
          << "sub, format " << int(format) << ", filter " << int(filter) << ": "
          << Which(k, plan.steps[1].finish);
    }
  }
}

TEST(TiledPlanTest, ABorderColourOutsideTheFormatWidensTheRange) {
  // A signed format reads [-1, 1]; a border colour widens that. fixed8's range is [-1, 1]:
  // a border of 1 leaves no side, one of 4 brings back the upper side; fixed12's is
  // [-8, 8 - 1/4096]: 4 leaves no side, 9 the upper one. The fetches are quantized and so on
  // the grid (no quantization at the Store).
  const struct {
    const char* profile;
    float border;
    int sides;
  } cases[] = {{"fixed8", 1.0f, kClampNone},
               {"fixed8", 4.0f, kClampAbove},
               {"fixed12", 4.0f, kClampNone},
               {"fixed12", 9.0f, kClampAbove}};
  for (const auto& c : cases) {
    Planned p;
    p.inputs.stages[0].texture =
        Shared(MakeTexture(TextureType::k2d, 1, 1, 1, TexelFormat::kV8u8, {-128.0, 127.0}));
    p.inputs.stages[0].sampler.SetAddress(AddressMode::kBorder);
    p.inputs.stages[0].sampler.border = {c.border, 0, 0, 1};
    const Plan plan = p.Make("ps.1.4\ntexld r0, t0\n", c.profile);
    const KernelTable& k = BaselineKernels();
    ASSERT_EQ(plan.steps.size(), 1u);
    EXPECT_EQ(plan.steps[0].finish, k.finish[0][0][c.sides][0])
        << c.profile << ", border " << c.border << ": " << Which(k, plan.steps[0].finish);
  }
}

// An input with one value at every pixel (no pixel array, no gradient: KnownInputs) is known
// exactly: v0 = (0.25, 0, 0, 0) loads as 64/255, so v0 + v0 = 128/255 needs no clamp side,
// where a v0 anywhere in [0, 1] gives [0, 2] and the upper side. A gradient is not assumed.
TEST(TiledPlanTest, AnInputOfOneValueIsKnown) {
  const KernelTable& k = BaselineKernels();
  auto sides_of_add = [&](bool gradient) {
    Planned p;
    p.inputs.colors[0].value = {0.25f, 0, 0, 0};
    if (gradient)
      p.inputs.colors[0].gradient =
          Gradient{p.inputs.colors[0].value, p.inputs.colors[0].value, p.inputs.colors[0].value};
    const Plan plan = p.Make("ps.1.1\nadd r0, v0, v0\n", "fixed8");
    EXPECT_EQ(plan.steps.size(), 1u);
    for (int sides = 0; sides < kNumClampSides; ++sides)
      for (int q = 0; q < kNumQuantizers; ++q)
        if (!plan.steps.empty() && plan.steps[0].finish == k.finish[0][0][sides][q]) return sides;
    return -1;
  };
  EXPECT_EQ(sides_of_add(false), kClampNone);
  EXPECT_EQ(sides_of_add(true), kClampAbove);
}

// A linear fetch at an infinite coordinate has NaN weights and returns NaN in every channel;
// the Store's lower side, Max(NaN, -1), makes it -1 (semantics.h Max), so r0 = -1 and the
// output is (0, 0, 0, 0), with the analysis and without it.
TEST(TiledPlanTest, ALinearFetchAtAnInfiniteCoordinateKeepsItsClamp) {
  const ir::Program program = testing::Compile("ps.1.1\ntex t0\nmov r0, t0\n");
  const NumericModel model = testing::Model("fixed8", program);
  Inputs inputs;
  inputs.width = 4;
  inputs.height = 1;
  inputs.texcoords[0].value = {std::numeric_limits<float>::infinity(), 0.5f, 0, 1};
  inputs.stages[0].texture = Shared(
      MakeTexture(TextureType::k2d, 2, 2, 1, TexelFormat::kRgba8, std::vector<double>(16, 255.0)));
  inputs.stages[0].sampler.filter = Filter::kLinear;
  for (bool optimize : {true, false}) {
    Options options;
    options.optimize = optimize;
    Output out;
    ASSERT_EQ(interp::Run(program, model, inputs, &out, options), "");
    for (const Float4& c : out.color)
      for (float x : c) EXPECT_EQ(x, -1.0f) << "optimize " << optimize;
    for (const auto& px : out.rgba8) EXPECT_EQ(px, (std::array<uint8_t, 4>{0, 0, 0, 0}));
  }
}

// A fetch's quantization and the Store's clamp run as one kernel, clamp first, where the two
// commute: fixed8's bounds -1 and 1 are grid values, so a linear rgba8 fetch (kEvenBounded,
// |v| <= 1 + 2^-20) with its lower side runs finish[0][0][kClampBelow][kEvenBounded]. With
// the step 1/4543, Quantize(1) = 1.00000012 is not 1, and with a range from 0 a bound is zero:
// no fused kernel.
TEST(TiledPlanTest, AFetchAndItsClampRunAsOneKernelWhereTheyCommute) {
  const KernelTable& k = BaselineKernels();
  auto fused = [&](const char* profile) {
    Planned p;
    p.inputs.stages[0].texture = Shared(MakeTexture(TextureType::k2d, 2, 2, 1, TexelFormat::kRgba8,
                                                    std::vector<double>(16, 255.0)));
    p.inputs.stages[0].sampler.filter = Filter::kLinear;
    const Plan plan = p.Make("ps.1.1\ntex t0\nmov r0, t0\n", profile);
    EXPECT_EQ(plan.steps.size(), 2u);
    return plan.steps.empty() ? nullptr : plan.steps[0].fetch_finish;
  };
  EXPECT_EQ(fused("fixed8"), k.finish[0][0][kClampBelow][kEvenBounded]);
  EXPECT_EQ(fused("range=1,step=1/4543,round=floor"), nullptr);
  EXPECT_EQ(fused("min=0,max=1,step=1/255"), nullptr);
  EXPECT_EQ(fused("float"), nullptr);  // no fetch quantization
}

}  // namespace
}  // namespace ps1x::interp::tiled
