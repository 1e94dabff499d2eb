// Arithmetic instructions, source modifiers, result shifts, saturation, range clamping,
// quantization and co-issue. Every expected value is derived by hand from the reference
// (docs/semantics.md §4.3, §5) and semantics.h; the derivation is beside each check.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/interpreter/test_util.h"

namespace ps1x::interp {
namespace {

using testing::RunPixel;

// Each channel equals the expected value; a zero also has the expected sign (EXPECT_EQ alone
// takes +0 for -0).
void ExpectColor(const Trace& t, Float4 expected) {
  for (int ch = 0; ch < 4; ++ch) {
    EXPECT_EQ(t.color[ch], expected[ch]) << "channel " << ch;
    if (expected[ch] == 0.0f) {
      EXPECT_EQ(std::signbit(t.color[ch]), std::signbit(expected[ch]))
          << "channel " << ch << ": expected " << (std::signbit(expected[ch]) ? "-0" : "+0");
    }
  }
}

// c0 = (0.75, 0.25, 1, 0): every modifier of §5.2 on exactly representable values.
constexpr const char* kModDefs = "def c0, 0.75, 0.25, 1, 0\n";

TEST(ArithTest, SourceModifiers) {
  auto run = [](const char* src) {
    return RunPixel(std::string("ps.1.4\n") + kModDefs + "mov r0, " + src + "\n");
  };
  // bias: x - 0.5
  ExpectColor(run("c0_bias"), {0.25f, -0.25f, 0.5f, -0.5f});
  // -bias: -(x - 0.5)
  ExpectColor(run("-c0_bias"), {-0.25f, 0.25f, -0.5f, 0.5f});
  // bx2: 2 * (x - 0.5)
  ExpectColor(run("c0_bx2"), {0.5f, -0.5f, 1.0f, -1.0f});
  ExpectColor(run("-c0_bx2"), {-0.5f, 0.5f, -1.0f, 1.0f});
  // comp: 1 - x
  ExpectColor(run("1 - c0"), {0.25f, 0.75f, 0.0f, 1.0f});
  // neg
  ExpectColor(run("-c0"), {-0.75f, -0.25f, -1.0f, -0.0f});
  // x2 (ps.1.4): 2x; the float profile has no range clamp, so 2 survives
  ExpectColor(run("c0_x2"), {1.5f, 0.5f, 2.0f, 0.0f});
  ExpectColor(run("-c0_x2"), {-1.5f, -0.5f, -2.0f, -0.0f});
}

TEST(ArithTest, Swizzles) {
  // .a replicates w, .b replicates z, .r/.g (ps.1.4) replicate x/y.
  ExpectColor(RunPixel(std::string("ps.1.4\n") + kModDefs + "mov r0, c0.a\n"), {0, 0, 0, 0});
  ExpectColor(RunPixel(std::string("ps.1.4\n") + kModDefs + "mov r0, c0.b\n"), {1, 1, 1, 1});
  ExpectColor(RunPixel(std::string("ps.1.4\n") + kModDefs + "mov r0, c0.g\n"),
              {0.25f, 0.25f, 0.25f, 0.25f});
  // A modifier applies after the swizzle: bias of .r = 0.75 - 0.5.
  ExpectColor(RunPixel(std::string("ps.1.4\n") + kModDefs + "mov r0, c0_bias.r\n"),
              {0.25f, 0.25f, 0.25f, 0.25f});
}

TEST(ArithTest, ResultShifts) {
  // c0 = 0.375 = 3/8; each shift is an exact power of two.
  auto run = [](const char* mnemonic) {
    return RunPixel(std::string("ps.1.4\ndef c0, 0.375, 0.375, 0.375, 0.375\n") + mnemonic +
                    " r0, c0\n")
        .color[0];
  };
  EXPECT_EQ(run("mov_x2"), 0.75f);
  EXPECT_EQ(run("mov_x4"), 1.5f);
  EXPECT_EQ(run("mov_x8"), 3.0f);
  EXPECT_EQ(run("mov_d2"), 0.1875f);
  EXPECT_EQ(run("mov_d4"), 0.09375f);
  EXPECT_EQ(run("mov_d8"), 0.046875f);
}

TEST(ArithTest, SaturateComesAfterShift) {
  // 0.75 _x2 = 1.5, then _sat -> 1 (sat first would give 1.5).
  auto t = RunPixel("ps.1.1\ndef c0, 0.75, -0.75, 0.25, 0.5\nmov_x2_sat r0, c0\n");
  // channels: 1.5 -> 1; -1.5 -> 0; 0.5 -> 0.5; 1.0 -> 1.0
  ExpectColor(t, {1.0f, 0.0f, 0.5f, 1.0f});
  // _sat alone clamps each channel to [0, 1].
  ExpectColor(RunPixel("ps.1.4\ndef c0, 0.75, -0.75, 0.25, 1\nmov_x4_sat r0, c0\n"),
              {1.0f, 0.0f, 1.0f, 1.0f});
}

TEST(ArithTest, BasicOps) {
  const std::string defs =
      "ps.1.2\n"
      "def c0, 0.5, 0.25, 1, 1\n"
      "def c1, 0.5, 1, 0.25, 1\n"
      "def c2, 0.25, 0.25, 0.25, 0.25\n";
  // add: (0.5+0.5, 0.25+1, 1+0.25, 1+1)
  ExpectColor(RunPixel(defs + "add r0, c0, c1\n"), {1.0f, 1.25f, 1.25f, 2.0f});
  // sub: (0, -0.75, 0.75, 0)
  ExpectColor(RunPixel(defs + "sub r0, c0, c1\n"), {0.0f, -0.75f, 0.75f, 0.0f});
  // mul: (0.25, 0.25, 0.25, 1)
  ExpectColor(RunPixel(defs + "mul r0, c0, c1\n"), {0.25f, 0.25f, 0.25f, 1.0f});
  // mad: c0*c1 + c2 = (0.5, 0.5, 0.5, 1.25)
  ExpectColor(RunPixel(defs + "mad r0, c0, c1, c2\n"), {0.5f, 0.5f, 0.5f, 1.25f});
  // dp3: 0.5*0.5 + 0.25*1 + 1*0.25 = 0.75 in every channel
  ExpectColor(RunPixel(defs + "dp3 r0, c0, c1\n"), {0.75f, 0.75f, 0.75f, 0.75f});
  // dp4: 0.75 + 1*1 = 1.75
  ExpectColor(RunPixel(defs + "dp4 r0, c0, c1\n"), {1.75f, 1.75f, 1.75f, 1.75f});
  // lrp f=c2=0.25, a=c0, b=c1: 0.25*a + 0.75*b
  //   r: 0.125 + 0.375 = 0.5; g: 0.0625 + 0.75 = 0.8125; b: 0.25 + 0.1875 = 0.4375; a: 1
  ExpectColor(RunPixel(defs + "lrp r0, c2, c0, c1\n"), {0.5f, 0.8125f, 0.4375f, 1.0f});
}

TEST(ArithTest, LrpIsExactAtItsEndpoints) {
  // lrp = f*a + (1-f)*b: f = 1 gives 1*a + 0*b = a exactly (b + f*(a-b) would not for these
  // values), f = 0 gives b exactly.
  auto t = RunPixel(
      "ps.1.4\ndef c0, 1, 0, 1, 0\ndef c1, 0.1, 0.1, 0.3, 0.3\ndef c2, 0.7, 0.7, 0.9, 0.9\n"
      "lrp r0, c0, c1, c2\n");
  ExpectColor(t, {0.1f, 0.7f, 0.3f, 0.9f});
}

TEST(ArithTest, WriteMaskKeepsOtherChannels) {
  auto t = RunPixel(
      "ps.1.4\ndef c0, 0.25, 0.25, 0.25, 0.25\ndef c1, 0.5, 0.5, 0.5, 0.5\n"
      "mov r0, c0\nmov r0.ga, c1\n");
  ExpectColor(t, {0.25f, 0.5f, 0.25f, 0.5f});
}

TEST(ArithTest, CmpThresholdIsGreaterOrEqualZero) {
  // src0 = (0, -0.25, 0.25, -0): >= 0 selects c1 (=1), else c2 (=0.5). -0 >= 0 is true.
  auto t = RunPixel(
      "ps.1.2\ndef c0, 0, -0.25, 0.25, 0\ndef c1, 1, 1, 1, 1\ndef c2, 0.5, 0.5, 0.5, 0.5\n"
      "cmp r0, -c0, c1, c2\n");
  // -c0 = (-0, 0.25, -0.25, -0)
  ExpectColor(t, {1.0f, 1.0f, 0.5f, 1.0f});
}

TEST(ArithTest, CndThresholdIsGreaterThanHalf) {
  const std::string defs = "def c1, 1, 1, 1, 1\ndef c2, 0.25, 0.25, 0.25, 0.25\n";
  // ps.1.1: r0.a = 0.5 exactly is not > 0.5 -> src2.
  auto at_half =
      RunPixel("ps.1.1\ndef c0, 0, 0, 0, 0.5\n" + defs + "mov r0, c0\ncnd r0, r0.a, c1, c2\n");
  ExpectColor(at_half, {0.25f, 0.25f, 0.25f, 0.25f});
  // fixed8: c0.a = 0.5 quantizes to 128/255 (127.5 ties to even 128) > 0.5 -> src1 = 1.
  auto quantized = RunPixel(
      "ps.1.1\ndef c0, 0, 0, 0, 0.5\n" + defs + "mov r0, c0\ncnd r0, r0.a, c1, c2\n", "fixed8");
  ExpectColor(quantized, {1, 1, 1, 1});
  // ps.1.4 compares per channel: (0.5, 0.75, 0.25, 1) -> (src2, src1, src2, src1).
  auto per_channel =
      RunPixel("ps.1.4\ndef c0, 0.5, 0.75, 0.25, 1\n" + defs + "cnd r0, c0, c1, c2\n");
  ExpectColor(per_channel, {0.25f, 1.0f, 0.25f, 1.0f});
}

TEST(ArithTest, CoissuedPairReadsBeforeEitherWrites) {
  // The alpha half reads r0.r, which the colour half overwrites in the same pair: it must see
  // the value before the pair (0.25), not c1 (0.5).
  auto t = RunPixel(
      "ps.1.4\ndef c0, 0.25, 0.25, 0.25, 0.25\ndef c1, 0.5, 0.5, 0.5, 0.5\n"
      "mov r0, c0\nmov r0.rgb, c1\n+mov r0.a, r0.r\n");
  ExpectColor(t, {0.5f, 0.5f, 0.5f, 0.25f});
  // And the other way round: the colour half reads the alpha the alpha half writes.
  auto u = RunPixel(
      "ps.1.4\ndef c0, 0.25, 0.25, 0.25, 0.25\ndef c1, 0.5, 0.5, 0.5, 0.5\n"
      "mov r0, c0\nmov r0.rgb, r0.a\n+mov r0.a, c1\n");
  ExpectColor(u, {0.25f, 0.25f, 0.25f, 0.5f});
}

TEST(ArithTest, CoissuedCndQuirk) {
  // r0.a = 0 before the pair, so a normal cnd picks src2 (0.75). With the quirk (fixed8
  // default) a co-issued colour-only cnd in ps.1.1 picks src1 (0.25 -> 64/255 in fixed8,
  // 63.75 rounds to 64).
  const std::string body =
      "def c0, 0, 0, 0, 0\ndef c1, 0.25, 0.25, 0.25, 0.25\ndef c2, 0.75, 0.75, 0.75, 0.75\n"
      "mov r0, c0\nmov r0.a, c0\n+cnd r0.rgb, r0.a, c1, c2\n";
  auto quirk = RunPixel("ps.1.1\n" + body, "fixed8");
  EXPECT_EQ(quirk.color[0], 64.0f / 255.0f);
  auto no_quirk = RunPixel("ps.1.1\n" + body, "base=fixed8,cnd_quirk=off");
  // 0.75 * 255 = 191.25 -> 191
  EXPECT_EQ(no_quirk.color[0], 191.0f / 255.0f);
  // ps.1.4 is unaffected by the quirk.
  auto v14 = RunPixel("ps.1.4\n" + body, "fixed8");
  EXPECT_EQ(v14.color[0], 191.0f / 255.0f);
}

TEST(ArithTest, Bem) {
  // Stage 1 (the destination number) matrix [M00, M01, M10, M11] = [0.5, 0.25, -0.5, 1].
  // r = 0.25 + (0.5*0.5 + -0.5*0.25) = 0.25 + 0.125 = 0.375
  // g = 0.5 + (0.25*0.5 + 1*0.25) = 0.5 + 0.375 = 0.875; b and a stay 0.
  Inputs in;
  in.stages[1].bumpenv = {0.5f, 0.25f, -0.5f, 1.0f};
  auto t = RunPixel(
      "ps.1.4\ndef c0, 0.25, 0.5, 0, 0\ndef c1, 0.5, 0.25, 0, 0\n"
      "bem r1.rg, c0, c1\nphase\nmov r0, r1\n",
      "float", in);
  ExpectColor(t, {0.375f, 0.875f, 0.0f, 0.0f});
}

TEST(ArithTest, AlphaSurvivesThePhaseMarker) {
  // As Wine, DXVK and MojoShader: the documented alpha loss is not emulated.
  auto t = RunPixel("ps.1.4\ndef c0, 0.25, 0.5, 0.75, 1\nmov r1, c0\nphase\nmov r0, r1\n");
  ExpectColor(t, {0.25f, 0.5f, 0.75f, 1.0f});
}

TEST(ArithTest, ConstantsClampToPlusMinusOne) {
  ExpectColor(RunPixel("ps.1.1\ndef c0, 2, -3, 0.5, 1.5\nmov r0, c0\n"), {1, -1, 0.5f, 1});
  // API constants clamp the same way; a def overrides the API value of its register.
  Inputs in;
  in.constants[0] = {4, -4, 0.25f, 0};
  in.constants[1] = {0.5f, 0.5f, 0.5f, 0.5f};
  ExpectColor(RunPixel("ps.1.1\nmov r0, c0\n", "float", in), {1, -1, 0.25f, 0});
  ExpectColor(RunPixel("ps.1.1\ndef c1, 0.125, 0, 0, 0\nmov r0, c1\n", "float", in),
              {0.125f, 0, 0, 0});
}

TEST(ArithTest, ColorInputsSaturate) {
  Inputs in;
  in.colors[0].value = {1.5f, -0.5f, 0.25f, 1.0f};
  ExpectColor(RunPixel("ps.1.1\nmov r0, v0\n", "float", in), {1.0f, 0.0f, 0.25f, 1.0f});
  // Defaults: v0 = (1, 1, 1, 1), v1 = (0, 0, 0, 0).
  ExpectColor(RunPixel("ps.1.1\nadd r0, v0, v1\n"), {1, 1, 1, 1});
}

TEST(ArithTest, RangeClampPerProfile) {
  // c0 = 1: add = 2 (float keeps it; clamp and fixed8 clamp ps.1.1 registers to 1).
  const char* add = "ps.1.1\ndef c0, 1, 1, -1, -1\nadd r0, c0, c0\n";
  ExpectColor(RunPixel(add, "float"), {2, 2, -2, -2});
  ExpectColor(RunPixel(add, "clamp"), {1, 1, -1, -1});
  ExpectColor(RunPixel(add, "fixed8"), {1, 1, -1, -1});
  // ps.1.4 clamp: range 8. 2 _x4 = 8 stays; 2 _x8 = 16 -> 8.
  ExpectColor(RunPixel("ps.1.4\ndef c0, 1, 1, -1, -1\nadd_x4 r0, c0, c0\n", "clamp"),
              {8, 8, -8, -8});
  ExpectColor(RunPixel("ps.1.4\ndef c0, 1, 1, -1, -1\nadd_x8 r0, c0, c0\n", "clamp"),
              {8, 8, -8, -8});
  // fixed12: [-8, 8 - 1/4096]; the top is a multiple of 1/4096 so quantization keeps it.
  ExpectColor(RunPixel("ps.1.4\ndef c0, 1, 1, -1, -1\nadd_x8 r0, c0, c0\n", "fixed12"),
              {8.0f - 1.0f / 4096, 8.0f - 1.0f / 4096, -8, -8});
}

TEST(ArithTest, EveryProfileOnOneValue) {
  // mul r0, c0, c1 with c0 = 0.6, c1 = 0.5.
  const char* text =
      "ps.1.4\ndef c0, 0.6, 0.6, 0.6, 0.6\ndef c1, 0.5, 0.5, 0.5, 0.5\n"
      "mul r0, c0, c1\n";
  // float and clamp: the float32 product 0.6f * 0.5f (halving is exact).
  EXPECT_EQ(RunPixel(text, "float").color[0], 0.6f / 2);
  EXPECT_EQ(RunPixel(text, "clamp").color[0], 0.6f / 2);
  // fixed8: c0 -> 0.6*255 = 153.00000x -> 153/255; c1 -> 127.5 ties to 128/255;
  // product = 153*128/255^2 = 0.30118; *255 = 76.8 -> 77/255.
  EXPECT_EQ(RunPixel(text, "fixed8").color[0], 77.0f / 255.0f);
  // fixed12: c0 -> 0.6*4096 = 2457.6 -> 2458/4096; c1 = 2048/4096;
  // product = 2458/8192 = 1229/4096 exactly, which quantization keeps.
  EXPECT_EQ(RunPixel(text, "fixed12").color[0], 1229.0f / 4096.0f);
  // step 1/16: c0 -> 9.6 -> 10/16; product 10/16 * 8/16 = 5/16.
  EXPECT_EQ(RunPixel(text, "step=1/16").color[0], 5.0f / 16.0f);
}

TEST(ArithTest, QuantizationTies) {
  // step 1/4: 0.375*4 = 1.5 and 0.625*4 = 2.5 are exact ties.
  const char* text = "ps.1.4\ndef c0, 0.375, 0.625, -0.625, -0.375\nmov r0, c0\n";
  // even: 1.5 -> 2, 2.5 -> 2, -2.5 -> -2, -1.5 -> -2
  ExpectColor(RunPixel(text, "step=1/4,round=even"), {0.5f, 0.5f, -0.5f, -0.5f});
  // up (floor(v + 0.5)): 2, 3, -2, -1
  ExpectColor(RunPixel(text, "step=1/4,round=up"), {0.5f, 0.75f, -0.5f, -0.25f});
  // zero: 1, 2, -2, -1
  ExpectColor(RunPixel(text, "step=1/4,round=zero"), {0.25f, 0.5f, -0.5f, -0.25f});
  // floor: 1, 2, -3, -2
  ExpectColor(RunPixel(text, "step=1/4,round=floor"), {0.25f, 0.5f, -0.75f, -0.5f});
  // fixed8 at 0.5 (127.5 -> 128) and -0.5 (-127.5 -> -128).
  ExpectColor(RunPixel("ps.1.1\ndef c0, 0.5, -0.5, 1, -1\nmov r0, c0\n", "fixed8"),
              {128.0f / 255, -128.0f / 255, 1, -1});
}

TEST(ArithTest, QuantizeOnlyWhatTheModelSays) {
  // quantize=writes: the constant 0.6 is loaded unquantized; the write rounds
  // 0.6*0.5 = 0.3 to a multiple of 1/16: 4.8 -> 5 -> 5/16. With quantize=constants only the
  // constants round (0.625 * 0.5 = 0.3125) and the write keeps it (also 5/16), so use an
  // add instead: 0.6 + 0.6: writes-only -> 1.2*16 = 19.2 -> 19/16; constants-only ->
  // 0.625 + 0.625 = 1.25.
  const char* text = "ps.1.4\ndef c0, 0.6, 0.6, 0.6, 0.6\nadd r0, c0, c0\n";
  EXPECT_EQ(RunPixel(text, "step=1/16,quantize=writes").color[0], 19.0f / 16);
  EXPECT_EQ(RunPixel(text, "step=1/16,quantize=constants").color[0], 1.25f);
}

TEST(ArithTest, NegativeZero) {
  // -c0 of 0 is -0; it compares as 0 (cmp selects src1) and outputs code 0.
  auto t = RunPixel("ps.1.2\ndef c0, 0, 0, 0, 0\nmov r0, -c0\n");
  EXPECT_TRUE(std::signbit(t.color[0]));
  EXPECT_EQ(t.rgba8[0], 0);
  // Quantization keeps the sign of zero.
  auto q = RunPixel("ps.1.2\ndef c0, 0, 0, 0, 0\nmov r0, -c0\n", "fixed8");
  EXPECT_TRUE(std::signbit(q.color[0]));
  EXPECT_EQ(q.rgba8[0], 0);
}

TEST(ArithTest, OutputConversion) {
  // RGBA8 = roundEven(saturate(r0) * 255): 0.5 -> 127.5 -> 128; 2 -> 255; -1 -> 0;
  // 0.25 -> 63.75 -> 64.
  auto t = RunPixel(
      "ps.1.4\ndef c0, 0.5, 1, -1, 0.25\ndef c2, 0.5, 0.5, 0.5, 0.5\nmad r0, c0, c2, c0\n");
  // r0 = c0*0.5 + c0 = (0.75, 1.5, -1.5, 0.375) -> 191.25 -> 191, 255, 0, 95.625 -> 96
  EXPECT_EQ(t.rgba8, (std::array<uint8_t, 4>{191, 255, 0, 96}));
  auto h = RunPixel("ps.1.4\ndef c0, 0.5, 0.25, 0, 1\nmov r0, c0\n");
  EXPECT_EQ(h.rgba8, (std::array<uint8_t, 4>{128, 64, 0, 255}));
}

}  // namespace
}  // namespace ps1x::interp
