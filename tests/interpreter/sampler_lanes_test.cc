// The batched sampler (sampler_lanes.h) against tex::Sample, lane by lane and bit for bit, on
// edge-case and random coordinates, for every texture type, filter, FilterMath, cube tie rule
// and address mode per axis, in both compiled variants; and the tiled executor's coordinate
// preparation (tiled_fetch.h) against sem::SampleCoordinate.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "frontend/semantics/semantics.h"
#include "runtime/interpreter/tiled_fetch.h"
#include "runtime/texture/sampler.h"
#include "runtime/texture/sampler_lanes.h"

namespace ps1x::tex {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

uint32_t Bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

std::shared_ptr<const Texture> RandomTexture(TextureType type, int w, int h, int d,
                                             std::mt19937& rng) {
  const int faces = type == TextureType::kCube ? 6 : 1;
  std::uniform_real_distribution<float> value(-2.0f, 2.0f);
  std::vector<Float4> texels(size_t(w) * h * d * faces);
  for (Float4& t : texels)
    for (float& c : t) c = value(rng);
  auto t = MakeFloatTexture(type, w, h, d, std::move(texels));
  EXPECT_TRUE(t.has_value());
  return std::make_shared<const Texture>(std::move(*t));
}

// Coordinates that sit on the formulas' edges for sizes up to `n_max`: specials, the int32
// and 2^24 limits, texel boundaries and centres (and their neighbours), values just below 1.
std::vector<float> EdgeValues(int n_max) {
  std::vector<float> v = {kNaN,
                          -kNaN,
                          kInf,
                          -kInf,
                          0.0f,
                          -0.0f,
                          1.0f,
                          -1.0f,
                          0.5f,
                          -0.5f,
                          1.0f - 0x1p-24f,
                          -(1.0f - 0x1p-24f),
                          1.0f + 0x1p-23f,
                          0x1p24f,
                          -0x1p24f,
                          0x1p24f + 2.0f,
                          0x1p31f,
                          -0x1p31f,
                          0x1p40f,
                          -0x1p40f,
                          std::numeric_limits<float>::max(),
                          -std::numeric_limits<float>::max(),
                          std::numeric_limits<float>::denorm_min(),
                          -std::numeric_limits<float>::denorm_min(),
                          std::numeric_limits<float>::min(),
                          0x1p-30f};
  for (int n = 1; n <= n_max; ++n) {
    for (int k = -2 * n; k <= 3 * n; ++k) {
      for (float f : {float(k) / float(n), (float(k) + 0.5f) / float(n)}) {
        v.push_back(f);
        v.push_back(std::nextafter(f, kInf));
        v.push_back(std::nextafter(f, -kInf));
      }
    }
  }
  return v;
}

struct Lanes {
  std::vector<float> c[4];
  int n = 0;
};

// n lanes, each component an edge value or a random one.
Lanes MakeLanes(int n, const std::vector<float>& edges, std::mt19937& rng) {
  Lanes l;
  l.n = n;
  std::uniform_int_distribution<size_t> pick(0, edges.size() - 1);
  std::uniform_real_distribution<float> near(-3.0f, 3.0f);
  std::uniform_int_distribution<uint32_t> any;
  std::uniform_int_distribution<int> kind(0, 9);
  for (auto& comp : l.c) {
    comp.resize(size_t(n));
    for (float& x : comp) {
      const int k = kind(rng);
      if (k < 5) {
        x = edges[pick(rng)];
      } else if (k < 9) {
        x = near(rng);
      } else {
        const uint32_t u = any(rng);
        std::memcpy(&x, &u, sizeof x);
      }
    }
  }
  return l;
}

std::string Describe(const StageState& st, const FilterModel& fm, LaneIsa isa) {
  const Texture& t = *st.texture;
  return "type " + std::to_string(int(t.type)) + " size " + std::to_string(t.width) + "x" +
         std::to_string(t.height) + "x" + std::to_string(t.depth) + " filter " +
         std::to_string(int(st.sampler.filter)) + " math " + std::to_string(int(fm.math)) +
         " bits " + std::to_string(fm.subtexel_bits) + " ties " +
         std::to_string(int(fm.cube_ties)) + " address " +
         std::to_string(int(st.sampler.address[0])) + std::to_string(int(st.sampler.address[1])) +
         std::to_string(int(st.sampler.address[2])) + " isa " + std::to_string(int(isa));
}

// SampleLanes against Sample on every lane; returns the number of differing lanes (reports
// the first).
int Compare(const StageState& st, const FilterModel& fm, const Lanes& l, LaneIsa isa) {
  std::vector<float> out[4];
  for (auto& o : out) o.assign(size_t(l.n) + 1, -7.0f);  // one lane past n: must stay
  const float* const coord[4] = {l.c[0].data(), l.c[1].data(), l.c[2].data(), l.c[3].data()};
  float* const dst[4] = {out[0].data(), out[1].data(), out[2].data(), out[3].data()};
  SampleLanes(st, fm, coord, l.n, dst, isa);
  int bad = 0;
  for (int i = 0; i < l.n; ++i) {
    const float c[4] = {l.c[0][i], l.c[1][i], l.c[2][i], l.c[3][i]};
    const Float4 want = Sample(st, c, fm);
    for (int ch = 0; ch < 4; ++ch) {
      if (Bits(want[ch]) == Bits(out[ch][i])) continue;
      if (bad++ == 0)
        ADD_FAILURE() << Describe(st, fm, isa) << ": lane " << i << " coord (" << c[0] << ", "
                      << c[1] << ", " << c[2] << ") channel " << ch << ": Sample gives " << want[ch]
                      << " (0x" << std::hex << Bits(want[ch]) << "), SampleLanes " << out[ch][i]
                      << " (0x" << Bits(out[ch][i]) << std::dec << ")";
      break;
    }
  }
  for (int ch = 0; ch < 4; ++ch) EXPECT_EQ(out[ch][size_t(l.n)], -7.0f) << "wrote past n";
  return bad;
}

std::vector<FilterModel> Models() {
  std::vector<FilterModel> m;
  for (CubeTieRule ties : {CubeTieRule::kZYX, CubeTieRule::kXYZ}) {
    m.push_back({FilterMath::kLavapipe, 8, ties});
    m.push_back({FilterMath::kFloat, 8, ties});
    for (int bits : {1, 4, 8, 16}) m.push_back({FilterMath::kFixed, bits, ties});
  }
  return m;
}

constexpr AddressMode kModes[4] = {AddressMode::kWrap, AddressMode::kClamp, AddressMode::kMirror,
                                   AddressMode::kBorder};

void CheckAll(TextureType type, int w, int h, int d, uint32_t seed) {
  std::mt19937 rng(seed);
  StageState st;
  st.texture = RandomTexture(type, w, h, d, rng);
  st.sampler.border = {-0.0f, 0.25f, 7.0f, -3.5f};
  const std::vector<float> edges = EdgeValues(std::max({w, h, d}));
  const int axes = type == TextureType::k1d ? 1 : type == TextureType::k3d ? 3 : 2;
  const int combos = type == TextureType::kCube ? 1 : 1 << (2 * axes);
  for (int n : {1, 63, 64, 65, 300}) {
    const Lanes l = MakeLanes(n, edges, rng);
    for (int combo = 0; combo < combos; ++combo) {
      for (int a = 0; a < 3; ++a) st.sampler.address[a] = kModes[(combo >> (2 * a)) & 3];
      if (axes < 3) st.sampler.address[2] = kModes[(seed + combo) & 3];  // unused axis
      for (Filter f : {Filter::kPoint, Filter::kLinear}) {
        st.sampler.filter = f;
        for (const FilterModel& fm : Models()) {
          if (type != TextureType::kCube && fm.cube_ties != CubeTieRule::kZYX) continue;
          for (LaneIsa isa : {LaneIsa::kBest, LaneIsa::kBaseline})
            EXPECT_EQ(Compare(st, fm, l, isa), 0) << Describe(st, fm, isa) << " n " << n;
        }
      }
    }
  }
}

TEST(SamplerLanesTest, Matches2dPowerOfTwo) {
  CheckAll(TextureType::k2d, 4, 8, 1, 1);
  CheckAll(TextureType::k2d, 1, 1, 1, 2);
  CheckAll(TextureType::k2d, 64, 32, 1, 3);
}

TEST(SamplerLanesTest, Matches2dOtherSizes) {
  CheckAll(TextureType::k2d, 3, 5, 1, 4);
  CheckAll(TextureType::k2d, 7, 4, 1, 5);
  CheckAll(TextureType::k2d, 2, 3, 1, 6);
}

TEST(SamplerLanesTest, Matches1d) {
  CheckAll(TextureType::k1d, 8, 1, 1, 7);
  CheckAll(TextureType::k1d, 5, 1, 1, 8);
}

TEST(SamplerLanesTest, Matches3d) {
  CheckAll(TextureType::k3d, 4, 2, 4, 9);
  CheckAll(TextureType::k3d, 3, 2, 5, 10);
}

TEST(SamplerLanesTest, MatchesCube) {
  CheckAll(TextureType::kCube, 4, 4, 1, 11);
  CheckAll(TextureType::kCube, 3, 3, 1, 12);
}

TEST(SamplerLanesTest, UnboundAndInvalidStagesRead0001) {
  std::mt19937 rng(13);
  const Lanes l = MakeLanes(70, EdgeValues(2), rng);
  StageState unbound;
  Texture broken;  // 2d 1x1 without texels: not Valid()
  StageState invalid;
  invalid.texture = std::make_shared<const Texture>(broken);
  for (const StageState* st : {&unbound, &invalid}) {
    for (LaneIsa isa : {LaneIsa::kBest, LaneIsa::kBaseline}) {
      std::vector<float> out[4];
      for (auto& o : out) o.assign(size_t(l.n), -7.0f);
      const float* const coord[4] = {l.c[0].data(), l.c[1].data(), l.c[2].data(), l.c[3].data()};
      float* const dst[4] = {out[0].data(), out[1].data(), out[2].data(), out[3].data()};
      SampleLanes(*st, {}, coord, l.n, dst, isa);
      for (int i = 0; i < l.n; ++i) {
        EXPECT_EQ(out[0][i], 0.0f);
        EXPECT_FALSE(std::signbit(out[0][i]));
        EXPECT_EQ(out[1][i], 0.0f);
        EXPECT_EQ(out[2][i], 0.0f);
        EXPECT_EQ(out[3][i], 1.0f);
      }
    }
  }
}

TEST(SamplerLanesTest, ZeroLanesWritesNothing) {
  std::mt19937 rng(14);
  StageState st;
  st.texture = RandomTexture(TextureType::k2d, 4, 4, 1, rng);
  float o[4] = {-7, -7, -7, -7};
  const float c = 0.5f;
  const float* const coord[4] = {&c, &c, &c, &c};
  float* const dst[4] = {&o[0], &o[1], &o[2], &o[3]};
  SampleLanes(st, {}, coord, 0, dst);
  for (float x : o) EXPECT_EQ(x, -7.0f);
}

}  // namespace
}  // namespace ps1x::tex

namespace ps1x::interp::tiled {
namespace {

TEST(SampleCoordinatesTest, MatchesSampleCoordinateOnEveryClassOfValue) {
  // Zeros, denormals (both signs, smallest and largest), the smallest normals, NaNs with
  // either sign and payload, infinities and ordinary values.
  const uint32_t bits[] = {0x00000000, 0x80000000, 0x00000001, 0x80000001, 0x007fffff,
                           0x807fffff, 0x00800000, 0x80800000, 0x00800001, 0x7f800000,
                           0xff800000, 0x7fc00000, 0xffc00000, 0x7f800001, 0x7fbfffff,
                           0x3f800000, 0xbf000000, 0x4b800000, 0x7f7fffff, 0x3e800000};
  constexpr int kCount = sizeof(bits) / sizeof(bits[0]);
  alignas(64) float src[4][kTile] = {};
  alignas(64) float dst[4][kTile];
  for (int ch = 0; ch < 4; ++ch)
    for (int i = 0; i < kCount; ++i) src[ch][i] = std::bit_cast<float>(bits[(i + 3 * ch) % kCount]);
  const float* const in[4] = {src[0], src[1], src[2], src[3]};
  float* const out[4] = {dst[0], dst[1], dst[2], dst[3]};
  std::vector<const KernelTable*> tables = {&BaselineKernels()};
  if (Avx2Kernels()) tables.push_back(Avx2Kernels());
  for (const KernelTable* k : tables) {
    std::fill_n(&dst[0][0], 4 * kTile, 1.0f);
    SampleCoordinates(*k, in, out);
    for (int ch = 0; ch < 4; ++ch) {
      for (int i = 0; i < kTile; ++i)
        EXPECT_EQ(std::bit_cast<uint32_t>(dst[ch][i]),
                  std::bit_cast<uint32_t>(sem::SampleCoordinate(src[ch][i])))
            << "input 0x" << std::hex << std::bit_cast<uint32_t>(src[ch][i]);
    }
    // Spot checks by hand: a negative denormal and -0 read +0, the smallest normal and NaN
    // stay.
    EXPECT_EQ(std::bit_cast<uint32_t>(dst[0][3]), 0u);
    EXPECT_EQ(std::bit_cast<uint32_t>(dst[0][1]), 0u);
    EXPECT_EQ(std::bit_cast<uint32_t>(dst[0][7]), 0x80800000u);
    EXPECT_EQ(std::bit_cast<uint32_t>(dst[0][12]), 0xffc00000u);
  }
}

}  // namespace
}  // namespace ps1x::interp::tiled
