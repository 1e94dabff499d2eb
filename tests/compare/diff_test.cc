// Frame diffs, heat map colours, ulp distances and captured-input deviations on hand-built
// frames; every expected number is counted by hand from the frames below.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "runtime/compare/diff.h"
#include "tests/support/status.h"

namespace ps1x::compare {
namespace {

interp::Output Frame(int w, int h, std::array<uint8_t, 4> fill) {
  interp::Output o;
  o.width = w;
  o.height = h;
  o.rgba8.assign(size_t(w * h), fill);
  o.color.assign(size_t(w * h),
                 {fill[0] / 255.0f, fill[1] / 255.0f, fill[2] / 255.0f, fill[3] / 255.0f});
  o.discarded.assign(size_t(w * h), 0);
  return o;
}

TEST(DiffFramesTest, CountsChannelDifferencesAgainstTheTolerance) {
  interp::Output ref = Frame(2, 2, {10, 20, 30, 255});
  interp::Output gpu = ref;
  gpu.rgba8[1][1] = 21;  // pixel (1, 0): G off by 1
  gpu.rgba8[2][2] = 33;  // pixel (0, 1): B off by 3
  Result<DiffResult> diffed = DiffFrames(ref, gpu, {.tolerance_8bit = 1});
  ASSERT_EQ(test::ErrorOf(diffed), "");
  const DiffResult& d = *diffed;
  EXPECT_EQ(d.pixels, 4u);
  EXPECT_EQ(d.differing, 2u);
  EXPECT_EQ(d.mismatched, 1u);  // only the 3-unit difference exceeds 1
  EXPECT_EQ(d.max_abs_diff_8bit, 3);
  // 16 channel values: 14 equal, one off by 1, one off by 3.
  EXPECT_EQ(d.histogram[0], 14u);
  EXPECT_EQ(d.histogram[1], 1u);
  EXPECT_EQ(d.histogram[3], 1u);
  ASSERT_TRUE(d.first_mismatch);
  EXPECT_EQ(d.first_mismatch->x, 0);
  EXPECT_EQ(d.first_mismatch->y, 1);
  EXPECT_EQ(d.first_mismatch->reference[2], 30);
  EXPECT_EQ(d.first_mismatch->gpu[2], 33);
  EXPECT_EQ(d.first_mismatch->max_abs_diff_8bit, 3);
  EXPECT_EQ(d.mismatch_mask, (std::vector<uint8_t>{0, 0, 1, 0}));

  DiffResult exact = *DiffFrames(ref, gpu, {.tolerance_8bit = 0});
  EXPECT_EQ(exact.mismatched, 2u);
  ASSERT_TRUE(exact.first_mismatch);
  EXPECT_EQ(exact.first_mismatch->x, 1);  // row-major: (1, 0) comes before (0, 1)
  EXPECT_EQ(exact.first_mismatch->y, 0);
}

TEST(DiffFramesTest, DiscardAndDepthMismatchesCountEvenWithEqualColours) {
  interp::Output ref = Frame(3, 1, {0, 0, 0, 0});
  ref.depth_written = true;
  ref.depth = {0.25f, 0.5f, 0.75f};
  interp::Output gpu = ref;
  gpu.discarded[0] = 1;           // pixel 0: only the GPU discards
  gpu.depth[1] = 0.5f + 0.01f;    // pixel 1: depth off by 0.01
  gpu.depth[2] = 0.75f + 0.001f;  // pixel 2: depth off by 0.001 (within 1/255)
  Result<DiffResult> diffed =
      DiffFrames(ref, gpu, {.tolerance_8bit = 0, .depth_tolerance = 1.0f / 255});
  ASSERT_EQ(test::ErrorOf(diffed), "");
  const DiffResult& d = *diffed;
  EXPECT_EQ(d.discard_mismatches, 1u);
  EXPECT_EQ(d.depth_mismatches, 1u);
  EXPECT_EQ(d.mismatched, 2u);
  EXPECT_EQ(d.differing, 0u);
  EXPECT_NEAR(d.max_abs_diff_depth, 0.01, 1e-6);
  ASSERT_TRUE(d.first_mismatch);
  EXPECT_EQ(d.first_mismatch->x, 0);
  EXPECT_TRUE(d.first_mismatch->gpu_discarded);
  EXPECT_FALSE(d.first_mismatch->reference_discarded);
}

TEST(DiffFramesTest, DifferentSizesAreAnError) {
  Result<DiffResult> d = DiffFrames(Frame(2, 2, {}), Frame(2, 1, {}), {});
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("differ in size"), std::string::npos);
}

TEST(DiffFramesTest, AFrameWithoutDiscardMaskKeepsEveryPixel) {
  interp::Output ref = Frame(2, 1, {1, 2, 3, 4});
  interp::Output gpu = ref;
  gpu.discarded.clear();
  EXPECT_EQ(DiffFrames(ref, gpu, {})->mismatched, 0u);
}

TEST(HeatMapTest, ColoursFollowTheDocumentedScale) {
  interp::Output ref = Frame(5, 1, {100, 100, 100, 255});
  interp::Output gpu = ref;
  gpu.rgba8[1][0] = 101;  // off by 1, within tolerance 1 -> dark blue
  gpu.rgba8[2][0] = 102;  // off by 2 -> (255, 255 - 64, 0)
  gpu.rgba8[3][0] = 110;  // off by 10 -> pure red
  gpu.discarded[4] = 1;   // discard only -> magenta
  DiffResult d = *DiffFrames(ref, gpu, {.tolerance_8bit = 1});
  std::vector<uint8_t> h = HeatMap(d);
  ASSERT_EQ(h.size(), 20u);
  EXPECT_EQ(std::vector<uint8_t>(h.begin(), h.begin() + 4), (std::vector<uint8_t>{0, 0, 0, 255}));
  EXPECT_EQ(std::vector<uint8_t>(h.begin() + 4, h.begin() + 8),
            (std::vector<uint8_t>{0, 0, 160, 255}));
  EXPECT_EQ(std::vector<uint8_t>(h.begin() + 8, h.begin() + 12),
            (std::vector<uint8_t>{255, 191, 0, 255}));
  EXPECT_EQ(std::vector<uint8_t>(h.begin() + 12, h.begin() + 16),
            (std::vector<uint8_t>{255, 0, 0, 255}));
  EXPECT_EQ(std::vector<uint8_t>(h.begin() + 16, h.begin() + 20),
            (std::vector<uint8_t>{255, 0, 255, 255}));
}

TEST(UlpDistanceTest, CountsRepresentableFloatsBetween) {
  EXPECT_EQ(UlpDistance(1.0f, 1.0f), 0u);
  EXPECT_EQ(UlpDistance(0.0f, -0.0f), 0u);
  EXPECT_EQ(UlpDistance(1.0f, std::nextafter(1.0f, 2.0f)), 1u);
  EXPECT_EQ(UlpDistance(std::nextafter(1.0f, 0.0f), std::nextafter(1.0f, 2.0f)), 2u);
  // The smallest positive and negative subnormals are 2 steps apart (through +-0).
  EXPECT_EQ(UlpDistance(std::nextafter(0.0f, 1.0f), std::nextafter(0.0f, -1.0f)), 2u);
  EXPECT_EQ(UlpDistance(std::nanf(""), 1.0f), 0xffffffffu);
}

TEST(CompareInputTest, ReportsPixelsOffTheAnalyticGradient) {
  // A 2x1 target with u going from 0 (left edge) to 1: centres at u = 0.25 and 0.75.
  scene::Input in;
  in.gradient = true;
  in.top_left = {0, 0, 0, 1};
  in.top_right = {1, 0, 0, 1};
  in.bottom_left = {0, 0, 0, 1};
  std::vector<tex::Float4> captured = {{0.25f, 0, 0, 1}, {0.75f, 0, 0, 1}};
  InputDeviation same = CompareInput("t0", captured, in, 2, 1);
  EXPECT_EQ(same.pixels, 2u);
  EXPECT_EQ(same.differing, 0u);
  EXPECT_EQ(same.max_ulps, 0u);
  captured[1][0] = std::nextafter(0.75f, 1.0f);
  InputDeviation off = CompareInput("t0", captured, in, 2, 1);
  EXPECT_EQ(off.name, "t0");
  EXPECT_EQ(off.differing, 1u);
  EXPECT_EQ(off.max_ulps, 1u);
  EXPECT_FLOAT_EQ(off.max_abs_diff, std::nextafter(0.75f, 1.0f) - 0.75f);
}

}  // namespace
}  // namespace ps1x::compare
