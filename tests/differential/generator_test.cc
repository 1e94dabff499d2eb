// The program and scene generator of `ps1x fuzz`: valid by construction (every program goes
// through the validator), deterministic, covering the language, and its scenes load and run.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "frontend/ir/printer.h"
#include "runtime/fuzz/generator.h"
#include "runtime/scene/scene_loader.h"
#include "tests/support/status.h"

namespace ps1x::fuzz {
namespace {

std::string Mnemonic(const ir::Instruction& in) {
  const std::string t = ir::PrintInstruction(in);
  const size_t start = t[0] == '+' ? 1 : 0;
  return t.substr(start, t.find_first_of(" _", start) - start);
}

TEST(GeneratorTest, EveryProgramValidates) {
  for (uint64_t i = 0; i < 3000; ++i) {
    const Case c = GenerateCase(11, i);
    ASSERT_TRUE(c.program.has_value()) << "case " << i << "\n" << c.shader << c.rejection;
  }
}

TEST(GeneratorTest, DeterministicForASeed) {
  for (uint64_t i = 0; i < 50; ++i) {
    const Case a = GenerateCase(5, i), b = GenerateCase(5, i);
    EXPECT_EQ(a.shader, b.shader);
    EXPECT_EQ(a.scene.dump(), b.scene.dump());
  }
  EXPECT_NE(GenerateCase(5, 0).shader + GenerateCase(5, 1).shader,
            GenerateCase(6, 0).shader + GenerateCase(6, 1).shader);
}

TEST(GeneratorTest, CoversTheLanguage) {
  std::map<int, std::set<std::string>> ops;
  std::set<int> mods, shifts, masks, swizzles;
  bool pair = false, phase = false, sat = false, nan = false, inf = false, denormal = false;
  std::set<std::string> types, formats;
  for (uint64_t i = 0; i < 4000; ++i) {
    const Case c = GenerateCase(3, i);
    ASSERT_TRUE(c.program);
    phase |= c.program->phase_index >= 0;
    for (const ir::Instruction& in : c.program->instructions) {
      ops[c.version].insert(Mnemonic(in));
      pair |= in.coissue;
      sat |= in.saturate;
      shifts.insert(in.shift);
      if (in.has_dst) masks.insert(in.dst.mask);
      for (int s = 0; s < in.num_src; ++s) {
        mods.insert(int(in.src[s].mod));
        swizzles.insert(in.src[s].swizzle);
      }
    }
    if (c.scene.contains("constants"))
      for (const auto& [name, v] : c.scene["constants"].items())
        for (const auto& x : v) {
          nan |= x == "nan";
          inf |= x == "inf" || x == "-inf";
          denormal |=
              x.is_number() && x.get<double>() != 0 && std::fabs(x.get<double>()) < 1.17549435e-38;
        }
    if (c.scene.contains("textures"))
      for (const auto& [stage, t] : c.scene["textures"].items()) {
        if (t.contains("type")) types.insert(t["type"].get<std::string>());
        if (t.contains("format")) formats.insert(t["format"].get<std::string>());
      }
  }
  const std::set<std::string> common = {"mov", "add", "sub", "mul", "mad",
                                        "lrp", "dp3", "cnd", "nop"};
  const std::set<std::string> legacy_tex = {
      "tex",        "texcoord",    "texkill",     "texbem",     "texbeml",
      "texreg2ar",  "texreg2gb",   "texm3x2pad",  "texm3x2tex", "texm3x3pad",
      "texm3x3tex", "texm3x3spec", "texm3x3vspec"};
  for (int v = 10; v <= 14; ++v) {
    std::set<std::string> want = common;
    if (v < 14) want.insert(legacy_tex.begin(), legacy_tex.end());
    if (v >= 12) want.insert({"dp4", "cmp"});
    if (v == 12 || v == 13) want.insert({"texreg2rgb", "texdp3", "texdp3tex", "texm3x3"});
    if (v == 13) want.insert("texm3x2depth");
    if (v == 14) want.insert({"texld", "texcrd", "texkill", "texdepth", "bem"});
    for (const std::string& op : want) EXPECT_TRUE(ops[v].count(op)) << "ps." << v << " " << op;
  }
  for (int m = 0; m <= 10; ++m) EXPECT_TRUE(mods.count(m)) << "source modifier " << m;
  for (int s = -3; s <= 3; ++s) EXPECT_TRUE(shifts.count(s)) << "shift " << s;
  for (int m = 1; m <= 15; ++m) EXPECT_TRUE(masks.count(m)) << "mask " << m;
  for (int s : {0xE4, 0x00, 0x55, 0xAA, 0xFF, 0xA4, 0xF4})
    EXPECT_TRUE(swizzles.count(s)) << "selector " << s;
  EXPECT_TRUE(pair && phase && sat);
  EXPECT_TRUE(nan && inf && denormal);
  EXPECT_EQ(types, (std::set<std::string>{"1d", "2d", "3d", "cube"}));
  EXPECT_EQ(formats.size(), 8u);  // rgba8, the five bump formats, r16, l16
}

TEST(GeneratorTest, ScenesLoadAndRenderInEveryProfile) {
  for (uint64_t i = 0; i < 200; ++i) {
    const Case c = GenerateCase(9, i);
    ASSERT_TRUE(c.program);
    scene::LoadResult r = scene::LoadSceneText("gen.json", c.scene.dump());
    ASSERT_TRUE(r.scene) << c.scene.dump(2) << "\n" << r.messages;
    EXPECT_EQ(r.warnings, 0u) << r.messages;
    for (const char* profile : {"fixed8", "fixed12", "clamp", "float"}) {
      auto m = ResolveNumericModel(profile, c.version);
      ASSERT_TRUE(m) << m.error().message;
      interp::Output out;
      EXPECT_EQ(test::ErrorOf(scene::RenderReference(*r.scene, *m, &out)), "") << c.shader;
    }
  }
}

}  // namespace
}  // namespace ps1x::fuzz
