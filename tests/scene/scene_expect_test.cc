#include <gtest/gtest.h>

#include <string>

#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::scene {
namespace {

// A 2 x 1 frame: pixel 0 = (100, 150, 200, 255), pixel 1 discarded, with depth 0.5 / 0.25.
interp::Output Frame() {
  interp::Output out;
  out.width = 2;
  out.height = 1;
  out.rgba8 = {{100, 150, 200, 255}, {0, 0, 0, 0}};
  out.color = {{100 / 255.0f, 150 / 255.0f, 200 / 255.0f, 1}, {0, 0, 0, 0}};
  out.discarded = {0, 1};
  out.depth_written = true;
  out.depth = {0.5f, 0.25f};
  return out;
}

Scene SceneWith(std::vector<Expect> expect) {
  Scene s;
  s.width = 2;
  s.height = 1;
  s.expect = std::move(expect);
  return s;
}

TEST(ExpectTest, ToleranceAndNullChannels) {
  Expect within;
  within.pixel = {0, 0};
  within.has_rgba8 = true;
  within.rgba8 = {101, std::nullopt, 199, 255};
  within.tolerance = 1;
  Expect outside = within;
  outside.rgba8 = {102, 0, std::nullopt, std::nullopt};  // 102 is 2 away, G is 150 away
  Scene s = SceneWith({within, outside});
  auto r = CheckExpectations(s, Frame(), "fixed8");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_FALSE(r[1].passed);
  ASSERT_EQ(r[1].failures.size(), 1u);
  EXPECT_EQ(r[1].failures[0],
            "pixel [0, 0]: expected rgba8 [102, 0, null, null], got [100, 150, 200, 255] "
            "(tolerance 1)");
}

TEST(ExpectTest, DepthAndDiscard) {
  Expect depth;
  depth.pixel = {0, 0};
  depth.depth = 0.5f;
  Expect wrong_depth = depth;
  wrong_depth.depth = 0.4f;
  wrong_depth.depth_tolerance = 0.05f;
  Expect killed;
  killed.pixel = {1, 0};
  killed.discarded = true;
  Expect kept;
  kept.pixel = {1, 0};
  kept.discarded = false;
  Scene s = SceneWith({depth, wrong_depth, killed, kept});
  auto r = CheckExpectations(s, Frame(), "float");
  EXPECT_TRUE(r[0].passed);
  EXPECT_FALSE(r[1].passed);
  EXPECT_TRUE(r[2].passed);
  EXPECT_FALSE(r[3].passed);
  EXPECT_EQ(r[3].failures.at(0), "pixel [1, 0]: expected the pixel to be kept, it was discarded");
  EXPECT_EQ(*r[0].depth, 0.5f);
}

TEST(ExpectTest, PrecisionRestrictedEntries) {
  Expect only_float;
  only_float.pixel = {0, 0};
  only_float.has_rgba8 = true;
  only_float.rgba8 = {0, 0, 0, 0};  // wrong, but only checked in float
  only_float.precisions = {"float"};
  Scene s = SceneWith({only_float});
  auto fixed = CheckExpectations(s, Frame(), "fixed8");
  EXPECT_FALSE(fixed[0].applies);
  EXPECT_TRUE(fixed[0].passed);
  auto flt = CheckExpectations(s, Frame(), "float");
  EXPECT_TRUE(flt[0].applies);
  EXPECT_FALSE(flt[0].passed);
}

TEST(ExpectTest, ScenePrecisionsDefault) {
  Scene s;
  EXPECT_EQ(ScenePrecisions(s), std::vector<std::string>{"default"});
  s.precisions = {"fixed8", "float"};
  EXPECT_EQ(ScenePrecisions(s), (std::vector<std::string>{"fixed8", "float"}));
}

TEST(ExpectTest, EndToEndRenderAndCheck) {
  // v0 = (0.25, 0.5, 0.75, 1); r0 = v0 * c0 with c0 = (1, 0.5, 1, 1) (def).
  // float: (0.25, 0.25, 0.75, 1) * 255 = (63.75, 63.75, 191.25, 255) -> (64, 64, 191, 255).
  LoadResult r = LoadSceneText("scene.json", R"({
    "shader_source": "ps.1.1\ndef c0, 1, 0.5, 1, 1\nmul r0, v0, c0\n", "size": [2, 2],
    "inputs": {"v0": [0.25, 0.5, 0.75, 1]},
    "expect": [{"pixel": [1, 1], "rgba8": [64, 64, 191, 255]}]})");
  ASSERT_TRUE(r.scene) << r.messages;
  auto model = ResolveNumericModel("float", 11);
  interp::Output out;
  ASSERT_EQ(test::ErrorOf(RenderReference(*r.scene, *model, &out)), "");
  auto probes = CheckExpectations(r.scene->scene, out, "float");
  ASSERT_EQ(probes.size(), 1u);
  EXPECT_TRUE(probes[0].passed) << (probes[0].failures.empty() ? "" : probes[0].failures[0]);
}

}  // namespace
}  // namespace ps1x::scene
