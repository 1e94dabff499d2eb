#include "frontend/lexer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frontend/parser_codes.h"

namespace ps1x {
namespace {

struct Lexed {
  std::vector<Token> tokens;  // up to and including kEnd
  Diagnostics diags;
};

Lexed LexAll(std::string_view text) {
  Lexed out;
  Lexer lexer(text, out.diags);
  for (int guard = 0; guard < 10000; ++guard) {
    out.tokens.push_back(lexer.Next());
    if (out.tokens.back().kind == TokenKind::kEnd) break;
  }
  return out;
}

// Compact form: one letter per kind and the token text in brackets.
std::string Kinds(std::string_view text) {
  std::string out;
  for (const Token& t : LexAll(text).tokens) {
    switch (t.kind) {
      case TokenKind::kIdentifier:
        out += "I[" + std::string(t.text) + "]";
        break;
      case TokenKind::kNumber:
        out += "N[" + std::string(t.text) + "]";
        break;
      case TokenKind::kComma:
        out += ",";
        break;
      case TokenKind::kDot:
        out += ".";
        break;
      case TokenKind::kPlus:
        out += "+";
        break;
      case TokenKind::kMinus:
        out += "-";
        break;
      case TokenKind::kHash:
        out += "#";
        break;
      case TokenKind::kNewline:
        out += "\\n";
        break;
      case TokenKind::kEnd:
        out += "$";
        break;
      case TokenKind::kInvalid:
        out += "?";
        break;
    }
    out += ' ';
  }
  return out;
}

TEST(LexerTest, InstructionLine) {
  EXPECT_EQ(Kinds("+mul_x2_sat r0.rgb, -r1_bx2.a, 1-c0"),
            "+ I[mul_x2_sat] I[r0] . I[rgb] , - I[r1_bx2] . I[a] , N[1] - I[c0] $ ");
}

TEST(LexerTest, VersionSpellingsAreOneToken) {
  EXPECT_EQ(Kinds("ps.1.4"), "I[ps.1.4] $ ");
  EXPECT_EQ(Kinds("PS.1.1\n"), "I[PS.1.1] \\n $ ");
  EXPECT_EQ(Kinds("ps_1_3"), "I[ps_1_3] $ ");
  EXPECT_EQ(Kinds("vs.1.1"), "I[vs.1.1] $ ");
  // Only a two-letter ps/vs word takes the dots.
  EXPECT_EQ(Kinds("r0.rgb"), "I[r0] . I[rgb] $ ");
}

TEST(LexerTest, NumberForms) {
  EXPECT_EQ(Kinds("0. .5 1.0f -0.5 1024 +1"), "N[0.] N[.5] N[1.0f] - N[0.5] N[1024] + N[1] $ ");
  EXPECT_EQ(Kinds("1e-3 2.5E+2 1e5f"), "N[1e-3] N[2.5E+2] N[1e5f] $ ");
  // `1-r0`: the '-' is not an exponent sign.
  EXPECT_EQ(Kinds("1-r0"), "N[1] - I[r0] $ ");
  // Glued junk stays in the number token so the parser reports it as one number.
  EXPECT_EQ(Kinds("1.2.3 7abc"), "N[1.2.3] N[7abc] $ ");
}

TEST(LexerTest, Comments) {
  EXPECT_EQ(Kinds("mov ; comment, r0\nnop // more\n"), "I[mov] \\n I[nop] \\n $ ");
  EXPECT_EQ(Kinds("mov /* a */ r0"), "I[mov] I[r0] $ ");
  // A block comment with a line break ends the line like a newline does.
  EXPECT_EQ(Kinds("mov /* a\n b */ r0"), "I[mov] \\n I[r0] $ ");
  EXPECT_EQ(Kinds("a / b"), "I[a] ? I[b] $ ");
}

TEST(LexerTest, UnterminatedBlockComment) {
  Lexed l = LexAll("nop /* never closed\nmov r0, r1");
  ASSERT_EQ(l.diags.list().size(), 1u);
  EXPECT_EQ(l.diags.list()[0].code, parse_codes::kUnterminatedComment);
  EXPECT_EQ(l.diags.list()[0].span.begin, 4u);
  ASSERT_EQ(l.tokens.size(), 2u);  // nop, end
}

TEST(LexerTest, LineEndings) {
  EXPECT_EQ(Kinds("a\r\nb\rc\nd"), "I[a] \\n I[b] \\n I[c] \\n I[d] $ ");
  Lexed l = LexAll("a\r\nb");
  EXPECT_EQ(l.tokens[1].span.begin, 1u);
  EXPECT_EQ(l.tokens[1].span.end, 3u);  // "\r\n" is one token
}

TEST(LexerTest, SpansAreByteOffsets) {
  Lexed l = LexAll("  mov\tr0, r1");
  ASSERT_GE(l.tokens.size(), 5u);
  EXPECT_EQ(l.tokens[0].span.begin, 2u);
  EXPECT_EQ(l.tokens[0].span.end, 5u);
  EXPECT_EQ(l.tokens[1].span.begin, 6u);
  EXPECT_EQ(l.tokens[2].span.begin, 8u);  // ','
  EXPECT_EQ(l.tokens[3].span.begin, 10u);
}

TEST(LexerTest, BadBytesAreSingleInvalidTokens) {
  std::string text("a\0@\xff#", 5);
  EXPECT_EQ(Kinds(text), "I[a] ? ? ? # $ ");
}

TEST(LexerTest, EndIsSticky) {
  Diagnostics d;
  Lexer lexer("", d);
  EXPECT_EQ(lexer.Next().kind, TokenKind::kEnd);
  EXPECT_EQ(lexer.Next().kind, TokenKind::kEnd);
}

TEST(LexerTest, ToLowerAscii) {
  EXPECT_EQ(ToLowerAscii("MuL_X2_Sat R0"), "mul_x2_sat r0");
  EXPECT_EQ(ToLowerAscii("\xc3\x84"), "\xc3\x84");  // non-ASCII bytes unchanged
}

}  // namespace
}  // namespace ps1x
