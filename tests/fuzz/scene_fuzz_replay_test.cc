// Replays the scene fuzzer's seed corpus (testdata/scenes), deterministic mutations of it and
// hand-picked nasty scenes through the fuzzer's invariant checks.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "tests/fuzz/replay_util.h"
#include "tests/fuzz/scene_fuzz.h"

namespace {

const std::string& SceneName() {
  static const std::string name = std::string(PS1X_SOURCE_DIR) + "/testdata/scenes/fuzz.json";
  return name;
}

std::string Check(const std::string& s) {
  return ps1x::fuzz::CheckSceneInvariants(SceneName(), reinterpret_cast<const uint8_t*>(s.data()),
                                          s.size());
}

std::vector<std::string> Seeds() {
  return ps1x::fuzz::ReadSeeds("testdata/scenes", ".json");
}

TEST(SceneFuzzReplayTest, SeedCorpus) {
  std::vector<std::string> seeds = Seeds();
  ASSERT_GT(seeds.size(), 100u);
  for (const std::string& s : seeds) EXPECT_EQ(Check(s), "") << s.substr(0, 300);
}

TEST(SceneFuzzReplayTest, NastyScenes) {
  const std::string shader = R"("shader_source": "ps.1.1\nmov r0, v0\n")";
  const std::vector<std::string> inputs = {
      "",
      std::string(1, '\0'),
      "{",
      "[]",
      "null",
      "{}",
      std::string(100000, '[') + std::string(100000, ']'),
      std::string(100000, '{'),
      "{" + shader + R"(, "size": [1e400, 1]})",
      "{" + shader + R"(, "size": [-0, 1]})",
      "{" + shader + R"(, "size": [4096, 4096], "inputs": {"v0": [1, 1, 1, 1]}})",
      "{" + shader + R"(, "size": [1, 1], "inputs": {"v0": [1e39, -1e39, 1e-50, NaN]}})",
      "{" + shader + R"(, "size": [1, 1], "inputs": {"v0": [1e308, -1e308, 5e-324, 1]}})",
      "{" + shader + R"(, "size": [1, 1], "size": [2, 2], "inputs": {"v0": [1, 1, 1, 1]}})",
      "{" + shader + R"(, "size": [1, 1], "inputs": {"v0": {"top_left": [1, 1, 1, 1]}}})",
      "{" + shader + R"(, "size": [1, 1], "inputs": {"v9": [1, 1, 1, 1], "t99": [0, 0, 0, 0]}})",
      "{" + shader + R"(, "size": [1, 1], "inputs": {"v0": [1, 1, 1, 1]}, "expect": [{}]})",
      "{" + shader +
          R"(, "size": [1, 1], "inputs": {"v0": [1, 1, 1, 1]}, "expect": [{"pixel": [0, 0], )"
          R"("rgba8": [256, -1, 0, 0], "tolerance": -5}]})",
      "{" + shader + R"(, "size": [1, 1], "precisions": ["range=1e400", "fixed8", 7]})",
      "{" + shader + R"(, "size": [1, 1], "precision": "range=8,step=1/0"})",
      R"({"shader": "/dev/zero", "size": [1, 1]})",
      R"({"shader": "", "size": [1, 1]})",
      R"({"shader": ".", "size": [1, 1]})",
      R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n", "size": [2, 2], "inputs": {"t0": )"
      R"([0, 0, 0, 1]}, "textures": {"0": {"type": "2d", "image": "/dev/zero"}}})",
      R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n", "size": [2, 2], "inputs": {"t0": )"
      R"([0, 0, 0, 1]}, "textures": {"0": {"type": "cube", "generate": "normalize", "size": 0}}})",
      R"({"shader_source": "ps.1.1\ntex t0\nmov r0, t0\n", "size": [2, 2], "inputs": {"t0": )"
      R"([0, 0, 0, 1]}, "textures": {"0": {"type": "1d", "generate": "pow", "exponent": 1e308, )"
      R"("size": 256, "bits": 16}}})",
      R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [8, 8], "geometry": {"type": )"
      R"("sphere", "radius": 0, "outputs": {"v0": "normal"}}})",
      R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [8, 8], "geometry": {"type": )"
      R"("sphere", "camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}, "outputs": {"v0": "normal"}}})",
      R"({"shader_source": "ps.1.1\nmov r0, v0\n", "size": [8, 8], "geometry": {"type": )"
      R"("plane", "size": [1e30, 1e-30], "outputs": {"v0": "uv"}}})",
      "{\"shader_source\": \"ps.1.1\\nmov r0, v0 \xff\xfe\\n\", \"size\": [1, 1]}",
  };
  for (const std::string& s : inputs) EXPECT_EQ(Check(s), "") << s.substr(0, 300);
}

TEST(SceneFuzzReplayTest, MutatedSeeds) {
  // Byte flips, insertions of JSON syntax, deletions and truncations of every seed.
  std::vector<std::string> seeds = Seeds();
  std::mt19937 rng(4242);
  const std::string alphabet = "{}[],:\"-.e0123456789 \\\nabcrtvxyz";
  for (const std::string& seed : seeds) {
    for (int round = 0; round < 8; ++round) {
      const std::string s = ps1x::fuzz::Mutate(seed, rng, alphabet, 3);
      ASSERT_EQ(Check(s), "") << s;
    }
  }
}

}  // namespace
