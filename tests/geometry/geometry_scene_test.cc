#include <gtest/gtest.h>

#include <string>

#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::scene {
namespace {

NumericModel Fixed8() {
  return *ResolveNumericModel("fixed8", 11);
}

std::string Scene(const std::string& geometry, const std::string& extra = "") {
  return R"({"shader_source": "ps.1.1\ntexcoord t0\nmov r0, t0\n", "size": [16, 16],
             "precision": "fixed8", "geometry": )" +
         geometry + extra + "}";
}

TEST(GeometrySceneTest, LoadsAndCoversTheDisc) {
  LoadResult r = LoadSceneText("s.json", Scene(R"({"type": "sphere", "outputs": {"t0": "uv"}})"));
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_EQ(r.warnings, 0u) << r.messages;
  const LoadedScene& ls = *r.scene;
  ASSERT_TRUE(ls.mesh);
  ASSERT_EQ(ls.covered.size(), 256u);
  // Disc radius 8 * 0.8536 = 6.8 px around (8, 8): centre covered, corner not.
  EXPECT_TRUE(ls.covered[8 * 16 + 8]);
  EXPECT_FALSE(ls.covered[0]);
  interp::Output out;
  ASSERT_EQ(test::ErrorOf(RenderReference(ls, Fixed8(), &out)), "");
  // Uncovered: the clear colour (0, 0, 0, 0). Pixel (8, 8)'s centre is 0.5 px right of and
  // below the image centre: ray slopes 0.5 / 8 * tan(22.5 deg) = 0.0259, meeting the sphere
  // about 2 units from the eye at P = (0.0518, -0.0518, 1.0): u = 0.5 + 0.0518 / (2 pi) =
  // 0.5082 (129.6), v = 0.5 + 0.0518 / pi = 0.5165 (131.7).
  EXPECT_EQ(out.rgba8[0], (std::array<uint8_t, 4>{0, 0, 0, 0}));
  EXPECT_NEAR(out.rgba8[8 * 16 + 8][0], 130, 2);
  EXPECT_NEAR(out.rgba8[8 * 16 + 8][1], 132, 2);
}

TEST(GeometrySceneTest, ProbeOnAnUncoveredPixelFails) {
  LoadResult r =
      LoadSceneText("s.json", Scene(R"({"type": "sphere", "outputs": {"t0": "uv"}})",
                                    R"(, "expect": [{"pixel": [0, 0], "rgba8": [0, 0, 0, 0]},
                                     {"pixel": [1, 0], "covered": false},
                                     {"pixel": [8, 8], "covered": false}])"));
  ASSERT_TRUE(r.scene) << r.messages;
  interp::Output out;
  ASSERT_EQ(test::ErrorOf(RenderReference(*r.scene, Fixed8(), &out)), "");
  auto probes = CheckExpectations(r.scene->scene, out, "fixed8", &r.scene->covered);
  ASSERT_EQ(probes.size(), 3u);
  EXPECT_FALSE(probes[0].passed);  // colour right, but the pixel is not covered
  EXPECT_FALSE(probes[0].covered);
  EXPECT_TRUE(probes[1].passed);
  EXPECT_FALSE(probes[2].passed);  // the centre is covered
}

TEST(GeometrySceneTest, Errors) {
  struct Case {
    std::string text;
    std::string message;
  } cases[] = {
      {Scene(R"({"type": "cube", "outputs": {}})"), "expected one of sphere, plane"},
      {Scene(R"({"type": "sphere", "outputs": {"t0": "tangent"}})"), "unknown output 'tangent'"},
      {Scene(R"({"type": "sphere", "outputs": {"t9": "uv"}})"), "input register name"},
      {Scene(R"({"type": "sphere"})"), "missing key 'outputs'"},
      {Scene(R"({"type": "sphere", "tessellation": [2, 8], "outputs": {"t0": "uv"}})"),
       "expected an integer from 3"},
      {Scene(R"({"type": "sphere", "outputs": {"t0": "uv"}})", R"(, "inputs": {"t0": [0, 0]})"),
       "also a geometry output"},
      {Scene(R"({"type": "sphere", "camera": {"eye": [0, 0, 0.5]}, "outputs": {"t0": "uv"}})"),
       "depth range"},
      {Scene(R"({"type": "sphere", "camera": {"eye": [0, 0, 0]}, "outputs": {"t0": "uv"}})"),
       "camera"},
      {Scene(R"({"type": "sphere", "outputs": {"v0": "uv"}})"), "reads texture coordinate set t0"},
  };
  for (const Case& c : cases) {
    LoadResult r = LoadSceneText("s.json", c.text);
    EXPECT_FALSE(r.scene) << c.text;
    EXPECT_NE(r.messages.find(c.message), std::string::npos) << r.messages;
  }
}

}  // namespace
}  // namespace ps1x::scene
