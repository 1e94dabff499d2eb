// Replays the fuzzer's seed corpus, deterministic mutations of it and hand-picked nasty
// inputs through the fuzzer's invariant checks.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "tests/fuzz/parser_fuzz.h"
#include "tests/fuzz/replay_util.h"

namespace {

std::string Check(const std::string& s) {
  return ps1x::fuzz::CheckParserInvariants(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

std::vector<std::string> Seeds() {
  return ps1x::fuzz::ReadSeeds("testdata/parse", ".psh");
}

TEST(ParserFuzzReplayTest, SeedCorpus) {
  std::vector<std::string> seeds = Seeds();
  ASSERT_FALSE(seeds.empty());
  for (const std::string& s : seeds) EXPECT_EQ(Check(s), "") << s;
}

TEST(ParserFuzzReplayTest, NastyInputs) {
  const std::vector<std::string> inputs = {
      "",
      std::string(1, '\0'),
      std::string("ps.1.1\0\nmov r0, v0\n", 19),
      "ps.1.1",
      "ps.1.4\nphase",
      "\r\r\r\n\n",
      "ps.1.1\r\nmov r0, v0\r\n",
      "ps.1.1\ndef c0, 1e38, -1e38, 3.4028235e38, 1e-38\n",
      "ps.1.1\ndef c0, 1e39, 0, 0, 0\n",
      "ps.1.1\ndef c0, 1e-46, 0, 0, 0\n",
      "ps.1.1\ndef c0, 99999999999999999999999999999999999999999, 0, 0, 0\n",
      "ps.1.1\nmov r0, r4294967296\n",
      "ps.1.1\nmov r0, r18446744073709551617\n",
      "ps.1.1\n" + std::string(100000, 'x') + "\n",
      "ps.1.1\nmov r0, " + std::string(100000, '-') + "r1\n",
      "ps.1.1\n" + std::string(100000, ',') + "\n",
      "ps.1.1\nmov r0, r1" + std::string(100000, '.') + "\n",
      std::string(100000, '\n'),
      "/*",
      "ps.1.1 /* \n */ mov r0, v0",
      "ps.1.4\n+phase\n+def c0,1,1,1,1\n++mov r0, r0\n",
      "ps.1.4\ntexld r0, t0\nphase\nphase\nphase\n",
      "\xff\xfe\x00\x01ps.1.1",
      "ps.1.1\nmov r0, 1 - 1 - r1\n",
      "ps.1.1\nmov_x2_x2_x2_sat_sat r0, r1\n",
  };
  for (const std::string& s : inputs) EXPECT_EQ(Check(s), "") << s.substr(0, 200);
}

TEST(ParserFuzzReplayTest, MutatedSeeds) {
  // Byte flips, insertions of syntax characters, deletions and truncations of every seed.
  std::vector<std::string> seeds = Seeds();
  std::mt19937 rng(12345);
  const std::string alphabet = ",.+-_;/*#\n\r\t 01259abdefgrtvwxyzsp\xff";
  for (const std::string& seed : seeds) {
    for (int round = 0; round < 40; ++round) {
      const std::string s = ps1x::fuzz::Mutate(seed, rng, alphabet, 4);
      ASSERT_EQ(Check(s), "") << s;
    }
  }
}

}  // namespace
