// The tiled executor's result-pipeline kernels (tiled_kernels.h Finish) against semantics.h,
// bit for bit: RoundEvenBounded against sem::RoundEven over the floats it is meant for, and
// every Finish kernel with the bounded quantizer against the scalar pipeline (shift, _sat,
// Store) on values where float32 breaks (each side of the range clamp left out only where it
// is idle, as the plan leaves it out), and every fused operation-and-finish kernel against
// the operation's kernel followed by the Finish kernel, for the baseline and the AVX2 kernels.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "frontend/semantics/semantics.h"
#include "runtime/fuzz/generator.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled {
namespace {

uint32_t Bits(float x) {
  return std::bit_cast<uint32_t>(x);
}

TEST(TiledFinishTest, BoundedRoundingIsRoundEvenOnEveryStridedFloatUpToTwoToThe22) {
  // Every 13th bit pattern of both signs with |v| <= 2^22 (0x4A800000), which walks every
  // binade and both parities of every integer's neighbourhood.
  size_t checked = 0, wrong = 0;
  for (uint32_t b = 0; b <= 0x4A800000u; b += 13) {
    for (uint32_t sign : {0u, 0x80000000u}) {
      const float v = std::bit_cast<float>(b | sign);
      ++checked;
      if (Bits(RoundEvenBounded(v)) != Bits(sem::RoundEven(v)) && wrong++ < 5)
        ADD_FAILURE() << std::hexfloat << v << ": " << RoundEvenBounded(v) << " vs "
                      << sem::RoundEven(v);
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(checked, 190000000u);
}

TEST(TiledFinishTest, BoundedRoundingKeepsTiesSignsAndTheLimit) {
  // Hand-derived: ties go to the even integer, and a value that rounds to zero keeps its sign.
  const std::pair<float, float> cases[] = {{0.5f, 0.0f},
                                           {1.5f, 2.0f},
                                           {2.5f, 2.0f},
                                           {-0.5f, -0.0f},
                                           {-1.5f, -2.0f},
                                           {-2.5f, -2.0f},
                                           {-0.3f, -0.0f},
                                           {0.3f, 0.0f},
                                           {-0.0f, -0.0f},
                                           {0.0f, 0.0f},
                                           {254.5f, 254.0f},
                                           {255.5f, 256.0f},
                                           {-254.5f, -254.0f},
                                           {4194304.0f, 4194304.0f},
                                           {-4194304.0f, -4194304.0f},
                                           {4194303.5f, 4194304.0f},
                                           {-4194302.5f, -4194302.0f},
                                           {1e-45f, 0.0f},
                                           {-1e-45f, -0.0f}};
  for (const auto& [v, want] : cases)
    EXPECT_EQ(Bits(RoundEvenBounded(v)), Bits(want)) << std::hexfloat << v;
  // Every code of fixed8 and fixed12 and its halfway points, with their neighbours.
  for (int k = -40000; k <= 40000; ++k) {
    for (float base : {float(k), float(k) + 0.5f}) {
      float v = base;
      for (int i = 0; i < 4; ++i) v = std::nextafter(v, -INFINITY);
      for (int i = 0; i < 9; ++i, v = std::nextafter(v, INFINITY))
        ASSERT_EQ(Bits(RoundEvenBounded(v)), Bits(sem::RoundEven(v))) << std::hexfloat << v;
    }
  }
}

// The scalar pipeline of semantics.h for one value.
float Pipeline(float v, bool shift, bool sat, bool clamp, const NumericModel& m, float factor) {
  if (shift) v = v * factor;
  if (sat) v = sem::Saturate(v);
  if (clamp) v = sem::Clamp(v, m.range_min, m.range_max);
  return sem::Quantize(v, m);
}

// Whether the range clamp's sides missing from `sides` cannot change v after its shift and
// _sat (what the value analysis proves before the plan leaves a side out). NaN needs both.
bool ClampSidesIdle(float v, bool shift, bool sat, int sides, const NumericModel& m, float factor) {
  if (shift) v = v * factor;
  if (sat) v = sem::Saturate(v);
  if (std::isnan(v)) return sides == kClampBoth;
  return ((sides & kClampBelow) || v >= m.range_min) && ((sides & kClampAbove) || v <= m.range_max);
}

TEST(TiledFinishTest, BoundedFinishKernelsMatchThePipelineBitForBit) {
  std::vector<const KernelTable*> tables = {&BaselineKernels()};
  if (Avx2Kernels()) tables.push_back(Avx2Kernels());
  const float special[] = {
      0.0f, -0.0f,  1e-40f, -1e-40f,      0.5f / 255,  -0.5f / 255, 1.5f / 255,  -1.0f,
      1.0f, 1e30f,  -1e30f, NAN,          -NAN,        INFINITY,    -INFINITY,   127.5f,
      0.2f, -7.99f, 8.0f,   1.17549e-38f, 0.99999994f, -1.0000001f, 0.5f / 4096, -1.5f / 4096};
  fuzz::Rng rng(77);
  std::vector<float> input(kTile * 64);
  for (size_t i = 0; i < input.size(); ++i) {
    const uint32_t r = rng.Below(4);
    if (r == 0)
      input[i] = special[rng.Below(sizeof special / sizeof special[0])];
    else if (r == 1)
      input[i] =
          std::bit_cast<float>(uint32_t(rng.Below(1u << 16)) << 16 | uint32_t(rng.Below(1u << 16)));
    else if (r == 2)  // near a code of a step of 1/255
      input[i] = (float(int(rng.Below(1021)) - 510) + 0.5f) / 255.0f +
                 float(int(rng.Below(5)) - 2) * 1e-9f;
    else
      input[i] = rng.Uniform(-9, 9);
  }
  int compared = 0;
  for (const char* profile : {"fixed8", "fixed12", "range=2,step=1/100,round=even"}) {
    auto model = ResolveNumericModel(profile, 14);
    ASSERT_TRUE(model) << profile;
    const NumericModel& m = *model;
    const sem::QuantizeStep step = sem::QuantizeStepOf(m.scale);
    FinishParams p;
    p.shift = 4;
    p.lo = m.range_min;
    p.hi = m.range_max;
    p.scale = m.scale;
    p.step_hi = step.hi;
    p.step_lo = step.lo;
    for (const KernelTable* k : tables) {
      for (int shift = 0; shift < 2; ++shift)
        for (int sat = 0; sat < 2; ++sat)
          for (int sides = 0; sides < kNumClampSides; ++sides) {
            for (size_t t = 0; t < input.size(); t += kTile) {
              alignas(64) float x[kTile];
              std::copy_n(&input[t], kTile, x);
              k->finish[shift][sat][sides][kEvenBounded](x, p);
              for (int i = 0; i < kTile; ++i) {
                // A side the kernel leaves out is one the plan proved idle: the lanes where
                // it would change the value are not the kernel's to take.
                const float v = input[t + i];
                if (!ClampSidesIdle(v, shift, sat, sides, m, p.shift)) continue;
                const float want = Pipeline(v, shift, sat, true, m, p.shift);
                ASSERT_EQ(Bits(x[i]), Bits(want))
                    << profile << " shift " << shift << " sat " << sat << " sides " << sides
                    << " input " << std::hexfloat << v;
              }
            }
            ++compared;
          }
    }
  }
  EXPECT_EQ(compared, 3 * 16 * int(tables.size()));
}

TEST(TiledFinishTest, FusedKernelsMatchTheOperationThenTheFinishKernel) {
  std::vector<const KernelTable*> tables = {&BaselineKernels()};
  if (Avx2Kernels()) tables.push_back(Avx2Kernels());
  fuzz::Rng rng(91);
  const float special[] = {0.0f,     -0.0f,     1e-40f, -1e-40f, 0.5f, 0.5f / 255, NAN,
                           INFINITY, -INFINITY, 1.0f,   -1.0f,   2.0f, 1e30f};
  alignas(64) float src[3][kTile];
  for (auto& lanes : src)
    for (float& x : lanes)
      x = rng.Chance(1, 4) ? special[rng.Below(sizeof special / sizeof special[0])]
                           : rng.Uniform(-2.5f, 2.5f);
  auto model = ResolveNumericModel("fixed8", 11);
  ASSERT_TRUE(model);
  const sem::QuantizeStep step = sem::QuantizeStepOf(model->scale);
  FinishParams p;
  p.shift = 2;
  p.lo = model->range_min;
  p.hi = model->range_max;
  p.scale = model->scale;
  p.step_hi = step.hi;
  p.step_lo = step.lo;
  int compared = 0;
  for (const KernelTable* k : tables)
    for (int op = 0; op < kNumOps; ++op)
      for (int shift = 0; shift < 2; ++shift)
        for (int sat = 0; sat < 2; ++sat)
          for (int sides = 0; sides < kNumClampSides; ++sides)
            for (int q = 0; q < 2; ++q) {
              const FusedKernel fused = k->fused[op][shift][sat][sides][q];
              ASSERT_NE(fused, nullptr);
              alignas(64) float want[kTile], got[kTile];
              k->ops[op](src[0], src[1], src[2], want);
              k->finish[shift][sat][sides][q ? kEvenBounded : 0](want, p);
              fused(src[0], src[1], src[2], got, p);
              for (int i = 0; i < kTile; ++i)
                ASSERT_EQ(Bits(got[i]), Bits(want[i]))
                    << "op " << op << " shift " << shift << " sat " << sat << " sides " << sides
                    << " q " << q << " lane " << i;
              ++compared;
            }
  EXPECT_EQ(compared, int(tables.size()) * kNumOps * 32);
}

TEST(TiledFinishTest, OutputTileCodesAreOutputUnorm8OfEveryStridedFloat) {
  // Every 61st bit pattern of both signs (NaN, infinities, denormals and both zeros among
  // them) in each of the four channels, with and without discarded lanes and float colour.
  std::vector<const KernelTable*> tables = {&BaselineKernels()};
  if (Avx2Kernels()) tables.push_back(Avx2Kernels());
  const float clear[4] = {0.25f, -1.0f, NAN, 0.5f / 255};
  alignas(64) float x[4][kTile];
  alignas(64) uint8_t discarded[kTile];
  std::vector<float> color(4 * kTile);
  std::vector<uint8_t> code(4 * kTile);
  size_t checked = 0;
  uint64_t b = 0;
  for (int round = 0; b <= 0xFFFFFFFFull; ++round) {
    for (int ch = 0; ch < 4; ++ch)
      for (int i = 0; i < kTile; ++i, b += 61) x[ch][i] = std::bit_cast<float>(uint32_t(b));
    for (int i = 0; i < kTile; ++i) discarded[i] = (round % 3 == 0) && (i % 7 == 3);
    const float* r0[4] = {x[0], x[1], x[2], x[3]};
    const KernelTable& k = *tables[size_t(round) % tables.size()];
    const bool with_color = round % 2 == 0;
    k.output_tile(r0, discarded, clear, with_color ? color.data() : nullptr, code.data(),
                  FinishParams{});
    for (int i = 0; i < kTile; ++i)
      for (int ch = 0; ch < 4; ++ch) {
        const float v = discarded[i] ? clear[ch] : x[ch][i];
        ASSERT_EQ(code[size_t(4 * i + ch)], sem::OutputUnorm8(v))
            << std::hexfloat << v << " channel " << ch;
        if (with_color) {
          ASSERT_EQ(Bits(color[size_t(4 * i + ch)]), Bits(v));
        }
        ++checked;
      }
  }
  EXPECT_GT(checked, 70000000u);
}

}  // namespace
}  // namespace ps1x::interp::tiled
