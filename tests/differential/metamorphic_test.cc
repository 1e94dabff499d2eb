// Metamorphic variants keep the reference image in every profile that clamps or quantizes
// (and in float, where each rewrite is exact too), and the reducer shrinks a scripted failure.
#include <gtest/gtest.h>

#include <string>

#include "frontend/ir/printer.h"
#include "runtime/fuzz/generator.h"
#include "runtime/fuzz/metamorphic.h"
#include "runtime/fuzz/reduce.h"
#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::fuzz {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::array<uint8_t, 4>> Render(const Json& scene, const char* profile, int version) {
  scene::LoadResult r = scene::LoadSceneText("variant.json", scene.dump());
  EXPECT_TRUE(r.scene) << r.messages;
  if (!r.scene) return {};
  auto m = ResolveNumericModel(profile, version);
  interp::Output out;
  EXPECT_EQ(test::ErrorOf(scene::RenderReference(*r.scene, *m, &out)), "");
  for (size_t p = 0; p < out.rgba8.size(); ++p)
    if (!out.discarded.empty() && out.discarded[p]) out.rgba8[p] = {1, 2, 3, 4};
  return out.rgba8;
}

TEST(MetamorphicTest, VariantsKeepTheReferenceImage) {
  std::map<std::string, int> kinds;
  for (uint64_t i = 0; i < 300; ++i) {
    const Case c = GenerateCase(21, i);
    ASSERT_TRUE(c.program);
    Rng rng(i);
    for (const Variant& v : MetamorphicVariants(*c.program, rng, 3)) {
      ++kinds[v.kind];
      Json vs = c.scene;
      vs["shader_source"] = v.shader;
      for (const char* profile : {"fixed8", "fixed12", "clamp", "float"})
        EXPECT_EQ(Render(c.scene, profile, c.version), Render(vs, profile, c.version))
            << v.kind << " in " << profile << "\n"
            << c.shader << "---\n"
            << v.shader;
    }
  }
  for (const char* k : {"commute", "via_free", "split", "join", "identity"})
    EXPECT_GT(kinds[k], 0) << k;
}

TEST(MetamorphicTest, SplitKeepsADependentPairTogether) {
  // The second half reads r0.a, which the first half writes: splitting would change it.
  auto p = CompileShader("ps.1.1\nmov r0, c0\nmov r0.a, c1\n+mov r0.rgb, r0.a\n");
  ASSERT_TRUE(p);
  Rng rng(1);
  for (const Variant& v : MetamorphicVariants(*p, rng, 8)) EXPECT_NE(v.kind, "split");
}

TEST(ReduceTest, ShrinksToTheInstructionThatFails) {
  // A scripted failure: the program still "fails" while it has an lrp with _d2 and its scene
  // has c1. The reducer must keep both and drop everything else it can.
  const std::string shader =
      "ps.1.1\n"
      "def c3, 0.25, 0.5, 0.75, 1\n"
      "mov r1, c3\n"
      "add r1.rgb, r1, v0\n"
      "+mul r1.a, v0, c3\n"
      "mad_sat r0, r1, c1, v0\n"
      "lrp_d2 r0.rgb, r1, -c1_bias, r0\n"
      "mov r0.a, 1 - r1\n";
  Json scene;
  scene["shader_source"] = shader;
  scene["size"] = {8, 8};
  scene["constants"]["c1"] = {0.1, 0.2, 0.3, 0.4};
  scene["inputs"]["v0"] = {
      {"top_left", {0, 0, 0, 0}}, {"top_right", {1, 0, 0, 1}}, {"bottom_left", {0, 1, 0, 1}}};
  int calls = 0;
  FailPredicate fails = [&](const std::string& text, const Json& s) {
    ++calls;
    return text.find("lrp_d2") != std::string::npos && s.contains("constants") &&
           s["constants"].contains("c1") && scene::LoadSceneText("r.json", s.dump()).scene;
  };
  ASSERT_TRUE(fails(shader, scene));
  const Reduction r = Reduce(shader, scene, fails, 400);
  EXPECT_LE(r.instructions, 2) << r.shader;
  EXPECT_NE(r.shader.find("lrp_d2"), std::string::npos);
  EXPECT_TRUE(CompileShader(r.shader).ok()) << r.shader;
  EXPECT_EQ(r.scene["shader_source"], r.shader);
  EXPECT_FALSE(r.scene["inputs"].contains("v0") && r.scene["inputs"]["v0"].is_object())
      << "the gradient should have become a constant or gone";
  EXPECT_EQ(r.scene["size"], Json({1, 1}));
  EXPECT_LE(r.tests, 400);
}

}  // namespace
}  // namespace ps1x::fuzz
