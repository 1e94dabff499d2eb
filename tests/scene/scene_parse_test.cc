#include <gtest/gtest.h>

#include <string>

#include "runtime/scene/json_locator.h"
#include "runtime/scene/scene.h"

namespace ps1x::scene {
namespace {

struct Parsed {
  std::optional<Scene> scene;
  Diagnostics diags;
  std::string text;  // formatted diagnostics
};

Parsed Parse(const std::string& json) {
  Parsed p;
  SourceFile file("dir/scene.json", json);
  p.scene = ParseScene(file, p.diags);
  p.text = p.diags.Format(file);
  return p;
}

constexpr const char* kMinimal = R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [4, 2]})";

TEST(SceneParseTest, AcceptsMinimalScene) {
  Parsed p = Parse(kMinimal);
  ASSERT_TRUE(p.scene) << p.text;
  EXPECT_EQ(p.scene->width, 4);
  EXPECT_EQ(p.scene->height, 2);
  EXPECT_TRUE(p.scene->has_shader_source);
  EXPECT_EQ(p.scene->shader_source, "ps.1.1\nmov r0, v0\n");
  EXPECT_TRUE(p.scene->precisions.empty());
  EXPECT_EQ(p.scene->clear, (Vec4{0, 0, 0, 0}));
  EXPECT_EQ(p.diags.list().size(), 0u);
}

TEST(SceneParseTest, ResolvesShaderPathAgainstSceneFolder) {
  Parsed p = Parse(R"({"shader": "shaders/a.psh", "size": [1, 1]})");
  ASSERT_TRUE(p.scene) << p.text;
  EXPECT_EQ(p.scene->shader_path, "dir/shaders/a.psh");
  EXPECT_FALSE(p.scene->has_shader_source);
}

TEST(SceneParseTest, RejectsBothOrNeitherShaderKey) {
  Parsed both = Parse(R"({"shader": "a.psh", "shader_source": "ps.1.1", "size": [1, 1]})");
  EXPECT_FALSE(both.scene);
  EXPECT_NE(both.text.find("not both"), std::string::npos) << both.text;
  Parsed neither = Parse(R"({"size": [1, 1]})");
  EXPECT_FALSE(neither.scene);
  EXPECT_NE(neither.text.find("missing key 'shader'"), std::string::npos) << neither.text;
  EXPECT_NE(neither.text.find("[E4006]"), std::string::npos) << neither.text;
}

TEST(SceneParseTest, MissingSizeNamesTheKey) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1"})");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("missing key 'size'"), std::string::npos) << p.text;
  EXPECT_NE(p.text.find("[E4002]"), std::string::npos) << p.text;
}

TEST(SceneParseTest, WrongTypeNamesPathAndLocation) {
  // "size" is on line 3; the value starts at column 11.
  Parsed p = Parse("{\n  \"shader_source\": \"ps.1.1\",\n  \"size\": \"4x4\"\n}");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("dir/scene.json:3:11: error: size: expected [width, height], got a "
                        "string [E4003]"),
            std::string::npos)
      << p.text;
}

TEST(SceneParseTest, UnknownFormatListsTheFormats) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"1": {"type": "2d", "size": [1, 1], "format": "rgb8", "texels": [[0, 0, 0]]}}})");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("textures.1.format: expected one of rgba8, v8u8, q8w8v8u8, x8l8v8u8, "
                        "l6v5u5, v16u16"),
            std::string::npos)
      << p.text;
  EXPECT_NE(p.text.find("got 'rgb8'"), std::string::npos) << p.text;
  // Line 2, at the opening quote of "rgb8".
  EXPECT_NE(p.text.find("scene.json:2:"), std::string::npos) << p.text;
}

TEST(SceneParseTest, JsonSyntaxErrorHasLineAndColumn) {
  Parsed p = Parse("{\n  \"size\": [1, 2,]\n}");
  EXPECT_FALSE(p.scene);
  // The offending ']' is line 2, column 17.
  EXPECT_NE(p.text.find("dir/scene.json:2:17: error: the scene is not valid JSON"),
            std::string::npos)
      << p.text;
  EXPECT_NE(p.text.find("[E4001]"), std::string::npos);
}

// nlohmann_json reports a number beyond double (406 out_of_range) without a position; the
// error still points at the number: line 2, column 12 is the '1' of 1e400.
TEST(SceneParseTest, NumberBeyondDoubleIsAnErrorAtTheNumber) {
  Parsed p = Parse("{\n  \"size\": [1e400, 2]\n}");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("dir/scene.json:2:12: error: the scene is not valid JSON: number "
                        "overflow parsing '1e400'"),
            std::string::npos)
      << p.text;
  EXPECT_NE(p.text.find("[E4001]"), std::string::npos);
}

// Nesting beyond 32 levels is refused before the DOM is built, at the first bracket too deep:
// in {"a": [[[..., the '{' is level 1, so the 32nd '[' (offset 6 + 31 = 37) is level 33,
// column 38.
TEST(SceneParseTest, DeepNestingIsRefusedAtTheFirstBracketTooDeep) {
  Parsed p = Parse("{\"a\": " + std::string(33, '[') + std::string(33, ']') + "}");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("dir/scene.json:1:38: error: the scene nests arrays and objects more "
                        "than 32 deep"),
            std::string::npos)
      << p.text;
  // A million levels: refused as quickly (linear scan), not parsed.
  Parsed deep = Parse(std::string(1000000, '[') + std::string(1000000, ']'));
  EXPECT_FALSE(deep.scene);
  EXPECT_NE(deep.text.find("dir/scene.json:1:33: error: the scene nests"), std::string::npos);
  // Brackets inside strings do not count.
  Parsed quoted = Parse(R"({"shader_source": "ps.1.1 [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[", )"
                        R"("size": [1, 1]})");
  EXPECT_EQ(quoted.text.find("nests"), std::string::npos) << quoted.text;
}

TEST(SceneParseTest, UnknownKeyIsAWarning) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1], "colour": 1})");
  ASSERT_TRUE(p.scene) << p.text;
  ASSERT_EQ(p.diags.warning_count(), 1u);
  EXPECT_NE(p.text.find("warning: colour: unknown key 'colour' is ignored"), std::string::npos)
      << p.text;
}

TEST(SceneParseTest, InputDefaultsFollowD3D) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "inputs": {"t0": [0.5, 0.25], "t1": [0.5], "v0": [0.1, 0.2, 0.3]}})");
  ASSERT_TRUE(p.scene) << p.text;
  // Missing components expand as D3D vertex elements: (x, 0, 0, 1).
  EXPECT_EQ(p.scene->texcoords.at(0).top_left, (Vec4{0.5f, 0.25f, 0.0f, 1.0f}));
  EXPECT_EQ(p.scene->texcoords.at(1).top_left, (Vec4{0.5f, 0.0f, 0.0f, 1.0f}));
  EXPECT_EQ(p.scene->colors.at(0).top_left, (Vec4{0.1f, 0.2f, 0.3f, 1.0f}));
  EXPECT_FALSE(p.scene->texcoords.at(0).gradient);
}

TEST(SceneParseTest, RejectsBadRegisterNames) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "inputs": {"t6": [0]}, "constants": {"c8": [0, 0, 0, 0], "r0": [0, 0, 0, 0]}})");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("inputs.t6: expected an input register name"), std::string::npos) << p.text;
  EXPECT_NE(p.text.find("constants.c8: expected a constant register name c0 to c7"),
            std::string::npos);
  EXPECT_NE(p.text.find("constants.r0: expected a constant register name"), std::string::npos);
}

TEST(SceneParseTest, GradientNeedsThreeCorners) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "inputs": {"t0": {"top_left": [0, 0], "top_right": [1, 0]}}})");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("inputs.t0: missing key 'bottom_left' of the gradient"), std::string::npos)
      << p.text;
}

TEST(SceneParseTest, TexelCountAndCodeRanges) {
  Parsed count = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"0": {"type": "2d", "size": [2, 2], "format": "v8u8", "texels": [[0, 0]]}}})");
  EXPECT_FALSE(count.scene);
  EXPECT_NE(count.text.find("textures.0.texels: expected 4 texels for size 2x2, got 1"),
            std::string::npos)
      << count.text;

  Parsed range = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"0": {"type": "1d", "size": 1, "format": "v8u8", "texels": [[-129, 0]]}}})");
  EXPECT_FALSE(range.scene);
  EXPECT_NE(range.text.find("textures.0.texels.0.0: expected an integer from -128 to 127, got "
                            "-129"),
            std::string::npos)
      << range.text;

  Parsed cube = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"0": {"type": "cube", "size": 1, "format": "rgba8",
                       "texels": [[0, 0, 0, 0]]}}})");
  EXPECT_FALSE(cube.scene);
  EXPECT_NE(cube.text.find("expected 6 texels for size 1x1 times 6 faces"), std::string::npos)
      << cube.text;
}

TEST(SceneParseTest, ParsesTextureState) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"2": {"type": "3d", "size": [1, 2, 3], "format": "l6v5u5",
                       "texels": [[-16, 15, 63], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0],
                                  [1, 2, 3]],
                       "filter": "linear", "address": ["clamp", "mirror"],
                       "bumpenv": [1, 0.5, -0.5, 2], "lscale": 0.5, "loffset": 0.25,
                       "projected": 3}}})");
  ASSERT_TRUE(p.scene) << p.text;
  const Texture& t = p.scene->textures.at(2);
  EXPECT_EQ(t.type, TextureType::k3d);
  EXPECT_EQ(t.size, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(t.format, TexelFormat::kL6v5u5);
  ASSERT_EQ(t.codes.size(), 18u);  // 6 texels of 3 components
  EXPECT_EQ(t.codes[0], -16);
  EXPECT_EQ(t.codes[17], 3);
  EXPECT_EQ(t.filter, Filter::kLinear);
  // A shorter address list repeats its last mode.
  EXPECT_EQ(t.address[0], AddressMode::kClamp);
  EXPECT_EQ(t.address[1], AddressMode::kMirror);
  EXPECT_EQ(t.address[2], AddressMode::kMirror);
  EXPECT_EQ(*t.bumpenv, (Vec4{1, 0.5f, -0.5f, 2}));
  EXPECT_EQ(*t.lscale, 0.5f);
  EXPECT_EQ(*t.loffset, 0.25f);
  EXPECT_EQ(t.projected, 3);
}

TEST(SceneParseTest, RejectsTwoTextureSources) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"0": {"type": "2d", "solid": [1, 1, 1, 1], "image": "a.png"}}})");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("one of image, texels, solid or generate"), std::string::npos) << p.text;
}

TEST(SceneParseTest, ParsesExpectations) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [4, 4],
    "precisions": ["fixed8", "float"], "precision": "fixed8",
    "expect": [{"pixel": [3, 1], "rgba8": [1, null, 3, null], "tolerance": 2,
                "precision": ["float"], "comment": "why"},
               {"pixel": [0, 0], "depth": 0.5, "depth_tolerance": 0.001},
               {"pixel": [0, 0], "discarded": true}]})");
  ASSERT_TRUE(p.scene) << p.text;
  // "precision" and "precisions" merge without duplicates.
  EXPECT_EQ(p.scene->precisions, (std::vector<std::string>{"fixed8", "float"}));
  ASSERT_EQ(p.scene->expect.size(), 3u);
  const Expect& e = p.scene->expect[0];
  EXPECT_EQ(e.pixel, (std::array<int, 2>{3, 1}));
  EXPECT_EQ(e.rgba8[0], 1);
  EXPECT_FALSE(e.rgba8[1]);
  EXPECT_EQ(e.rgba8[2], 3);
  EXPECT_EQ(e.tolerance, 2);
  EXPECT_TRUE(e.AppliesTo("float"));
  EXPECT_FALSE(e.AppliesTo("fixed8"));
  EXPECT_EQ(e.comment, "why");
  EXPECT_EQ(*p.scene->expect[1].depth, 0.5f);
  EXPECT_EQ(p.scene->expect[1].depth_tolerance, 0.001f);
  EXPECT_TRUE(p.scene->expect[1].AppliesTo("fixed8"));
  EXPECT_TRUE(*p.scene->expect[2].discarded);
}

TEST(SceneParseTest, ExpectationNeedsSomethingToCheck) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [4, 4],
    "expect": [{"pixel": [0, 0]}, {"pixel": [4, 0], "rgba8": [0, 0, 0, 0]},
               {"pixel": [0, 0], "rgba8": [256, 0, 0, 0]}]})");
  EXPECT_FALSE(p.scene);
  EXPECT_NE(p.text.find("expect.0: an expectation needs at least one of rgba8, depth"),
            std::string::npos)
      << p.text;
  EXPECT_NE(p.text.find("expect.1.pixel.0: expected an integer from 0 to 3, got 4"),
            std::string::npos);
  EXPECT_NE(p.text.find("expect.2.rgba8.0: expected an integer from 0 to 255, got 256"),
            std::string::npos);
}

TEST(SceneParseTest, GeneratorKeys) {
  Parsed p = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"0": {"type": "cube", "generate": "normalize", "size": 8},
                 "1": {"type": "1d", "generate": "pow", "exponent": 16, "size": 64, "bits": 16},
                 "2": {"type": "2d", "generate": "checker", "size": [4, 4], "cell": [2, 1],
                       "colors": [[1, 2, 3, 4], [5, 6, 7, 8]]}}})");
  ASSERT_TRUE(p.scene) << p.text;
  const Texture& n = p.scene->textures.at(0);
  EXPECT_EQ(n.generator, Generator::kNormalize);
  EXPECT_EQ(n.size[0], 8);
  const Texture& w = p.scene->textures.at(1);
  EXPECT_EQ(w.generator, Generator::kPow);
  EXPECT_EQ(w.exponent, 16.0);
  EXPECT_EQ(w.bits, 16);
  EXPECT_EQ(w.size[0], 64);
  EXPECT_EQ(w.format, TexelFormat::kL16);
  const Texture& c = p.scene->textures.at(2);
  EXPECT_EQ(c.cell, (std::array<int, 2>{2, 1}));
  EXPECT_EQ(c.colors[1][3], 8);

  Parsed bad = Parse(R"({"shader_source": "ps.1.1", "size": [1, 1],
    "textures": {"0": {"type": "2d", "generate": "normalize", "size": 8}}})");
  EXPECT_FALSE(bad.scene);
  EXPECT_NE(bad.text.find("generate 'normalize' makes a cube texture"), std::string::npos)
      << bad.text;
}

TEST(JsonLocatorTest, FindsNestedValues) {
  std::string text = "{\"a\": [1, {\"b\": \"x\"}, [2, 3]], \"c\": true}";
  JsonLocator loc(text);
  EXPECT_EQ(loc.Find(""), 0u);
  EXPECT_EQ(loc.Find("a"), text.find('['));
  EXPECT_EQ(loc.Find("a.0"), text.find('1'));
  EXPECT_EQ(loc.Find("a.1"), text.find("{\"b\""));
  EXPECT_EQ(loc.Find("a.1.b"), text.find("\"x\""));
  EXPECT_EQ(loc.Find("a.2.1"), text.find('3'));
  EXPECT_EQ(loc.Find("c"), text.find("true"));
  // An absent key falls back to its closest existing parent.
  EXPECT_EQ(loc.Find("a.1.zz"), text.find("{\"b\""));
}

TEST(InputTest, GradientAtPixelCentres) {
  // TL = 1, TR = 3, BL = 5 on a 4 x 2 target. u = (x + 0.5) / 4, v = (y + 0.5) / 2:
  //   (0, 0): 1 + 0.125 * 2 + 0.25 * 4 = 2.25
  //   (3, 0): 1 + 0.875 * 2 + 0.25 * 4 = 3.75
  //   (1, 1): 1 + 0.375 * 2 + 0.75 * 4 = 4.75
  // Every step is exact in float32 (dyadic values).
  Input in;
  in.gradient = true;
  in.top_left = {1, 0, 0, 1};
  in.top_right = {3, 1, 0, 1};
  in.bottom_left = {5, 0, 1, 1};
  EXPECT_EQ(in.At(0, 0, 4, 2)[0], 2.25f);
  EXPECT_EQ(in.At(3, 0, 4, 2)[0], 3.75f);
  EXPECT_EQ(in.At(1, 1, 4, 2)[0], 4.75f);
  // y component: 0 + u * 1 + v * 0 = u; z = v; w stays 1.
  EXPECT_EQ(in.At(3, 1, 4, 2), (Vec4{1 + 0.875f * 2 + 0.75f * 4, 0.875f, 0.75f, 1.0f}));
}

TEST(InputTest, GradientUsesFloat32InTheDocumentedOrder) {
  // TL = 0.1f, TR = 0.7f, BL = 0.1f on a 3 x 1 target at x = 1: u = 1.5f / 3.0f = 0.5f, and
  // the value is 0.1f + 0.5f * (0.7f - 0.1f) with each operation rounded to float32.
  Input in;
  in.gradient = true;
  in.top_left = {0.1f, 0, 0, 0};
  in.top_right = {0.7f, 0, 0, 0};
  in.bottom_left = {0.1f, 0, 0, 0};
  volatile float d = 0.7f - 0.1f;
  volatile float a = 0.5f * d;
  volatile float s = 0.1f + a;
  volatile float b = 0.5f * 0.0f;
  float expected = s + b;
  EXPECT_EQ(in.At(1, 0, 3, 1)[0], expected);
}

}  // namespace
}  // namespace ps1x::scene
