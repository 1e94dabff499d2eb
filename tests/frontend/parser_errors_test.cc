// Parser errors: code, line and column of each diagnostic, recovery at the end of the line,
// and the full formatted text for a few representative messages.
#include <gtest/gtest.h>

#include <string>

#include "frontend/parser_codes.h"
#include "tests/frontend/test_util.h"

namespace ps1x {
namespace {

using testing::ParseText;
using testing::Positions;

struct ErrorCase {
  const char* text;
  const char* expected;  // "LINE:COL CODE\n" per diagnostic; columns counted by hand
};

class ParserErrorTest : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ParserErrorTest, ReportsAtTheOffendingToken) {
  const ErrorCase& c = GetParam();
  EXPECT_EQ(Positions(c.text), c.expected) << "input:\n" << c.text;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ParserErrorTest,
    ::testing::Values(
        // version line
        ErrorCase{"", "1:1 E1004\n"}, ErrorCase{"\n\n; only a comment\n", "1:1 E1004\n"},
        ErrorCase{"mov r0, r1\n", "1:1 E1004\n"}, ErrorCase{"ps.2.0\n", "1:1 E1005\n"},
        ErrorCase{"vs.1.1\n", "1:1 E1005\n"}, ErrorCase{"ps.1.5\n", "1:1 E1005\n"},
        ErrorCase{"ps.1\n", "1:1 E1005\n"}, ErrorCase{"ps_1_4x\n", "1:1 E1005\n"},
        ErrorCase{"ps.1.1\nps.1.1\n", "2:1 E1006\n"},
        ErrorCase{"nop\nps.1.1\n", "1:1 E1004\n2:1 E1006\n"},
        // line breaks are blanks: a statement ends where its operands do
        ErrorCase{"ps.1.1 nop\n", ""}, ErrorCase{"ps.1.1 tex t0 mov r0, t0\n", ""},
        ErrorCase{"ps.1.1\nmov r0.rgb, v0 +\nmov r0.a, v1\n", ""},
        ErrorCase{"ps.1.1\nmov r0.rgb, v0\n+\nmov r0.a, v1\n", ""},
        ErrorCase{"ps.1.1 mov r0, v0 foo r0 mov r1, v1\n", "1:19 E1024\n"},
        ErrorCase{"ps.1.1 mov r0, r999 mov r1, v1 add r0, r1\n", "1:16 E1013\n1:32 E1010\n"},
        ErrorCase{"ps.1.1\nmov r0\nmov r1, v1\n", "2:1 E1010\n"},
        ErrorCase{"ps.1.1\nmov r0, r1 2\n", "2:12 E1024\n"},
        ErrorCase{"ps.1.1\nnop\nfoo r0\n", "3:1 E1007\n"}, ErrorCase{"ps.1.1\ntex\nt0\n", ""},
        // mnemonics and instruction modifiers
        ErrorCase{"ps.1.1\nfoo r0\n", "2:1 E1007\n"},
        ErrorCase{"ps.1.1\nrcp r0, r1\n", "2:1 E1007\n"},
        ErrorCase{"ps.1.1\nmov_pp r0, r1\n", "2:4 E1008\n"},
        ErrorCase{"ps.1.1\nmov_ r0, r1\n", "2:4 E1008\n"},
        ErrorCase{"ps.1.1\nmov_x2_d2 r0, r1\n", "2:7 E1009\n"},
        ErrorCase{"ps.1.1\nmov_sat_sat r0, r1\n", "2:8 E1009\n"},
        ErrorCase{"ps.1.4\nphase_x2\n", "2:6 E1008\n"},
        ErrorCase{"ps.1.1\ndef_sat c0, 0, 0, 0, 0\n", "2:4 E1008\n"},
        // operand counts
        ErrorCase{"ps.1.1\nadd r0, r1\n", "2:1 E1010\n"},
        ErrorCase{"ps.1.1\nmov r0, r1, r2\n", "2:13 E1010\n"},
        ErrorCase{"ps.1.1\nnop r0\n", "2:5 E1010\n"}, ErrorCase{"ps.1.1\ntex\n", "2:1 E1010\n"},
        ErrorCase{"ps.1.4\nphase r0\n", "2:7 E1010\n"},
        // operands
        ErrorCase{"ps.1.1\nmov r0,\n", "2:8 E1011\n"},
        ErrorCase{"ps.1.1\nmov r0, , r1\n", "2:9 E1011\n"},
        ErrorCase{"ps.1.1\nmov oC0, r1\n", "2:5 E1012\n"},
        ErrorCase{"ps.1.1\nmov r0, s0\n", "2:9 E1012\n"},
        ErrorCase{"ps.1.1\nmov r0, rx\n", "2:9 E1012\n"},
        ErrorCase{"ps.1.1\nmov r, r1\n", "2:5 E1013\n"},
        ErrorCase{"ps.1.1\nmov r0, r256\n", "2:9 E1013\n"},
        ErrorCase{"ps.1.1\nmov r0, c99999999999999999999999999\n", "2:9 E1013\n"},
        // write masks
        ErrorCase{"ps.1.1\nmov r0.ar, r1\n", "2:7 E1014\n"},
        ErrorCase{"ps.1.1\nmov r0.rr, r1\n", "2:7 E1014\n"},
        ErrorCase{"ps.1.1\nmov r0.q, r1\n", "2:7 E1014\n"},
        ErrorCase{"ps.1.1\nmov r0.rgw, r1\n", "2:7 E1014\n"},
        ErrorCase{"ps.1.1\nmov r0.rgbar, r1\n", "2:7 E1014\n"},
        ErrorCase{"ps.1.1\nmov r0., r1\n", "2:7 E1015\n"},
        // selectors
        ErrorCase{"ps.1.1\nmov r0, r1.q\n", "2:11 E1015\n"},
        ErrorCase{"ps.1.1\nmov r0, r1.rgbar\n", "2:11 E1015\n"},
        ErrorCase{"ps.1.1\nmov r0, r1.xyb\n", "2:11 E1015\n"},
        ErrorCase{"ps.1.1\nmov r0, r1.a_bx2\n", "2:11 E1015\n"},
        ErrorCase{"ps.1.1\nmov r0, r1.1\n", "2:11 E1015\n"},
        ErrorCase{"ps.1.1\nmov r0, r1. a\n", "2:11 E1015\n"},
        // source modifiers
        ErrorCase{"ps.1.1\nmov r0, r1_abs\n", "2:11 E1016\n"},
        ErrorCase{"ps.1.1\nmov r0, r1_\n", "2:11 E1016\n"},
        ErrorCase{"ps.1.4\ntexld r0, -r1_dz\n", "2:11 E1017\n"},
        ErrorCase{"ps.1.4\ntexcrd r0.rg, -t1_dw.xyw\n", "2:15 E1017\n"},
        ErrorCase{"ps.1.1\nmov r0, 1 - r1_bx2\n", "2:15 E1017\n"},
        ErrorCase{"ps.1.1\nmov r0, 1 - -r1\n", "2:13 E1017\n"},
        ErrorCase{"ps.1.1\nmov r0, r1_bias_bx2\n", "2:11 E1017\n"},
        ErrorCase{"ps.1.1\nmov -r0, r1\n", "2:5 E1018\n"},
        ErrorCase{"ps.1.1\nmov r0_bx2, r1\n", "2:7 E1018\n"},
        ErrorCase{"ps.1.1\nmov 1 - r0, r1\n", "2:5 E1018\n"},
        ErrorCase{"ps.1.1\nmov r0, 2 - r1\n", "2:9 E1026\n"},
        ErrorCase{"ps.1.1\nmov r0, 1.0 - r1\n", "2:9 E1026\n"},
        ErrorCase{"ps.1.1\nmov r0, 1 + r1\n", "2:11 E1026\n"},
        // def (the comma after the register may be left out, with a warning)
        ErrorCase{"ps.1.1\ndef c0 1, 2, 3, 4\n", "2:7 W1027\n"},
        ErrorCase{"ps.1.1\ndef c0 -1, 2, 3, 4 mov r0, c0\n", "2:7 W1027\n"},
        ErrorCase{"ps.1.1\ndef c0 1 2 3 4\n", "2:7 W1027\n2:10 E1020\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3\nmov r0, c0\n", "2:16 E1020\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3, 1e99\n", "2:18 E1019\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3, 1.2.3\n", "2:18 E1019\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3, 0x10\n", "2:18 E1019\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3, 1e\n", "2:18 E1019\n"},
        ErrorCase{"ps.1.1\ndef r0, 1, 2, 3, 4\n", "2:5 E1020\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3\n", "2:16 E1020\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3, 4, 5\n", "2:19 E1020\n"},
        ErrorCase{"ps.1.1\ndef c0, 1, 2, 3, r0\n", "2:18 E1020\n"},
        ErrorCase{"ps.1.1\ndef c0.rgb, 1, 2, 3, 4\n", "2:7 E1020\n"},
        ErrorCase{"ps.1.1\ndef -c0, 1, 2, 3, 4\n", "2:5 E1020\n"},
        ErrorCase{"ps.1.1\ndef\n", "2:1 E1020\n"},
        ErrorCase{"ps.1.1\nnop\ndef c0, 0, 0, 0, 0\n", "3:1 E1021\n"},
        ErrorCase{"ps.1.4\nphase\ndef c0, 0, 0, 0, 0\n", "3:1 E1021\n"},
        // phase and co-issue
        ErrorCase{"ps.1.4\nphase\nphase\n", "3:1 E1022\n"},
        ErrorCase{"ps.1.1\n+mov r0, r1\n", "2:1 E1023\n"},
        ErrorCase{"ps.1.4\nnop\nphase\n+nop\n", "4:1 E1023\n"},
        ErrorCase{"ps.1.1\n+def c0, 0, 0, 0, 0\n", "2:1 E1023\n"},
        ErrorCase{"ps.1.4\nnop\n+phase\n", "3:1 E1023\n"}, ErrorCase{"+ps.1.1\n", "1:1 E1023\n"},
        // a '+' after a line with an error is not taken for the first instruction
        ErrorCase{"ps.1.1\nmov r0, r999\n+mov r0.a, r1\n", "2:9 E1013\n"},
        // end of statement, characters, comments, directives
        ErrorCase{"ps.1.1\nmov r0, r1 r2\n", "2:12 E1024\n"},
        ErrorCase{"ps.1.1\nmov r0.a, r1 +mov r0.rgb, r1\n", ""},
        ErrorCase{"ps.1.1\nmov r0.a, r1 + + +\nmov r0, r1\n", "2:16 E1007\n"},
        ErrorCase{"ps.1.1\nnop # x\nnop\n", "2:5 E1003\n"},
        ErrorCase{"ps.1.1\n#define X 1\nmov r0, v0\n", "2:1 E1003\n"},
        ErrorCase{"ps.1.1\n  #include \"a.h\"\n", "2:3 E1003\n"},
        ErrorCase{"ps.1.1\nmov r0, #\n", "2:9 E1011\n"},
        ErrorCase{"ps.1.1\n/* open\nmov r0, v0\n", "2:1 E1002\n"},
        ErrorCase{"ps.1.1\nmov r0, @r1\n", "2:9 E1001\n"}, ErrorCase{"ps.1.1\n@\n", "2:1 E1001\n"},
        ErrorCase{"ps.1.1\n123\n", "2:1 E1007\n"}));

TEST(ParserErrorsTest, NulByteIsAnError) {
  EXPECT_EQ(Positions(std::string("ps.1.1\nmov r0,\0 r1\n", 19)), "2:8 E1001\n");
}

TEST(ParserErrorsTest, RecoversAtTheNextStatementAndReportsEveryLine) {
  // One error per broken line; the valid line in between is parsed.
  const char* text =
      "ps.1.1\n"
      "mov r0, r9999\n"  // 2:9 register number out of range
      "foo r0\n"         // 3:1 unknown instruction
      "mov r0.ar, r1\n"  // 4:7 mask out of order
      "mov r0, r1\n"     // valid
      "add r0, r1\n";    // 6:1 too few operands
  EXPECT_EQ(Positions(text), "2:9 E1013\n3:1 E1007\n4:7 E1014\n6:1 E1010\n");
  testing::Parsed p = ParseText(text);
  EXPECT_EQ(p.program.instructions.size(), 1u);
}

TEST(ParserErrorsTest, FormattedMessageWithCaret) {
  testing::Parsed p = ParseText("ps.1.1\nmov r0, r1_abs\n");
  EXPECT_EQ(p.formatted,
            "t.psh:2:11: error: unknown source modifier '_abs'; the source modifiers are _bias, "
            "_bx2, _x2, _dz (_db) and _dw (_da) [E1016]\n"
            " 2 | mov r0, r1_abs\n"
            "   |           ^~~~\n");
}

TEST(ParserErrorsTest, FormattedOperandCount) {
  testing::Parsed p = ParseText("ps.1.1\nadd r0, r1\n");
  EXPECT_EQ(p.formatted,
            "t.psh:2:1: error: 'add' takes 3 operands, but 2 were given [E1010]\n"
            " 2 | add r0, r1\n"
            "   | ^~~\n");
}

TEST(ParserErrorsTest, DuplicatePhaseHasNote) {
  testing::Parsed p = ParseText("ps.1.4\nphase\nnop\nphase\n");
  ASSERT_EQ(p.diags.list().size(), 1u);
  ASSERT_EQ(p.diags.list()[0].notes.size(), 1u);
  EXPECT_EQ(p.diags.list()[0].notes[0].span.begin, 7u);  // the first `phase`
}

TEST(ParserErrorsTest, ErrorCountIsCapped) {
  std::string text = "ps.1.1\n";
  for (int i = 0; i < 500; ++i) text += "foo\n";
  testing::Parsed p = ParseText(text);
  EXPECT_EQ(p.diags.error_count(), Diagnostics::kDefaultMaxErrors);
  EXPECT_NE(p.formatted.find("too many errors"), std::string::npos);
}

TEST(ParserErrorsTest, HugeInputsStayShort) {
  // A megabyte-long identifier: one error, and the message quotes only its start.
  std::string text = "ps.1.1\n" + std::string(1 << 20, 'q') + "\n";
  testing::Parsed p = ParseText(text);
  ASSERT_EQ(p.diags.list().size(), 1u);
  EXPECT_LT(p.diags.list()[0].message.size(), 100u);
  // A megabyte of '+': one error for the line.
  testing::Parsed plus = ParseText("ps.1.1\n" + std::string(1 << 20, '+') + "\nnop\n");
  EXPECT_EQ(plus.diags.error_count(), 1u);
  EXPECT_EQ(plus.program.instructions.size(), 1u);
  // A huge def literal.
  testing::Parsed num = ParseText("ps.1.1\ndef c0, 1" + std::string(5000, '0') + ", 0, 0, 0\n");
  ASSERT_EQ(num.diags.list().size(), 1u);
  EXPECT_EQ(num.diags.list()[0].code, parse_codes::kInvalidNumber);
}

}  // namespace
}  // namespace ps1x
