// The cross-check driver with a scripted GPU: the "GPU" is the reference interpreter run on
// the inputs it reports as captured, optionally with its frame, its inputs or its texture
// filtering altered, so each classification path is exercised with known causes.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "runtime/compare/cross_check.h"
#include "tests/compare/load_util.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

struct FakeGpu {
  std::function<void(interp::Output&)> perturb_frame;
  std::function<void(std::vector<CapturedInput>&)> perturb_inputs;
  bool linear_as_point = false;           ///< the fake texture unit only point-samples
  std::optional<CubeTieRule> cube_ties;   ///< the fake texture unit's tie rule, if not the model's
  std::optional<FilterMath> filter_math;  ///< its filter arithmetic, if not the model's
  std::optional<ErrorKind> fail;
  int calls = 0;

  Result<GpuRun> operator()(const GpuRequest& req) {
    ++calls;
    if (fail) return Error{*fail, "no device here"};
    GpuRun run;
    const scene::LoadedScene& ls = *req.scene;
    const int w = ls.scene.width, h = ls.scene.height;
    std::vector<CapturedInput> inputs;
    auto capture = [&](const std::string& name, const std::map<int, scene::Input>& map, int i) {
      CapturedInput c{name, {}};
      auto it = map.find(i);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          c.values.push_back(it != map.end() ? it->second.At(x, y, w, h) : tex::Float4{0, 0, 0, 1});
      inputs.push_back(std::move(c));
    };
    for (int i = 0; i < 2; ++i)
      if (ls.use.colors[size_t(i)]) capture("v" + std::to_string(i), ls.scene.colors, i);
    for (int i = 0; i < 6; ++i)
      if (ls.use.texcoords[size_t(i)]) capture("t" + std::to_string(i), ls.scene.texcoords, i);
    if (perturb_inputs) perturb_inputs(inputs);
    interp::Inputs in = InputsFromCapture(ls, inputs);
    in.stages = req.stages;
    if (linear_as_point)
      for (auto& s : in.stages) s.sampler.filter = tex::Filter::kPoint;
    NumericModel model = *req.model;
    if (cube_ties) model.filter.cube_ties = *cube_ties;
    if (filter_math) model.filter.math = *filter_math;
    std::string error = interp::Run(ls.program, model, in, &run.frame);
    if (!error.empty()) return Error{ErrorKind::kInvalidInput, error};
    if (perturb_frame) perturb_frame(run.frame);
    if (req.capture_inputs) run.inputs = std::move(inputs);
    run.device = "scripted";
    return run;
  }
};

using test_util::Load;
using test_util::Model;

// v0.r runs from 0 to 1 across 4 pixels: centres u = 0.125, 0.375, 0.625, 0.875. In fixed8
// the colour input is quantized to 1/255: 31.875 -> 32, 95.625 -> 96, 159.375 -> 159,
// 223.125 -> 223.
const char* kGradientScene = R"({
  "shader_source": "ps.1.1\nmov r0, v0\n", "size": [4, 1],
  "inputs": {"v0": {"top_left": [0, 0, 0, 1], "top_right": [1, 0, 0, 1],
                    "bottom_left": [0, 0, 0, 1]}}})";

TEST(CrossCheckTest, IdenticalExecutionsPass) {
  scene::LoadedScene ls = Load(kGradientScene);
  FakeGpu fake;
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r)), "");
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.precision, "fixed8");
  EXPECT_EQ(r.device, "scripted");
  EXPECT_EQ(r.diff.pixels, 4u);
  EXPECT_EQ(r.diff.mismatched, 0u);
  EXPECT_EQ(r.tolerance_8bit, 0);
  EXPECT_FALSE(r.first_mismatch);
  EXPECT_EQ(r.rasterization_pixels, 0u);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_EQ(r.inputs[0].name, "v0");
  EXPECT_EQ(r.inputs[0].differing, 0u);
  ASSERT_EQ(r.reference.rgba8.size(), 4u);
  EXPECT_EQ(r.reference.rgba8[0][0], 32);
  EXPECT_EQ(r.reference.rgba8[1][0], 96);
  EXPECT_EQ(r.reference.rgba8[2][0], 159);
  EXPECT_EQ(r.reference.rgba8[3][0], 223);
  EXPECT_FALSE(r.linear_filtering);
  EXPECT_EQ(fake.calls, 1);  // no reclassification draw without mismatches
}

TEST(CrossCheckTest, AMismatchNamesThePixelBothValuesAndTheReferenceTrace) {
  scene::LoadedScene ls = Load(kGradientScene);
  FakeGpu fake;
  fake.perturb_frame = [](interp::Output& f) { f.rgba8[2][0] = 161; };
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r)), "");
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.diff.mismatched, 1u);
  EXPECT_EQ(r.diff.max_abs_diff_8bit, 2);
  EXPECT_EQ(r.arithmetic, 1u);
  EXPECT_EQ(r.filtering, 0u);
  ASSERT_TRUE(r.first_mismatch);
  const FirstMismatch& fm = *r.first_mismatch;
  EXPECT_EQ(fm.pixel.x, 2);
  EXPECT_EQ(fm.pixel.y, 0);
  EXPECT_EQ(fm.pixel.reference[0], 159);
  EXPECT_EQ(fm.pixel.gpu[0], 161);
  EXPECT_EQ(fm.kind, MismatchKind::kArithmetic);
  ASSERT_EQ(fm.reference_trace.size(), 1u);
  EXPECT_EQ(fm.reference_trace[0].instruction, "mov r0, v0");
  EXPECT_EQ(fm.reference_trace[0].line, 2);
  EXPECT_EQ(fm.reference_trace[0].destination, "r0");
  EXPECT_FLOAT_EQ(fm.reference_trace[0].value[0], 159.0f / 255.0f);
  // The scripted GPU returns no trace: the report says so instead of naming an instruction.
  EXPECT_NE(fm.divergence.find("could not be traced"), std::string::npos);
  EXPECT_FALSE(fm.first_divergence.has_value());
}

TEST(CrossCheckTest, FloatAllowsOneUnitAndNoMore) {
  scene::LoadedScene ls = Load(kGradientScene);
  CheckResult r;
  FakeGpu one;
  one.perturb_frame = [](interp::Output& f) { f.rgba8[0][0] += 1; };
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("float"), std::ref(one), {}, &r)), "");
  EXPECT_EQ(r.tolerance_8bit, 1);
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.diff.differing, 1u);
  FakeGpu two;
  two.perturb_frame = [](interp::Output& f) { f.rgba8[0][0] += 2; };
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("float"), std::ref(two), {}, &r)), "");
  EXPECT_FALSE(r.passed());
  // clamp, fixed8 and fixed12 allow no difference at all.
  for (const char* p : {"clamp", "fixed8", "fixed12"}) ASSERT_EQ(ToleranceFor(Model(p)), 0) << p;
}

TEST(CrossCheckTest, TheReferenceSeesTheCapturedInputs) {
  scene::LoadedScene ls = Load(kGradientScene);
  FakeGpu fake;
  // The rasterizer hands pixel 0 v0.r = 0.125 + 1/255: quantized 31.875 + 1 -> 33 instead of
  // 32. Both executions see it, so they agree; the analytic reference would not.
  fake.perturb_inputs = [](std::vector<CapturedInput>& in) {
    in[0].values[0][0] = 0.125f + 1.0f / 255.0f;
  };
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r)), "");
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.reference.rgba8[0][0], 33);
  EXPECT_EQ(r.rasterization_pixels, 1u);
  EXPECT_EQ(r.rasterization_max_diff_8bit, 1);
  ASSERT_EQ(r.inputs.size(), 1u);
  EXPECT_EQ(r.inputs[0].differing, 1u);
  EXPECT_GT(r.inputs[0].max_ulps, 0u);
}

// A 2x1 texture (R = 0, then 255), linear, wrap, sampled at u = 0.125, 0.375, 0.625, 0.875
// (t0 from 0 to 1 across 4 pixels; v = 0 reads the single row on both sides of the filter).
// Texel space x = 2u - 0.5: -0.25, 0.25, 0.75, 1.25.
//   linear: a = 0.75 (texels -1 -> 1 and 0), 0.25 (0, 1), 0.75 (0, 1), 0.25 (1, 2 -> 0):
//           0.25, 0.25, 0.75, 0.75 -> codes 64, 64, 191, 191 (63.75 and 191.25 rounded)
//   point : floor(2u) = 0, 0, 1, 1 -> codes 0, 0, 255, 255.
const char* kLinearScene = R"({
  "shader_source": "ps.1.1\ntex t0\nmov r0, t0\n", "size": [4, 1],
  "inputs": {"t0": {"top_left": [0, 0, 0, 1], "top_right": [1, 0, 0, 1],
                    "bottom_left": [0, 0, 0, 1]}},
  "textures": {"0": {"type": "2d", "size": [2, 1], "format": "rgba8",
                     "texels": [[0, 0, 0, 255], [255, 0, 0, 255]],
                     "filter": "linear", "address": "wrap"}}})";

TEST(CrossCheckTest, MismatchesThatVanishWithPointSamplingAreFiltering) {
  scene::LoadedScene ls = Load(kLinearScene);
  FakeGpu fake;
  fake.linear_as_point = true;
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r)), "");
  EXPECT_TRUE(r.linear_filtering);
  ASSERT_EQ(r.reference.rgba8.size(), 4u);
  EXPECT_EQ(r.reference.rgba8[0][0], 64);
  EXPECT_EQ(r.reference.rgba8[2][0], 191);
  EXPECT_EQ(r.gpu.rgba8[0][0], 0);
  EXPECT_EQ(r.gpu.rgba8[2][0], 255);
  EXPECT_EQ(r.diff.mismatched, 4u);
  EXPECT_EQ(r.filtering, 4u);
  EXPECT_EQ(r.arithmetic, 0u);
  EXPECT_EQ(fake.calls, 3);  // the point-sampled re-draw and the traced draw
  ASSERT_TRUE(r.first_mismatch);
  EXPECT_EQ(r.first_mismatch->kind, MismatchKind::kFiltering);
  ASSERT_EQ(r.first_mismatch->reference_trace.size(), 2u);
  EXPECT_EQ(r.first_mismatch->reference_trace[0].instruction, "tex t0");
  EXPECT_EQ(r.first_mismatch->reference_trace[0].destination, "t0");
}

TEST(CrossCheckTest, MismatchesThatSurvivePointSamplingAreArithmetic) {
  scene::LoadedScene ls = Load(kLinearScene);
  FakeGpu fake;
  fake.linear_as_point = true;
  fake.perturb_frame = [](interp::Output& f) { f.rgba8[0][0] += 2; };
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r)), "");
  EXPECT_EQ(r.diff.mismatched, 4u);
  EXPECT_EQ(r.filtering, 3u);
  EXPECT_EQ(r.arithmetic, 1u);
  ASSERT_TRUE(r.first_mismatch);
  EXPECT_EQ(r.first_mismatch->pixel.x, 0);
  EXPECT_EQ(r.first_mismatch->pixel.gpu[0], 2);
  EXPECT_EQ(r.first_mismatch->kind, MismatchKind::kArithmetic);
}

// Directions (1, y, 1) at the pixel centres of y from -1.25 to 2.75 over 8 pixels:
// y = -1, -0.5, 0, 0.5, 1, 1.5, 2, 2.5. The first five tie (x and z, or all three); the last
// three are Y-major. Each face of the 1x1 cube has its own colour.
const char* kCubeTieScene = R"({
  "shader_source": "ps.1.4\ntexld r0, t0\n", "size": [8, 1],
  "inputs": {"t0": {"top_left": [1, -1.25, 1, 1], "top_right": [1, 2.75, 1, 1],
                    "bottom_left": [1, -1.25, 1, 1]}},
  "textures": {"0": {"type": "cube", "size": [1, 1], "format": "rgba8",
                     "texels": [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                                [255, 255, 0, 255], [0, 255, 255, 255], [255, 0, 255, 255]]}}})";

TEST(CrossCheckTest, MismatchesOnFaceTiesAreCubeTies) {
  scene::LoadedScene ls = Load(kCubeTieScene);
  FakeGpu fake;
  fake.cube_ties = CubeTieRule::kXYZ;  // a device that prefers X
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed12", 14), std::ref(fake), {}, &r)), "");
  ASSERT_EQ(r.reference.rgba8.size(), 8u);
  // The reference (Z wins) reads +Z = (0, 255, 255) on the five ties, the fake GPU +X.
  for (int x = 0; x < 5; ++x) {
    EXPECT_EQ(r.reference.rgba8[size_t(x)][0], 0) << x;
    EXPECT_EQ(r.reference.rgba8[size_t(x)][2], 255) << x;
    EXPECT_EQ(r.gpu.rgba8[size_t(x)][0], 255) << x;
  }
  // y = 1.5: +Y = (0, 0, 255) on both sides.
  EXPECT_EQ(r.reference.rgba8[5], r.gpu.rgba8[5]);
  EXPECT_EQ(r.diff.mismatched, 5u);
  EXPECT_EQ(r.cube_tie, 5u);
  EXPECT_EQ(r.cube_tie_pixels, 5u);
  EXPECT_EQ(r.arithmetic, 0u);
  EXPECT_EQ(r.filtering, 0u);
  ASSERT_TRUE(r.first_mismatch);
  EXPECT_EQ(r.first_mismatch->kind, MismatchKind::kCubeTie);
  EXPECT_STREQ(MismatchKindName(MismatchKind::kCubeTie), "cube-tie");
}

TEST(CrossCheckTest, TiePixelsAreCountedWhenTheDeviceAgrees) {
  scene::LoadedScene ls = Load(kCubeTieScene);
  FakeGpu fake;
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed12", 14), std::ref(fake), {}, &r)), "");
  EXPECT_EQ(r.diff.mismatched, 0u);
  EXPECT_EQ(r.cube_tie_pixels, 5u);
  EXPECT_TRUE(r.passed());
}

// A two-texel ramp (codes 0 and 255) sampled at 16 coordinates: the fake device filters with
// 8-bit truncated weights (filter=fixed), the reference with float weights, so some quantized
// results differ, and every such pixel matches the reference re-run with filter=fixed.
TEST(CrossCheckTest, MismatchesExplainedByAnotherFilterArithmeticAreFiltering) {
  const char* scene = R"({
    "shader_source": "ps.1.1\ntex t0\nmov r0, t0\n", "size": [16, 1],
    "inputs": {"t0": {"top_left": [0.013, 0, 0, 1], "top_right": [0.987, 0, 0, 1],
                      "bottom_left": [0.013, 0, 0, 1]}},
    "textures": {"0": {"type": "2d", "size": [2, 1], "format": "rgba8",
                       "texels": [[0, 0, 0, 255], [255, 255, 255, 255]],
                       "filter": "linear", "address": "wrap"}}})";
  scene::LoadedScene ls = Load(scene);
  FakeGpu fake;
  fake.filter_math = FilterMath::kFixed;
  CheckResult r;
  ASSERT_EQ(test::ErrorOf(CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r)), "");
  ASSERT_GT(r.diff.mismatched, 0u);  // 8-bit weights move some of the 16 ramp values
  EXPECT_EQ(r.filtering, r.diff.mismatched);
  EXPECT_EQ(r.arithmetic, 0u);
}

TEST(CrossCheckTest, GpuFailuresAreReturned) {
  scene::LoadedScene ls = Load(kGradientScene);
  FakeGpu fake;
  fake.fail = ErrorKind::kNoDevice;
  CheckResult r;
  Status checked = CrossCheck(ls, Model("fixed8"), std::ref(fake), {}, &r);
  ASSERT_FALSE(checked);
  EXPECT_EQ(checked.error().kind, ErrorKind::kNoDevice);
  EXPECT_EQ(checked.error().message, "no device here");
}

TEST(InputsFromCaptureTest, CapturedArraysReplaceTheScenesInputs) {
  scene::LoadedScene ls = Load(kGradientScene);
  std::vector<CapturedInput> captured = {
      {"v0", std::vector<tex::Float4>(4, {1, 0, 0, 1})}, {"t9", {}}, {"v1", {}}};
  interp::Inputs in = InputsFromCapture(ls, captured);
  ASSERT_EQ(in.colors[0].pixels.size(), 4u);
  EXPECT_EQ(in.colors[0].pixels[3][0], 1.0f);
  EXPECT_TRUE(in.colors[1].pixels.empty());  // wrong size: keeps the scene's value
}

}  // namespace
}  // namespace ps1x::compare
