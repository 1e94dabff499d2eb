#include <gtest/gtest.h>

#include <string>

#include "runtime/scene/scene_loader.h"

namespace ps1x::scene {
namespace {

LoadResult Load(const std::string& json) {
  return LoadSceneText("scene.json", json);
}

bool Has(const LoadResult& r, const std::string& s) {
  return r.messages.find(s) != std::string::npos;
}

TEST(SceneResourcesTest, MissingColourInputIsAnErrorNamingIt) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [1, 1]})");
  EXPECT_FALSE(r.scene);
  EXPECT_TRUE(Has(r, "error: the shader reads colour input v0 but the scene does not give it"))
      << r.messages;
  EXPECT_TRUE(Has(r, "[E4010]"));
}

TEST(SceneResourcesTest, MissingConstantTexcoordAndStage) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\ntex t1\nmul r0, t1, c3\n", "size": [1, 1]})");
  EXPECT_FALSE(r.scene);
  EXPECT_TRUE(Has(r, "reads constant c3 but the scene does not set it")) << r.messages;
  EXPECT_TRUE(Has(r, "reads texture coordinate set t1 but the scene does not give it"));
  EXPECT_TRUE(Has(r, "samples stage 1 but the scene gives it no texture"));
  EXPECT_EQ(r.errors, 3u);
}

TEST(SceneResourcesTest, UnusedInputsAreWarnings) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [1, 1],
    "inputs": {"v0": [1, 1, 1, 1], "v1": [0, 0, 0, 0], "t2": [0, 0]},
    "constants": {"c1": [0, 0, 0, 0]},
    "textures": {"3": {"type": "2d", "solid": [1, 1, 1, 1]}}})");
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_EQ(r.warnings, 4u) << r.messages;
  EXPECT_TRUE(Has(r, "warning: input v1 is never read by the shader [W4011]")) << r.messages;
  EXPECT_TRUE(Has(r, "texture coordinate set t2 is never read"));
  EXPECT_TRUE(Has(r, "constant c1 is never read"));
  EXPECT_TRUE(Has(r, "the texture of stage 3 is never sampled"));
}

TEST(SceneResourcesTest, DefOverridesSceneConstant) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\ndef c0, 1, 0, 0, 1\nmov r0, c0\n",
    "size": [1, 1], "constants": {"c0": [0, 1, 0, 1]}})");
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_TRUE(Has(r, "constant c0 is ignored: the shader's def overrides it")) << r.messages;
  EXPECT_FALSE(r.scene->use.constants[0]);
  EXPECT_TRUE(r.scene->use.defined[0]);
}

TEST(SceneResourcesTest, BumpStateIsRequiredWhereRead) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\ntex t0\ntexbeml t1, t0\nmov r0, t1\n",
    "size": [1, 1], "inputs": {"t0": [0, 0], "t1": [0, 0]},
    "textures": {"0": {"type": "2d", "solid": [0.5, 0.5, 0.5, 1]},
                 "1": {"type": "2d", "solid": [1, 1, 1, 1], "lscale": 1}}})");
  EXPECT_FALSE(r.scene);
  EXPECT_TRUE(Has(r,
                  "reads the bump-environment matrix of stage 1 but the scene gives no "
                  "\"bumpenv\""))
      << r.messages;
  EXPECT_TRUE(Has(r,
                  "reads the bump luminance of stage 1 but the scene lacks its \"lscale\" or "
                  "\"loffset\""));
}

TEST(SceneResourcesTest, Ps14UseIsFoundFromTheIr) {
  // texld r2 samples stage 2 from TC(0); texcrd reads TC(1); bem reads stage 1's matrix.
  LoadResult r = Load(R"({"shader_source":
    "ps.1.4\ntexld r0, t0\ntexcrd r1.rgb, t1\nbem r1.rg, r0, r0\nphase\ntexld r2, t0\nmov r0, r2\n",
    "size": [1, 1], "inputs": {"t0": [0, 0], "t1": [0, 0]},
    "textures": {"0": {"type": "2d", "solid": [0.5, 0.5, 0.5, 1]},
                 "1": {"bumpenv": [1, 0, 0, 1]},
                 "2": {"type": "2d", "solid": [1, 1, 1, 1]}}})");
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_EQ(r.warnings, 0u) << r.messages;
  const ShaderUse& u = r.scene->use;
  EXPECT_TRUE(u.sampled[0]);
  EXPECT_FALSE(u.sampled[1]);
  EXPECT_TRUE(u.sampled[2]);
  EXPECT_TRUE(u.bumpenv[1]);
  EXPECT_TRUE(u.texcoords[0]);
  EXPECT_TRUE(u.texcoords[1]);
  EXPECT_FALSE(u.texcoords[2]);
}

TEST(SceneResourcesTest, Ps11TexcoordSetsFollowDestinations) {
  // texreg2ar samples stage 1 from register t0: no coordinate set 1 is read.
  LoadResult r = Load(R"({"shader_source": "ps.1.1\ntex t0\ntexreg2ar t1, t0\nmov r0, t1\n",
    "size": [1, 1], "inputs": {"t0": [0, 0]},
    "textures": {"0": {"type": "2d", "solid": [0.5, 0.5, 0.5, 1]},
                 "1": {"type": "2d", "solid": [1, 1, 1, 1]}}})");
  ASSERT_TRUE(r.scene) << r.messages;
  EXPECT_EQ(r.warnings, 0u) << r.messages;
  EXPECT_FALSE(r.scene->use.texcoords[1]);
  EXPECT_TRUE(r.scene->use.sampled[1]);
}

TEST(SceneResourcesTest, ShaderErrorsAreReportedAgainstTheShader) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\nbogus r0, v0\n", "size": [1, 1]})");
  EXPECT_FALSE(r.scene);
  EXPECT_TRUE(Has(r, "scene.json:shader_source:2:")) << r.messages;
}

TEST(SceneResourcesTest, UnknownPrecisionIsAnError) {
  LoadResult r = Load(R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [1, 1],
    "inputs": {"v0": [1, 1, 1, 1]}, "precisions": ["fixed9"]})");
  EXPECT_FALSE(r.scene);
  EXPECT_TRUE(Has(r, "precisions: unknown precision 'fixed9'")) << r.messages;
}

TEST(SceneResourcesTest, ExpectPrecisionResolvesDefault) {
  LoadResult r = Load(R"({"shader_source": "ps.1.4\nmov r0, v0\n", "size": [1, 1],
    "inputs": {"v0": [1, 1, 1, 1]},
    "expect": [{"pixel": [0, 0], "rgba8": [255, 255, 255, 255], "precision": "default"}]})");
  ASSERT_TRUE(r.scene) << r.messages;
  // ps.1.4's default profile is fixed12.
  EXPECT_EQ(r.scene->scene.expect[0].precisions, std::vector<std::string>{"fixed12"});
}

TEST(SceneResourcesTest, MissingShaderFile) {
  LoadResult r = Load(R"({"shader": "no/such/file.psh", "size": [1, 1]})");
  EXPECT_FALSE(r.scene);
  EXPECT_TRUE(Has(r, "shader: cannot read 'no/such/file.psh': No such file or directory [E4020]"))
      << r.messages;
}

}  // namespace
}  // namespace ps1x::scene
