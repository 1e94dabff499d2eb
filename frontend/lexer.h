// The ps.1.x lexer: turns shader text into tokens on demand (clox style: a token is a kind and
// a span into the source, no copies).
//
// Lexical rules (§6.1):
//   - `;` and `//` start a comment that runs to the end of the line; `/* ... */` is a block
//     comment (one that contains a line break counts as a line break);
//   - spaces, tabs, \v and \f separate tokens; "\n", "\r\n" and a lone "\r" end a line;
//   - identifiers are [A-Za-z_][A-Za-z0-9_]*, so `mul_x2_sat` and `r0_bx2` are one token each;
//     `ps.1.4` / `vs.1.1` (a `ps`/`vs` word directly followed by '.') is one identifier token;
//   - numbers are digits with an optional '.', fraction, exponent (`1e-3`) and `f` suffix, or
//     start with '.' and a digit (`.5`); letters glued to a number stay in the token so that
//     `1.0fx` is reported as one malformed number;
//   - `,` `.` `+` `-` `#` are single-character tokens; any other byte is a kInvalid token.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "frontend/diagnostics.h"
#include "frontend/source.h"

namespace ps1x {

enum class TokenKind : uint8_t {
  kIdentifier,
  kNumber,
  kComma,
  kDot,
  kPlus,
  kMinus,
  kHash,
  kNewline,
  kEnd,
  kInvalid,  ///< one byte that starts no token
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  Span span;
  std::string_view text;    ///< the token's bytes in the source
  bool line_start = false;  ///< first token of its line (set by the parser, which skips kNewline)
};

class Lexer {
 public:
  /// Lexes `text`; an unterminated block comment is reported to `diags`.
  Lexer(std::string_view text, Diagnostics& diags);

  /// The next token; kEnd forever once the text is exhausted.
  Token Next();

 private:
  /// Skips blanks and comments; returns true if a block comment contained a line break,
  /// with `comment_span` set to that comment.
  bool SkipBlanks(Span& comment_span);
  Token Make(TokenKind kind, uint32_t begin) const;
  Token LexNumber(uint32_t begin);
  Token LexIdentifier(uint32_t begin);

  std::string_view text_;
  Diagnostics& diags_;
  uint32_t pos_ = 0;
};

/// ASCII lower-case copy of `s` (mnemonics, modifiers and registers are case-insensitive).
std::string ToLowerAscii(std::string_view s);

}  // namespace ps1x
