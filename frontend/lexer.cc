#include "frontend/lexer.h"

#include "frontend/parser_codes.h"

namespace ps1x {
namespace {

bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}
bool IsAlpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsAlnum(char c) {
  return IsAlpha(c) || IsDigit(c);
}
char LowerAscii(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

}  // namespace

std::string ToLowerAscii(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = LowerAscii(c);
  return out;
}

Lexer::Lexer(std::string_view text, Diagnostics& diags) : text_(text), diags_(diags) {
  // A UTF-8 byte order mark at the start of the file is not part of the program.
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
}

Token Lexer::Make(TokenKind kind, uint32_t begin) const {
  return {kind, {begin, pos_}, text_.substr(begin, pos_ - begin)};
}

bool Lexer::SkipBlanks(Span& comment_span) {
  bool broke_line = false;
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\v' || c == '\f') {
      ++pos_;
    } else if (c == ';' || (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/')) {
      while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      uint32_t begin = pos_;
      size_t close = text_.find("*/", pos_ + 2);
      if (close == std::string_view::npos) {
        diags_.AddError({begin, begin + 2}, parse_codes::kUnterminatedComment,
                        "unterminated block comment; close it with '*/'");
        pos_ = static_cast<uint32_t>(text_.size());
        return broke_line;
      }
      pos_ = static_cast<uint32_t>(close + 2);
      std::string_view body = text_.substr(begin, pos_ - begin);
      if (!broke_line && body.find_first_of("\r\n") != std::string_view::npos) {
        broke_line = true;
        comment_span = {begin, pos_};
      }
    } else {
      break;
    }
  }
  return broke_line;
}

Token Lexer::LexNumber(uint32_t begin) {
  while (pos_ < text_.size() && IsDigit(text_[pos_])) ++pos_;
  if (pos_ < text_.size() && text_[pos_] == '.') {
    ++pos_;
    while (pos_ < text_.size() && IsDigit(text_[pos_])) ++pos_;
  }
  // An exponent only when digits follow, so `1e` stays a malformed number rather than
  // swallowing a following '-'.
  if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    uint32_t p = pos_ + 1;
    if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
    if (p < text_.size() && IsDigit(text_[p])) {
      pos_ = p;
      while (pos_ < text_.size() && IsDigit(text_[pos_])) ++pos_;
    }
  }
  // Glued letters, digits and dots (`f` suffix, or junk such as `1.2.3`, `7abc`) stay part of
  // the token; the parser decides whether the whole text is a number.
  while (pos_ < text_.size() && (IsAlnum(text_[pos_]) || text_[pos_] == '.')) ++pos_;
  return Make(TokenKind::kNumber, begin);
}

Token Lexer::LexIdentifier(uint32_t begin) {
  while (pos_ < text_.size() && IsAlnum(text_[pos_])) ++pos_;
  // `ps.1.4`: the dotted version spelling is one token.
  if (pos_ - begin == 2 && pos_ < text_.size() && text_[pos_] == '.') {
    char a = LowerAscii(text_[begin]);
    char b = LowerAscii(text_[begin + 1]);
    if ((a == 'p' || a == 'v') && b == 's') {
      while (pos_ < text_.size() && (IsAlnum(text_[pos_]) || text_[pos_] == '.')) ++pos_;
    }
  }
  return Make(TokenKind::kIdentifier, begin);
}

Token Lexer::Next() {
  Span comment_span;
  if (SkipBlanks(comment_span)) return {TokenKind::kNewline, comment_span, {}};
  uint32_t begin = pos_;
  if (pos_ >= text_.size()) return Make(TokenKind::kEnd, begin);
  char c = text_[pos_];
  if (c == '\r') {
    ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    return Make(TokenKind::kNewline, begin);
  }
  if (c == '\n') {
    ++pos_;
    return Make(TokenKind::kNewline, begin);
  }
  if (IsDigit(c) || (c == '.' && pos_ + 1 < text_.size() && IsDigit(text_[pos_ + 1])))
    return LexNumber(begin);
  if (IsAlpha(c)) return LexIdentifier(begin);
  ++pos_;
  switch (c) {
    case ',':
      return Make(TokenKind::kComma, begin);
    case '.':
      return Make(TokenKind::kDot, begin);
    case '+':
      return Make(TokenKind::kPlus, begin);
    case '-':
      return Make(TokenKind::kMinus, begin);
    case '#':
      return Make(TokenKind::kHash, begin);
    default:
      return Make(TokenKind::kInvalid, begin);
  }
}

}  // namespace ps1x
