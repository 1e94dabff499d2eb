// "alpha_test" and "fog" of a scene file: what they parse to and the errors at the value.
#include <gtest/gtest.h>

#include <string>

#include "runtime/scene/scene.h"

namespace ps1x::scene {
namespace {

struct Parsed {
  std::optional<Scene> scene;
  std::string text;  // formatted diagnostics
};

Parsed Parse(const std::string& json) {
  Parsed p;
  Diagnostics diags;
  SourceFile file("dir/scene.json", json);
  p.scene = ParseScene(file, diags);
  p.text = diags.Format(file);
  return p;
}

std::string Scene(const std::string& extra) {
  return "{\n  \"shader_source\": \"ps.1.1\\nmov r0, v0\\n\",\n  \"size\": [4, 1],\n" + extra +
         "\n}";
}

TEST(ScenePostTest, ParsesTheModesAndTheValues) {
  Parsed p = Parse(Scene(R"(  "alpha_test": {"func": "notequal", "ref": 7},
  "fog": {"mode": "exp2", "density": 0.25, "color": [1, 2, 3], "input": [0.5]})"));
  ASSERT_TRUE(p.scene) << p.text;
  EXPECT_EQ(p.scene->post.alpha, backend::AlphaFunc::kNotEqual);
  EXPECT_EQ(p.scene->post_values.alpha_ref, 7);
  EXPECT_EQ(p.scene->post.fog, backend::FogMode::kExp2);
  EXPECT_EQ(p.scene->post_values.fog_density, 0.25f);
  EXPECT_EQ(p.scene->post_values.fog_color, (std::array<uint8_t, 3>{1, 2, 3}));
  ASSERT_TRUE(p.scene->fog_input);
  EXPECT_EQ(p.scene->fog_input->top_left[0], 0.5f);
  EXPECT_FALSE(p.scene->fog_input->gradient);
  // Without the keys both are off.
  Parsed off = Parse(Scene(R"(  "comment": "")"));
  ASSERT_TRUE(off.scene) << off.text;
  EXPECT_EQ(off.scene->post, backend::PostShader{});
  EXPECT_FALSE(off.scene->fog_input);
}

TEST(ScenePostTest, BadValuesAreErrorsAtTheValue) {
  struct Case {
    const char* extra;
    const char* expected;  // the start of the diagnostic
  };
  const Case cases[] = {
      {R"(  "alpha_test": {"func": "bigger", "ref": 1})",
       "dir/scene.json:4:26: error: alpha_test.func: expected one of never, less, equal, "
       "lessequal, greater, notequal, greaterequal, always, got 'bigger' [E4004]"},
      {R"(  "alpha_test": {"func": "less", "ref": 256})",
       "dir/scene.json:4:41: error: alpha_test.ref: expected an integer from 0 to 255, got 256"},
      {R"(  "alpha_test": {"func": "less"})",
       "dir/scene.json:4:17: error: alpha_test: missing key 'ref' (D3DRS_ALPHAREF, 0 to 255) of "
       "the 'less' test [E4002]"},
      {R"(  "fog": {"mode": "fast", "input": [0]})",
       "dir/scene.json:4:19: error: fog.mode: expected one of exp, exp2, linear, factor, got "
       "'fast' [E4004]"},
      {R"(  "fog": {"mode": "linear", "start": 1, "end": 1, "input": [0]})",
       "dir/scene.json:4:48: error: fog.end: linear fog needs an end that differs from the "
       "start [E4004]"},
      {R"(  "fog": {"mode": "exp", "input": [0]})",
       "dir/scene.json:4:10: error: fog: missing key 'density' (D3DRS_FOGDENSITY) [E4002]"},
      {R"(  "fog": {"mode": "factor", "color": [0, 300, 0], "input": [0]})",
       "dir/scene.json:4:42: error: fog.color.1: expected an integer from 0 to 255, got 300"},
      {R"(  "fog": {"mode": "factor"})",
       "dir/scene.json:4:10: error: fog: missing key 'input' (the fog input d: [d] or a gradient "
       "of its x component) [E4002]"},
  };
  for (const Case& c : cases) {
    Parsed p = Parse(Scene(c.extra));
    EXPECT_FALSE(p.scene) << c.extra;
    EXPECT_EQ(p.text.rfind(c.expected, 0), 0u) << c.extra << "\n" << p.text;
  }
}

}  // namespace
}  // namespace ps1x::scene
