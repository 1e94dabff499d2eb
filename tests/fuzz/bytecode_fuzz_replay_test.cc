// Replays the token reader's seed corpus (the golden token lists of testdata/parse as binary
// streams), deterministic token-level mutations of it and hand-picked nasty streams through
// the fuzzer's invariant checks.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "frontend/bytecode/input.h"
#include "frontend/bytecode/writer.h"
#include "tests/fuzz/bytecode_fuzz.h"
#include "tests/fuzz/replay_util.h"

namespace {

std::string Check(const std::string& s) {
  return ps1x::fuzz::CheckBytecodeInvariants(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

std::vector<uint32_t> Tokens(const std::string& hex) {
  ps1x::SourceFile file("seed.pso.hex", hex);
  ps1x::Diagnostics diags;
  return ps1x::bytecode::ParseHexList(file, diags);
}

std::vector<std::vector<uint32_t>> Seeds() {
  std::vector<std::vector<uint32_t>> out;
  for (const std::string& hex : ps1x::fuzz::ReadSeeds("testdata/parse", ".hex"))
    out.push_back(Tokens(hex));
  return out;
}

std::string Bytes(const std::vector<uint32_t>& t) {
  return ps1x::bytecode::ToBytes(t);
}

TEST(BytecodeFuzzReplayTest, SeedCorpus) {
  auto seeds = Seeds();
  ASSERT_GE(seeds.size(), 40u);
  for (const auto& t : seeds) {
    EXPECT_EQ(Check(Bytes(t)), "");
    EXPECT_EQ(Check(ps1x::bytecode::ToHex(t)), "");
  }
}

TEST(BytecodeFuzzReplayTest, NastyStreams) {
  const std::vector<std::vector<uint32_t>> streams = {
      {},
      {0xFFFF0101},
      {0x0000FFFF},
      {0xFFFF0101, 0x0000FFFF, 0x0000FFFF},
      {0xFFFF0101, 0x7FFFFFFE},
      {0xFFFF0101, 0xFFFFFFFE, 0x0000FFFF},
      {0xFFFF0101, 0x0001FFFE},
      {0xFFFF0104, 0x0000FFFD, 0x0000FFFD, 0x0000FFFF},
      {0xFFFF0101, 0x40000001, 0x800F0000, 0x90E40000, 0x0000FFFF},
      {0xFFFF0104, 0x0000FFFD, 0x40000001, 0x800F0000, 0x90E40000, 0x0000FFFF},
      {0xFFFF0101, 0x00000051, 0xA00F0000, 0x7F800000, 0x7FC00000, 0, 0, 0x0000FFFF},
      {0xFFFF0101, 0x00000051, 0xA00F0000, 0x00000001, 0x80000000, 0, 0, 0x0000FFFF},
      {0xFFFF0101, 0x00000051, 0xA00F0000},
      {0xFFFF0101, 0x00000004, 0x800F0000, 0x0000FFFF},
      {0xFFFF0101, 0x00000001, 0xFFFFFFFF, 0xFFFFFFFF, 0x0000FFFF},
      {0xFFFF0101, 0x00000001, 0x80000000, 0x80000000, 0x0000FFFF},
      {0xFFFF0101, 0x00000001, 0x8F0F07FF, 0x8FE407FF, 0x0000FFFF},
      {0xFFFF0101, 0x0000FFFE, 0x0000FFFE, 0x0000FFFF},
      {0xFFFF0100, 0x00000042, 0xB00F0000, 0x00000042, 0xB00F0000, 0x0000FFFF},
      {0xFFFE0101, 0x0000FFFF},
      {0xFFFF0300, 0x0000FFFF},
      {0xFFFF01FF, 0x0000FFFF},
      {0xFFFF0104, 0x00000057, 0x800F0005, 0x0000FFFD, 0x0000FFFF},
      // nop between texm3x2pad and texm3x2tex (once an internal error)
      {0xFFFF0100, 0x00000042, 0xB00F0000, 0x00000047, 0xB00F0001, 0xB4E40000, 0x00000000,
       0x00000048, 0xB00F0002, 0xB4E40000, 0x00000041, 0xB00F0003, 0x00000001, 0x800F0000,
       0xB0E40002, 0x0000FFFF},
  };
  for (const auto& t : streams) EXPECT_EQ(Check(Bytes(t)), "");
  for (const std::string& s : {std::string("\x01"), std::string("\x01\x01\xff"),
                               std::string("\x01\x01\xff\xff\xff\xff\x00\x00\x00", 9),
                               std::string("0x"), std::string("{0xffff0101,,}"), std::string("{"),
                               std::string("0xffff0101 0x0000ffff }"), std::string("0x1234567890")})
    EXPECT_EQ(Check(s), "") << s;
}

TEST(BytecodeFuzzReplayTest, MutatedSeeds) {
  // Token-level edits (bit flips, replaced, inserted, deleted tokens, truncation) of every
  // seed, and byte-level edits of the binary form.
  auto seeds = Seeds();
  std::mt19937 rng(4321);
  const uint32_t interesting[] = {0x0000FFFF, 0x0000FFFD, 0x0003FFFE, 0x80000000, 0x00000051,
                                  0x40000000, 0xFFFFFFFF, 0x0F000000, 0x80E42000, 0x7FC00000};
  for (const auto& seed : seeds) {
    for (int round = 0; round < 60; ++round) {
      std::vector<uint32_t> t = seed;
      const int edits = 1 + int(rng() % 3);
      for (int e = 0; e < edits && !t.empty(); ++e) {
        const size_t at = rng() % t.size();
        switch (rng() % 5) {
          case 0:
            t[at] ^= 1u << (rng() % 32);
            break;
          case 1:
            t[at] = interesting[rng() % std::size(interesting)];
            break;
          case 2:
            t.insert(t.begin() + long(at), interesting[rng() % std::size(interesting)]);
            break;
          case 3:
            t.erase(t.begin() + long(at));
            break;
          case 4:
            t.resize(at);
            break;
        }
      }
      ASSERT_EQ(Check(Bytes(t)), "") << ps1x::bytecode::ToHex(t);
    }
    const std::string bytes = Bytes(seed);
    for (int round = 0; round < 10; ++round) {
      const std::string s = ps1x::fuzz::Mutate(bytes, rng, std::string("\x00\x01\x80\xff", 4), 3);
      ASSERT_EQ(Check(s), "");
    }
  }
}

}  // namespace
