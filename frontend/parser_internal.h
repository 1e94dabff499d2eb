// The parser's state and the helpers shared by its two halves: statements (parser.cc: the
// version line, def, phase, instructions and their modifiers) and operands
// (parser_operands.cc: registers, source and destination modifiers, masks and selectors).
// Internal to the front end; the interface is parser.h.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/lexer.h"
#include "frontend/source.h"

namespace ps1x::parse_detail {

inline bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}

// Quotes user text for a message, cut short so a megabyte-long token stays a short line.
std::string Quote(std::string_view s);

// How a token is named in "expected X, found Y" messages.
std::string Describe(const Token& t);

// Whether an identifier is spelled like a register (r#, t#, c#, v#, any case), so that one at
// the start of a line is still read as an operand of the instruction before it.
bool LooksLikeRegister(std::string_view text);

// Whether an identifier names a statement: an instruction mnemonic (with or without
// modifiers), `def`, `phase` or a version spelling.
bool IsStatementWord(std::string_view text);

inline Span Join(Span a, Span b) {
  return {a.begin, b.end > a.end ? b.end : a.end};
}

// One operand as written, before it is read as a destination or a source:
//   ['-' | '1' '-'] register ['_' suffix] ['.' letters]
struct RawOperand {
  Span span;
  bool negate = false;
  bool complement = false;
  Span prefix_span;  // the '-' or the "1 -"
  ir::Register reg;
  bool has_suffix = false;  // the register token has a '_'
  std::string_view suffix;  // after the first '_' of the register token
  Span suffix_span;         // includes the '_'
  bool has_letters = false;
  std::string_view letters;
  Span letters_span;  // includes the '.'
};

class Parser {
 public:
  Parser(const SourceFile& file, Diagnostics& diags) : diags_(diags), lexer_(file.text(), diags) {
    next_ = Fetch();
    next_.line_start = true;
    after_ = Fetch();
  }

  ir::Program Run();

 private:
  const Token& Peek() const { return next_; }
  // Line breaks are blanks (the native assembler separates statements by operand counts); a
  // token only remembers whether it is the first of its line, which guides error recovery.
  Token Fetch() {
    Token t = lexer_.Next();
    bool line_start = false;
    while (t.kind == TokenKind::kNewline) {
      line_start = true;
      t = lexer_.Next();
    }
    t.line_start = line_start;
    return t;
  }
  Token Advance() {
    Token t = next_;
    last_end_ = t.span.end;
    next_ = after_;
    after_ = Fetch();
    return t;
  }
  // A token that begins a statement: '+', '#', a statement word, the end of the text, or an
  // identifier first on its line that is not spelled like a register (an unknown mnemonic).
  bool IsStatementStart(const Token& t) const {
    switch (t.kind) {
      case TokenKind::kPlus:
      case TokenKind::kHash:
      case TokenKind::kEnd:
        return true;
      case TokenKind::kIdentifier:
        return IsStatementWord(t.text) || (t.line_start && !LooksLikeRegister(t.text));
      default:
        return false;
    }
  }
  bool AtStatementEnd() const { return IsStatementStart(Peek()); }
  // After an error: skip to the next token that begins a statement; there a '+' counts only
  // when an instruction follows it (`1 + r0` is a broken operand, not a co-issue), and a '#'
  // only first on its line.
  void Resynchronize() {
    while (!IsStatementStart(Peek()) ||
           (Peek().kind == TokenKind::kPlus &&
            !(after_.kind == TokenKind::kIdentifier && IsStatementWord(after_.text))) ||
           (Peek().kind == TokenKind::kHash && !Peek().line_start))
      Advance();
  }
  Diagnostic& Error(Span span, uint16_t code, std::string message) {
    return diags_.AddError(span, code, std::move(message));
  }
  bool ExpectStatementEnd();

  bool ParseStatement();
  bool ParseVersion(const Token& tok, bool coissue, Span plus_span);
  bool ParseDef(const Token& tok, std::string_view lower, bool coissue, Span plus_span);
  bool ParsePhase(const Token& tok, std::string_view lower, bool coissue, Span plus_span);
  bool ParseInstruction(const Token& tok, const std::string& lower, ir::Opcode op, bool coissue,
                        Span start);
  bool ParseInstructionModifiers(const Token& tok, std::string_view lower, size_t first_mod,
                                 ir::Instruction& inst);
  bool ParseOperandList(std::vector<RawOperand>& out, size_t& given);
  bool ParseRawOperand(RawOperand& out);
  bool ParseRegisterToken(const Token& tok, RawOperand& out);
  bool ToDst(const RawOperand& raw, ir::DstOperand& dst);
  bool ToSrc(const RawOperand& raw, ir::SrcOperand& src);
  std::optional<float> ParseNumber(bool negative, const Token& tok);
  void NoteStatementSeen(Span span);

  Diagnostics& diags_;
  Lexer lexer_;
  Token next_;
  Token after_;            // the token after next_
  uint32_t last_end_ = 0;  // end of the last token read

  ir::Program program_;
  bool have_version_ = false;      // a version line was read
  bool assumed_version_ = false;   // the first statement was not a version line
  bool have_instruction_ = false;  // an instruction or `phase` was read (no `def` after)
  // The kind of the previous instruction statement, even one with errors, so that a broken
  // line does not make the next `+` look like the first instruction.
  enum class Previous { kNone, kInstruction, kPhase } previous_ = Previous::kNone;
  Span first_instruction_span_;
};

}  // namespace ps1x::parse_detail
