// The tiled executor's plan (tiled_plan.h) takes the value analysis's proofs: each side of a
// range clamp and each quantization that cannot change a value is left out of the step's
// kernel, with the draw's API constants known; without `optimize` every step runs. The
// expected kernels are derived by hand from the intervals of the operands (fixed8: range
// [-1, 1], a step of 1/255, colour inputs saturated).
#include <gtest/gtest.h>

#include "frontend/semantics/numeric_model.h"
#include "runtime/interpreter/internal.h"
#include "runtime/interpreter/tiled_plan.h"
#include "tests/interpreter/test_util.h"

namespace ps1x::interp::tiled {
namespace {

constexpr const char* kProgram =
    "ps.1.1\n"
    "def c0, 0.5, 0.25, 1, 0\n"
    "mul r0, v0, c0\n"      // [0, 1] * [0, 1]: inside the range, off the grid
    "mov r1, r0\n"          // a stored register: inside the range, on the grid
    "add r0, r0, c1\n"      // c1 = 1 (an API constant): [1, 2], only the upper side can act
    "add r1, -r1, -c2\n"    // c2 = 1: [-2, -1], only the lower side can act
    "sub r0, r0, c1\n";     // [1, 1] - 1 = 0: inside the range

struct Planned {
  ir::Program program;
  NumericModel model;
  Inputs inputs;
  detail::Prepared prep;
};

void Prepare(Planned* p) {
  p->program = testing::Compile(kProgram);
  p->model = testing::Model("fixed8", p->program);
  p->inputs.constants[1] = {1, 1, 1, 1};
  p->inputs.constants[2] = {1, 1, 1, 1};
  ASSERT_EQ(detail::Prepare(p->program, p->model, p->inputs, &p->prep), "");
}

TEST(TiledPlanTest, LeavesOutTheClampSidesAndQuantizationsTheAnalysisProvesIdle) {
  Planned p;
  ASSERT_NO_FATAL_FAILURE(Prepare(&p));
  const KernelTable& k = BaselineKernels();
  const Plan plan = MakePlan(p.prep, k, true);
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
  ASSERT_NO_FATAL_FAILURE(Prepare(&p));
  const KernelTable& k = BaselineKernels();
  const Plan plan = MakePlan(p.prep, k, false);
  ASSERT_EQ(plan.steps.size(), 5u);
  for (const Step& st : plan.steps) EXPECT_EQ(st.finish, k.finish[0][0][kClampBoth][kEvenBounded]);
}

TEST(TiledPlanTest, UnknownConstantsAreNotAssumed) {
  // The same program with c1 = c2 = 0 (the default): `add r0, r0, c1` is [0, 1], no side.
  Planned p;
  p.program = testing::Compile(kProgram);
  p.model = testing::Model("fixed8", p.program);
  ASSERT_EQ(detail::Prepare(p.program, p.model, p.inputs, &p.prep), "");
  const KernelTable& k = BaselineKernels();
  const Plan plan = MakePlan(p.prep, k, true);
  ASSERT_EQ(plan.steps.size(), 5u);
  EXPECT_EQ(plan.steps[2].finish == k.finish[0][0][kClampNone][0] ||
                plan.steps[2].finish == k.finish[0][0][kClampNone][kEvenBounded],
            true);
}

}  // namespace
}  // namespace ps1x::interp::tiled
