// The assembler's tokens checked against encodings written out by hand: the worked examples
// of the reference (§7.7) and further ones derived from the bit layouts of §7.2-§7.5 and the
// selector table of §5.3. Each expected value is typed in from the reference, not produced by
// the code under test.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frontend/bytecode/reader.h"
#include "frontend/bytecode/writer.h"
#include "frontend/frontend.h"
#include "frontend/ir/printer.h"

namespace ps1x {
namespace {

using Tokens = std::vector<uint32_t>;

// Assembles `text` without the per-version rules (the encoding does not depend on them).
Tokens Assemble(const std::string& text) {
  SourceFile file("encoding.psh", text);
  FrontendOptions options;
  options.skip_validation = true;
  FrontendResult r = CompileText(file, options);
  EXPECT_TRUE(r.program) << text << r.diagnostics.Format(file);
  if (!r.program) return {};
  return bytecode::Write(*r.program);
}

struct Case {
  const char* version;  // "ps.1.1"
  const char* line;     // one statement
  Tokens tokens;        // the statement's tokens (between the version and the end token)
};

// Reference §7.7, row by row.
const Case kWorked[] = {
    {"ps.1.1", "tex t0", {0x00000042, 0xB00F0000}},
    {"ps.1.1", "add r0.rgb, r0, r1", {0x00000002, 0x80070000, 0x80E40000, 0x80E40001}},
    {"ps.1.4", "mov_d4 r0, r1", {0x00000001, 0x8E0F0000, 0x80E40001}},
    {"ps.1.1", "mov_x2_sat r0, 1 - r1", {0x00000001, 0x811F0000, 0x86E40001}},
    {"ps.1.1", "mov_x4_sat r0.a, -r1_bx2.a", {0x00000001, 0x82180000, 0x85FF0001}},
    {"ps.1.1", "mov_sat r0, -r1_bias", {0x00000001, 0x801F0000, 0x83E40001}},
    {"ps.1.1",
     "cnd r0, r0.a, c1, c2",
     {0x00000050, 0x800F0000, 0x80FF0000, 0xA0E40001, 0xA0E40002}},
    {"ps.1.1", "texm3x3spec t3, t0, c0", {0x0000004C, 0xB00F0003, 0xB0E40000, 0xA0E40000}},
    {"ps.1.1", "texkill t0", {0x00000041, 0xB00F0000}},
    {"ps.1.1", "texcoord t0", {0x00000040, 0xB00F0000}},
    {"ps.1.4", "phase", {0x0000FFFD}},
    {"ps.1.4", "texcrd r0.rgb, t0", {0x00000040, 0x80070000, 0xB0E40000}},
    {"ps.1.4", "texcrd r0, t0", {0x00000040, 0x800F0000, 0xB0E40000}},
    {"ps.1.4", "texld r5, r2_dz", {0x00000042, 0x800F0005, 0x89E40002}},
    {"ps.1.4", "texld r5, r0", {0x00000042, 0x800F0005, 0x80E40000}},
    {"ps.1.4", "bem r1.rg, c0, r0", {0x00000059, 0x80030001, 0xA0E40000, 0x80E40000}},
    {"ps.1.4", "texdepth r5", {0x00000057, 0x800F0005}},
    {"ps.1.1", "def c2, 0, 0, 0, 0", {0x00000051, 0xA00F0002, 0, 0, 0, 0}},
};

// Derived by hand from §7.2 (mask bits 16-19, _sat bit 20, shift bits 24-27), §7.3 (swizzle
// bits 16-23, modifier bits 24-27), §7.4 (type bits 28-30), §5.1-§5.3 (codes and swizzles).
const Case kDerived[] = {
    {"ps.1.0", "nop", {0x00000000}},
    {"ps.1.1", "mov r1, v1", {0x00000001, 0x800F0001, 0x90E40001}},
    {"ps.1.1", "sub r0, t1, c7", {0x00000003, 0x800F0000, 0xB0E40001, 0xA0E40007}},
    {"ps.1.1", "mad r0, v0, c0, -r1", {0x00000004, 0x800F0000, 0x90E40000, 0xA0E40000, 0x81E40001}},
    {"ps.1.1", "mul_d2 r0, r0, r1", {0x00000005, 0x8F0F0000, 0x80E40000, 0x80E40001}},
    {"ps.1.1", "dp3_sat r0.rgb, t0_bx2, v0_bx2", {0x00000008, 0x80170000, 0xB4E40000, 0x94E40000}},
    {"ps.1.2", "dp4 r0, r1, c0", {0x00000009, 0x800F0000, 0x80E40001, 0xA0E40000}},
    {"ps.1.1",
     "lrp r0, v0.a, t0, t1",
     {0x00000012, 0x800F0000, 0x90FF0000, 0xB0E40000, 0xB0E40001}},
    {"ps.1.2",
     "cmp r0, r1, c0, -c1_bx2",
     {0x00000058, 0x800F0000, 0x80E40001, 0xA0E40000, 0xA5E40001}},
    {"ps.1.1", "mul r0.a, r0.b, c0", {0x00000005, 0x80080000, 0x80AA0000, 0xA0E40000}},
    {"ps.1.1", "+mul r0.a, r0, c0", {0x40000005, 0x80080000, 0x80E40000, 0xA0E40000}},
    {"ps.1.4", "mov_x8 r0.rg, r1.r", {0x00000001, 0x83030000, 0x80000001}},
    {"ps.1.4", "mov_d8 r0.gb, r1_x2.g", {0x00000001, 0x8D060000, 0x87550001}},
    {"ps.1.4", "add r0.ra, -r1_x2, r2.bgra", {0x00000002, 0x80090000, 0x88E40001, 0x80C60002}},
    {"ps.1.4", "texld r0, t1.xyz", {0x00000042, 0x800F0000, 0xB0A40001}},
    {"ps.1.4", "texld r0, t1_dw.xyw", {0x00000042, 0x800F0000, 0xBAF40001}},
    {"ps.1.4", "texcrd r1.rg, t2_dw.xyw", {0x00000040, 0x80030001, 0xBAF40002}},
    {"ps.1.4", "texkill r2", {0x00000041, 0x800F0002}},
    {"ps.1.1", "texbem t1, t0", {0x00000043, 0xB00F0001, 0xB0E40000}},
    {"ps.1.1", "texbeml t1, t0", {0x00000044, 0xB00F0001, 0xB0E40000}},
    {"ps.1.1", "texreg2ar t1, t0", {0x00000045, 0xB00F0001, 0xB0E40000}},
    {"ps.1.1", "texreg2gb t1, t0", {0x00000046, 0xB00F0001, 0xB0E40000}},
    {"ps.1.1", "texm3x2pad t1, t0_bx2", {0x00000047, 0xB00F0001, 0xB4E40000}},
    {"ps.1.1", "texm3x2tex t2, t0", {0x00000048, 0xB00F0002, 0xB0E40000}},
    {"ps.1.1", "texm3x3pad t1, t0", {0x00000049, 0xB00F0001, 0xB0E40000}},
    {"ps.1.1", "texm3x3tex t3, t0", {0x0000004A, 0xB00F0003, 0xB0E40000}},
    {"ps.1.1", "texm3x3vspec t3, t0", {0x0000004D, 0xB00F0003, 0xB0E40000}},
    {"ps.1.2", "texreg2rgb t1, t0", {0x00000052, 0xB00F0001, 0xB0E40000}},
    {"ps.1.2", "texdp3tex t1, t0", {0x00000053, 0xB00F0001, 0xB0E40000}},
    {"ps.1.3", "texm3x2depth t2, t0", {0x00000054, 0xB00F0002, 0xB0E40000}},
    {"ps.1.2", "texdp3 t1, t0", {0x00000055, 0xB00F0001, 0xB0E40000}},
    {"ps.1.2", "texm3x3 t3, t0", {0x00000056, 0xB00F0003, 0xB0E40000}},
    {"ps.1.1",
     "def c7, 1, -1, 0.5, -0.25",
     {0x00000051, 0xA00F0007, 0x3F800000, 0xBF800000, 0x3F000000, 0xBE800000}},
};

void CheckCases(const Case* begin, const Case* end) {
  for (const Case* c = begin; c != end; ++c) {
    const std::string text = std::string(c->version) + "\n" + c->line + "\n";
    // A co-issued line needs a partner before it.
    const bool coissued = c->line[0] == '+';
    const std::string program =
        coissued ? std::string(c->version) + "\nmov r0.rgb, r1\n" + c->line + "\n" : text;
    Tokens got = Assemble(program);
    const uint32_t minor = uint32_t(c->version[5] - '0');
    Tokens want = {0xFFFF0100 | minor};
    if (coissued) want.insert(want.end(), {0x00000001, 0x80070000, 0x80E40001});
    want.insert(want.end(), c->tokens.begin(), c->tokens.end());
    want.push_back(0x0000FFFF);
    EXPECT_EQ(bytecode::ToHex(got), bytecode::ToHex(want)) << c->line;

    // And back: the reader gives the statement's canonical text.
    FrontendOptions options;
    options.skip_validation = true;
    bytecode::ReadResult r = bytecode::Read("encoding.pso", want, options);
    ASSERT_TRUE(r.program) << c->line << r.diagnostics.Format(*r.listing);
    SourceFile file("encoding.psh", program);
    FrontendResult parsed = CompileText(file, options);
    ASSERT_TRUE(parsed.program);
    EXPECT_EQ(ir::Print(*r.program), ir::Print(*parsed.program)) << c->line;
  }
}

TEST(EncodingTest, WorkedEncodingsOfTheReference) {
  CheckCases(std::begin(kWorked), std::end(kWorked));
}

TEST(EncodingTest, EncodingsDerivedFromTheBitLayouts) {
  CheckCases(std::begin(kDerived), std::end(kDerived));
}

TEST(EncodingTest, VersionTokens) {
  for (uint32_t minor = 0; minor <= 4; ++minor) {
    Tokens got = Assemble("ps." + std::string("1.") + std::to_string(minor) + "\n");
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0], 0xFFFF0100 | minor);
    EXPECT_EQ(got[1], 0x0000FFFFu);
  }
  // The underscore spelling assembles to the same token.
  EXPECT_EQ(Assemble("ps_1_3\n"), (Tokens{0xFFFF0103, 0x0000FFFF}));
}

TEST(EncodingTest, CoissueBitIsOnTheSecondHalfOnly) {
  Tokens got = Assemble("ps.1.1\ntex t0\nadd r0.rgb, r0, r1\n+mov r0.a, t0\n");
  EXPECT_EQ(got, (Tokens{0xFFFF0101, 0x00000042, 0xB00F0000, 0x00000002, 0x80070000, 0x80E40000,
                         0x80E40001, 0x40000001, 0x80080000, 0xB0E40000, 0x0000FFFF}));
}

TEST(EncodingTest, PhaseTokenSitsBetweenThePhases) {
  Tokens got =
      Assemble("ps.1.4\ndef c0, 1, 1, 1, 1\ntexld r0, t0\nphase\ntexld r1, r0\nmov r0, r1\n");
  EXPECT_EQ(got, (Tokens{0xFFFF0104, 0x00000051, 0xA00F0000, 0x3F800000, 0x3F800000, 0x3F800000,
                         0x3F800000, 0x00000042, 0x800F0000, 0xB0E40000, 0x0000FFFD, 0x00000042,
                         0x800F0001, 0x80E40000, 0x00000001, 0x800F0000, 0x80E40001, 0x0000FFFF}));
}

TEST(EncodingTest, HexAndBinaryForms) {
  const Tokens t = {0xFFFF0101, 0x00000042, 0xB00F0000, 0x00000001,
                    0x800F0000, 0xB0E40000, 0x0000FFFF};
  EXPECT_EQ(bytecode::ToHex(t),
            "0xffff0101,\n0x00000042, 0xb00f0000,\n0x00000001, 0x800f0000, 0xb0e40000,\n"
            "0x0000ffff\n");
  const std::string bytes = bytecode::ToBytes({0xFFFF0101, 0x0000FFFF});
  EXPECT_EQ(bytes, std::string("\x01\x01\xff\xff\xff\xff\x00\x00", 8));
}

}  // namespace
}  // namespace ps1x
