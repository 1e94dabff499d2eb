#include "frontend/parser.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/lexer.h"
#include "frontend/parser_codes.h"
#include "frontend/suggest.h"

namespace ps1x {
namespace {

namespace pc = parse_codes;
using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}

// Quotes user text for a message, cut short so a megabyte-long token stays a short line.
std::string Quote(std::string_view s) {
  constexpr size_t kMax = 32;
  if (s.size() > kMax) return "'" + std::string(s.substr(0, kMax)) + "...'";
  return "'" + std::string(s) + "'";
}

// How a token is named in "expected X, found Y" messages.
std::string Describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::kNewline:
      return "end of line";
    case TokenKind::kEnd:
      return "end of file";
    case TokenKind::kInvalid: {
      auto u = static_cast<unsigned char>(t.text[0]);
      if (u >= 0x21 && u < 0x7f) return "unexpected character " + Quote(t.text);
      char buf[32];
      std::snprintf(buf, sizeof buf, "unexpected byte 0x%02x", u);
      return buf;
    }
    default:
      return Quote(t.text);
  }
}

// Whether an identifier is spelled like a register (r#, t#, c#, v#, any case), so that one at
// the start of a line is still read as an operand of the instruction before it.
bool LooksLikeRegister(std::string_view text) {
  if (text.size() < 2 || !IsDigit(text[1])) return false;
  char c = text[0];
  return c == 'r' || c == 't' || c == 'c' || c == 'v' || c == 'R' || c == 'T' || c == 'C' ||
         c == 'V';
}

// Whether an identifier names a statement: an instruction mnemonic (with or without
// modifiers), `def`, `phase` or a version spelling.
bool IsStatementWord(std::string_view text) {
  std::string lower = ToLowerAscii(text);
  if (lower.size() >= 3 && (lower[0] == 'p' || lower[0] == 'v') && lower[1] == 's' &&
      (lower[2] == '.' || lower[2] == '_'))
    return true;
  std::string_view base = std::string_view(lower).substr(0, lower.find('_'));
  return base == "def" || base == "phase" || ir::LookupMnemonic(base).has_value();
}

Span Join(Span a, Span b) {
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

// Component index of a mask/selector letter and the letter set it belongs to (0 = rgba,
// 1 = xyzw), or nullopt.
struct Letter {
  int component;
  int set;
};
std::optional<Letter> ReadLetter(char c) {
  switch (c) {
    case 'r':
      return Letter{0, 0};
    case 'g':
      return Letter{1, 0};
    case 'b':
      return Letter{2, 0};
    case 'a':
      return Letter{3, 0};
    case 'x':
      return Letter{0, 1};
    case 'y':
      return Letter{1, 1};
    case 'z':
      return Letter{2, 1};
    case 'w':
      return Letter{3, 1};
    default:
      return std::nullopt;
  }
}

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
  bool ParseInstruction(const Token& tok, const std::string& lower, Opcode op, bool coissue,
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

ir::Program Parser::Run() {
  if (Peek().kind == TokenKind::kEnd) {
    Error({0, 0}, pc::kMissingVersion,
          "the shader is empty; it must start with a version line such as 'ps.1.1'");
    return std::move(program_);
  }
  while (Peek().kind != TokenKind::kEnd && !diags_.TooManyErrors()) {
    if (!ParseStatement()) Resynchronize();
  }
  return std::move(program_);
}

bool Parser::ExpectStatementEnd() {
  // A token first on its line is read as the next statement, so that one that starts none is
  // reported as such ("expected an instruction").
  if (AtStatementEnd() || Peek().line_start) return true;
  const Token& t = Peek();
  if (t.kind == TokenKind::kInvalid)
    Error(t.span, pc::kUnexpectedCharacter, Describe(t));
  else
    Error(t.span, pc::kExpectedEndOfLine,
          "expected the next instruction after a complete statement, found " + Describe(t));
  return false;
}

void Parser::NoteStatementSeen(Span span) {
  if (have_version_) return;
  // Every statement needs a version line in front of it; report once and carry on as
  // ps.1.1 so the rest of the file is still checked.
  Error(span, pc::kMissingVersion,
        "expected a version line such as 'ps.1.1' before the first statement");
  have_version_ = true;
  assumed_version_ = true;
}

bool Parser::ParseStatement() {
  Token start = Peek();
  if (start.kind == TokenKind::kHash) {
    // Directives are the preprocessor's (frontend/preprocess.h); a '#' that reaches the
    // parser is one the preprocessor did not see as a directive. Skip the rest of its line.
    Error(start.span, pc::kPreprocessorDirective,
          start.line_start ? "preprocessor directives are not read here; compile the shader "
                             "through the front end, which runs the preprocessor first"
                           : "'#' starts a preprocessor directive only at the start of a line");
    Advance();
    while (!Peek().line_start && Peek().kind != TokenKind::kEnd) Advance();
    return false;
  }
  bool coissue = false;
  Span plus_span;
  if (start.kind == TokenKind::kPlus) {
    coissue = true;
    plus_span = Advance().span;
  }
  Token tok = Peek();
  if (tok.kind != TokenKind::kIdentifier) {
    if (coissue && tok.kind == TokenKind::kPlus) {
      // A run of '+' is one mistake.
      while (Peek().kind == TokenKind::kPlus) Advance();
      Error(tok.span, pc::kUnknownInstruction, "expected an instruction after '+'");
      return false;
    }
    if (tok.kind == TokenKind::kInvalid)
      Error(tok.span, pc::kUnexpectedCharacter, Describe(tok));
    else
      Error(tok.span, pc::kUnknownInstruction, "expected an instruction, found " + Describe(tok));
    return false;
  }
  Advance();
  std::string lower = ToLowerAscii(tok.text);
  if (lower.size() >= 3 && (lower[0] == 'p' || lower[0] == 'v') && lower[1] == 's' &&
      (lower[2] == '.' || lower[2] == '_'))
    return ParseVersion(tok, coissue, plus_span);

  NoteStatementSeen(coissue ? plus_span : tok.span);
  std::string_view base = std::string_view(lower).substr(0, lower.find('_'));
  if (base == "def") return ParseDef(tok, lower, coissue, plus_span);
  if (base == "phase") return ParsePhase(tok, lower, coissue, plus_span);
  std::optional<Opcode> op = ir::LookupMnemonic(base);
  if (!op) {
    Error({tok.span.begin, tok.span.begin + static_cast<uint32_t>(base.size())},
          pc::kUnknownInstruction,
          "unknown instruction " + Quote(base) + DidYouMean(NearestMnemonic(base)));
    return false;
  }
  return ParseInstruction(tok, lower, *op, coissue, coissue ? plus_span : tok.span);
}

bool Parser::ParseVersion(const Token& tok, bool coissue, Span plus_span) {
  std::string lower = ToLowerAscii(tok.text);
  if (coissue) {
    Error(plus_span, pc::kMisplacedCoissue, "a version line cannot be co-issued");
    return false;
  }
  if (have_version_) {
    if (assumed_version_) {
      Error(tok.span, pc::kDuplicateVersion,
            "the version line must be the first statement of the shader");
    } else {
      Error(tok.span, pc::kDuplicateVersion, "duplicate version line")
          .notes.push_back({program_.version_span, "the version is first declared here"});
    }
    return false;
  }
  have_version_ = true;
  program_.version_span = tok.span;
  // ps.M.m or ps_M_m with one-digit numbers.
  bool well_formed =
      lower.size() == 6 && lower[2] == lower[4] && IsDigit(lower[3]) && IsDigit(lower[5]);
  if (lower[0] == 'v') {
    Error(tok.span, pc::kUnsupportedVersion,
          "vertex shaders are not supported; ps1x compiles pixel shaders ps.1.0 to ps.1.4");
    return false;
  }
  if (!well_formed || lower[3] != '1' || lower[5] > '4') {
    Error(tok.span, pc::kUnsupportedVersion,
          "unsupported version " + Quote(tok.text) +
              "; ps1x accepts ps.1.0 to ps.1.4 (or "
              "ps_1_0 to ps_1_4)");
    return false;
  }
  program_.version.major = 1;
  program_.version.minor = static_cast<uint8_t>(lower[5] - '0');
  return ExpectStatementEnd();
}

bool Parser::ParseDef(const Token& tok, std::string_view lower, bool coissue, Span plus_span) {
  Span mnemonic{tok.span.begin, tok.span.begin + 3};
  if (coissue) {
    Error(plus_span, pc::kMisplacedCoissue, "'def' cannot be co-issued");
    return false;
  }
  if (lower.size() > 3) {
    Error({mnemonic.end, tok.span.end}, pc::kUnknownInstructionModifier,
          "'def' takes no instruction modifiers");
    return false;
  }
  if (have_instruction_) {
    Error(mnemonic, pc::kMisplacedDef, "'def' must come before every instruction and 'phase'")
        .notes.push_back({first_instruction_span_, "the first instruction is here"});
    return false;
  }
  ir::Constant def;
  RawOperand reg;
  if (AtStatementEnd()) {
    Error(mnemonic, pc::kInvalidDef, "'def' takes a constant register and 4 numbers");
    return false;
  }
  if (!ParseRawOperand(reg)) return false;
  if (reg.reg.file != RegFile::kConst || reg.negate || reg.complement || reg.has_suffix) {
    Error(reg.span, pc::kInvalidDef, "'def' defines a constant register such as 'c0'");
    return false;
  }
  if (reg.has_letters) {
    ir::DstOperand d;
    if (!ToDst(reg, d)) return false;
    if (d.mask != ir::kMaskAll) {
      Error(reg.letters_span, pc::kInvalidDef,
            "'def' writes all four components of a constant; "
            "remove the write mask");
      return false;
    }
  }
  def.index = reg.reg.index;
  for (int i = 0; i < 4; ++i) {
    if (i == 0 && (Peek().kind == TokenKind::kNumber || Peek().kind == TokenKind::kMinus)) {
      // `def c0 1, 0, 0, 1`: Microsoft's assembler reads it (docs/assembler-syntax.md).
      diags_.AddWarning({last_end_, last_end_}, pc::kDefWithoutComma,
                        "missing ',' after the register in 'def'; write 'def c#, x, y, z, w'");
    } else if (Peek().kind != TokenKind::kComma) {
      Error(AtStatementEnd() ? Span{last_end_, last_end_} : Peek().span, pc::kInvalidDef,
            "'def' takes a constant register and 4 numbers, found " + Describe(Peek()));
      return false;
    } else {
      Advance();
    }
    bool negative = false;
    if (Peek().kind == TokenKind::kMinus || Peek().kind == TokenKind::kPlus) {
      negative = Peek().kind == TokenKind::kMinus;
      Advance();
    }
    if (Peek().kind != TokenKind::kNumber) {
      Error(Peek().span, pc::kInvalidDef, "expected a number, found " + Describe(Peek()));
      return false;
    }
    Token num = Advance();
    std::optional<float> v = ParseNumber(negative, num);
    if (!v) return false;
    def.value[i] = *v;
  }
  if (Peek().kind == TokenKind::kComma) {
    Error(Peek().span, pc::kInvalidDef, "'def' takes exactly 4 numbers");
    return false;
  }
  def.span = {tok.span.begin, last_end_};
  program_.defs.push_back(def);
  return ExpectStatementEnd();
}

std::optional<float> Parser::ParseNumber(bool negative, const Token& tok) {
  std::string_view s = tok.text;
  if (!s.empty() && (s.back() == 'f' || s.back() == 'F')) s.remove_suffix(1);
  bool ok = !s.empty();
  for (char c : s)
    if (!(IsDigit(c) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-')) ok = false;
  float value = 0;
  if (ok) {
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range) {
      Error(tok.span, pc::kInvalidNumber,
            "number " + Quote(tok.text) + " is out of the range of a 32-bit float");
      return std::nullopt;
    }
    ok = ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(value);
  }
  if (!ok) {
    Error(tok.span, pc::kInvalidNumber,
          "invalid number " + Quote(tok.text) +
              "; write a decimal such as '0.5', '.5', '1', "
              "'1.0f' or '1e-3'");
    return std::nullopt;
  }
  return negative ? -value : value;
}

bool Parser::ParsePhase(const Token& tok, std::string_view lower, bool coissue, Span plus_span) {
  if (coissue) {
    Error(plus_span, pc::kMisplacedCoissue, "'phase' cannot be co-issued");
    return false;
  }
  if (lower.size() > 5) {
    Error({tok.span.begin + 5, tok.span.end}, pc::kUnknownInstructionModifier,
          "'phase' takes no instruction modifiers");
    return false;
  }
  if (program_.phase_index >= 0) {
    Error(tok.span, pc::kDuplicatePhase, "a shader has at most one 'phase' marker")
        .notes.push_back({program_.phase_span, "the first 'phase' is here"});
    return false;
  }
  if (!AtStatementEnd()) {
    Error(Peek().span, pc::kOperandCount, "'phase' takes no operands");
    return false;
  }
  previous_ = Previous::kPhase;
  program_.phase_index = static_cast<int>(program_.instructions.size());
  program_.phase_span = tok.span;
  if (!have_instruction_) first_instruction_span_ = tok.span;
  have_instruction_ = true;
  return ExpectStatementEnd();
}

bool Parser::ParseInstructionModifiers(const Token& tok, std::string_view lower, size_t first_mod,
                                       ir::Instruction& inst) {
  bool have_shift = false;
  Span shift_span;
  Span sat_span;
  size_t pos = first_mod;
  while (pos < lower.size()) {
    // lower[pos] is '_'
    size_t end = lower.find('_', pos + 1);
    if (end == std::string_view::npos) end = lower.size();
    std::string_view mod = lower.substr(pos + 1, end - pos - 1);
    Span span{tok.span.begin + static_cast<uint32_t>(pos),
              tok.span.begin + static_cast<uint32_t>(end)};
    int8_t shift = 0;
    if (mod == "x2")
      shift = 1;
    else if (mod == "x4")
      shift = 2;
    else if (mod == "x8")
      shift = 3;
    else if (mod == "d2")
      shift = -1;
    else if (mod == "d4")
      shift = -2;
    else if (mod == "d8")
      shift = -3;
    if (shift != 0) {
      if (have_shift) {
        Error(span, pc::kDuplicateInstructionModifier,
              "an instruction takes at most one result shift (_x2, _x4, _x8, _d2, _d4, _d8)")
            .notes.push_back({shift_span, "the first shift is here"});
        return false;
      }
      have_shift = true;
      shift_span = span;
      inst.shift = shift;
    } else if (mod == "sat") {
      if (inst.saturate) {
        Error(span, pc::kDuplicateInstructionModifier, "'_sat' is given twice")
            .notes.push_back({sat_span, "the first '_sat' is here"});
        return false;
      }
      inst.saturate = true;
      sat_span = span;
    } else if (mod.empty()) {
      Error(span, pc::kUnknownInstructionModifier,
            "expected an instruction modifier after '_' (_x2, _x4, _x8, _d2, _d4, _d8, _sat)");
      return false;
    } else {
      std::string hint = mod == "pp" || mod == "centroid"
                             ? "; '_" + std::string(mod) + "' exists only in ps.2.0 and later"
                             : "; the modifiers are _x2, _x4, _x8, _d2, _d4, _d8 and _sat";
      Error(span, pc::kUnknownInstructionModifier,
            "unknown instruction modifier " + Quote("_" + std::string(mod)) + hint);
      return false;
    }
    pos = end;
  }
  return true;
}

bool Parser::ParseInstruction(const Token& tok, const std::string& lower, Opcode op, bool coissue,
                              Span start) {
  const ir::OpcodeInfo& info = ir::Info(op);
  ir::Instruction inst;
  inst.op = op;
  inst.coissue = coissue;
  inst.mnemonic_span = tok.span;
  Previous previous = previous_;
  previous_ = Previous::kInstruction;
  if (!ParseInstructionModifiers(tok, lower, info.mnemonic.size(), inst)) return false;

  if (coissue && previous == Previous::kNone) {
    Error(start, pc::kMisplacedCoissue,
          "the first instruction cannot be co-issued; '+' pairs an instruction with the one "
          "before it");
    return false;
  }
  if (coissue && previous == Previous::kPhase) {
    Error(start, pc::kMisplacedCoissue,
          "the first instruction after 'phase' cannot be co-issued with one before the marker");
    return false;
  }

  std::vector<RawOperand> operands;
  size_t given = 0;
  if (!ParseOperandList(operands, given)) return false;
  size_t expected = (info.has_dst ? 1u : 0u) + info.num_src;
  if (given != expected) {
    std::string what = expected == 0   ? "no operands"
                       : expected == 1 ? "1 operand"
                                       : std::to_string(expected) + " operands";
    Span span = operands.size() > expected ? operands[expected].span : tok.span;
    Error(span, pc::kOperandCount,
          Quote(info.mnemonic) + " takes " + what + ", but " + std::to_string(given) +
              (given == 1 ? " was" : " were") + " given");
    return false;
  }
  size_t next = 0;
  if (info.has_dst) {
    inst.has_dst = true;
    if (!ToDst(operands[next++], inst.dst)) return false;
  }
  inst.num_src = info.num_src;
  for (int i = 0; i < info.num_src; ++i)
    if (!ToSrc(operands[next++], inst.src[i])) return false;
  inst.span = {start.begin, last_end_};
  if (!have_instruction_) first_instruction_span_ = inst.span;
  have_instruction_ = true;
  program_.instructions.push_back(inst);
  return ExpectStatementEnd();
}

bool Parser::ParseOperandList(std::vector<RawOperand>& out, size_t& given) {
  if (AtStatementEnd()) return true;
  while (true) {
    RawOperand op;
    if (!ParseRawOperand(op)) return false;
    ++given;
    // No instruction has more than 4 operands: a runaway list is counted, not kept.
    if (out.size() <= ir::kMaxSources + 1) out.push_back(op);
    if (Peek().kind == TokenKind::kComma) {
      Advance();
      continue;
    }
    if (AtStatementEnd()) return true;
    if (Peek().kind == TokenKind::kInvalid) {
      Error(Peek().span, pc::kUnexpectedCharacter, Describe(Peek()));
      return false;
    }
    Error(Peek().span, pc::kExpectedEndOfLine,
          "expected ',' or the next instruction after an operand, found " + Describe(Peek()));
    return false;
  }
}

bool Parser::ParseRawOperand(RawOperand& out) {
  Token first = Peek();
  if (first.kind == TokenKind::kMinus) {
    out.negate = true;
    out.prefix_span = Advance().span;
  } else if (first.kind == TokenKind::kNumber) {
    Token one = Advance();
    if (one.text != "1") {
      Error(one.span, pc::kInvalidComplement,
            "expected a register, found the number " + Quote(one.text) +
                "; the only modifier with a number is the complement '1 - r'");
      return false;
    }
    if (Peek().kind != TokenKind::kMinus) {
      Error(Peek().span, pc::kInvalidComplement,
            "expected '-' after '1' in the complement modifier '1 - r', found " + Describe(Peek()));
      return false;
    }
    out.complement = true;
    out.prefix_span = {one.span.begin, Advance().span.end};
    if (Peek().kind == TokenKind::kMinus) {
      Error(Peek().span, pc::kInvalidModifierCombination,
            "the complement '1 - r' cannot be combined with negation");
      return false;
    }
  }
  Token tok = Peek();
  if (tok.kind != TokenKind::kIdentifier) {
    if (tok.kind == TokenKind::kInvalid)
      Error(tok.span, pc::kUnexpectedCharacter, Describe(tok));
    else
      Error(tok.kind == TokenKind::kEnd ? Span{last_end_, last_end_} : tok.span,
            pc::kExpectedOperand, "expected a register, found " + Describe(tok));
    return false;
  }
  Advance();
  if (!ParseRegisterToken(tok, out)) return false;
  Span end = tok.span;
  if (Peek().kind == TokenKind::kDot) {
    Token dot = Advance();
    Token letters = Peek();
    if (letters.kind != TokenKind::kIdentifier || letters.span.begin != dot.span.end) {
      Error(dot.span, pc::kInvalidSelector,
            "expected component letters (r, g, b, a or x, y, z, w) after '.'");
      return false;
    }
    Advance();
    out.has_letters = true;
    out.letters = letters.text;
    out.letters_span = Join(dot.span, letters.span);
    end = letters.span;
  } else if (Peek().kind == TokenKind::kNumber && Peek().text[0] == '.') {
    Error(Peek().span, pc::kInvalidSelector,
          "invalid component letters " + Quote(Peek().text.substr(1)) +
              "; use r, g, b, a or x, y, z, w");
    return false;
  }
  out.span = {first.kind == TokenKind::kMinus || first.kind == TokenKind::kNumber ? first.span.begin
                                                                                  : tok.span.begin,
              end.end};
  return true;
}

bool Parser::ParseRegisterToken(const Token& tok, RawOperand& out) {
  std::string_view text = tok.text;
  size_t underscore = text.find('_');
  std::string_view name = text.substr(0, underscore);
  if (underscore != std::string_view::npos) {
    out.has_suffix = true;
    out.suffix = text.substr(underscore + 1);
    out.suffix_span = {tok.span.begin + static_cast<uint32_t>(underscore), tok.span.end};
  }
  Span name_span{tok.span.begin, tok.span.begin + static_cast<uint32_t>(name.size())};
  char kind = name.empty() ? '\0' : ToLowerAscii(name.substr(0, 1))[0];
  std::string_view digits = name.empty() ? name : name.substr(1);
  bool all_digits = true;
  for (char c : digits)
    if (!IsDigit(c)) all_digits = false;
  RegFile file = RegFile::kTemp;
  switch (kind) {
    case 'r':
      file = RegFile::kTemp;
      break;
    case 'v':
      file = RegFile::kInput;
      break;
    case 'c':
      file = RegFile::kConst;
      break;
    case 't':
      file = RegFile::kTexture;
      break;
    default:
      all_digits = false;
      break;
  }
  if (!all_digits) {
    Error(
        name_span, pc::kUnknownRegister,
        "unknown register " + Quote(name) +
            (NearestRegister(ToLowerAscii(name)) ? DidYouMean(NearestRegister(ToLowerAscii(name)))
                                                 : "; ps.1.x has the registers r#, t#, c# and v#"));
    return false;
  }
  if (digits.empty()) {
    Error(name_span, pc::kRegisterIndex,
          "expected a register number after " + Quote(name.substr(0, 1)));
    return false;
  }
  // Compare as text first so an absurdly long number cannot overflow.
  size_t nonzero = digits.find_first_not_of('0');
  std::string_view significant = nonzero == std::string_view::npos ? "0" : digits.substr(nonzero);
  unsigned index = 0;
  if (significant.size() <= 3)
    for (char c : significant) index = index * 10 + static_cast<unsigned>(c - '0');
  if (significant.size() > 3 || index > 255) {
    Error(name_span, pc::kRegisterIndex,
          "register number " + Quote(significant) + " is out of range");
    return false;
  }
  out.reg = {file, static_cast<uint8_t>(index)};
  return true;
}

bool Parser::ToDst(const RawOperand& raw, ir::DstOperand& dst) {
  dst.reg = raw.reg;
  dst.span = raw.span;
  if (raw.negate || raw.complement) {
    Error(raw.prefix_span, pc::kModifierOnDestination,
          "a destination register takes no source modifier");
    return false;
  }
  if (raw.has_suffix) {
    Error(raw.suffix_span, pc::kModifierOnDestination,
          "a destination register takes no source modifier; instruction modifiers go on the "
          "mnemonic, as in 'mul_x2'");
    return false;
  }
  if (!raw.has_letters) {
    dst.mask = ir::kMaskAll;
    return true;
  }
  std::string letters = ToLowerAscii(raw.letters);
  auto bad = [&](std::string why) {
    Error(raw.letters_span, pc::kInvalidWriteMask,
          "invalid write mask " + Quote("." + std::string(raw.letters)) + "; " + why);
    return false;
  };
  if (letters.size() > 4) return bad("a mask has at most 4 components");
  ir::WriteMask mask = 0;
  int set = -1;
  int last = -1;
  for (char c : letters) {
    std::optional<Letter> l = ReadLetter(c);
    if (!l) return bad("use the letters r, g, b, a or x, y, z, w");
    if (set >= 0 && l->set != set) return bad("do not mix rgba and xyzw letters");
    set = l->set;
    if (l->component <= last)
      return bad("components must appear once each, in r, g, b, a (x, y, z, w) order");
    last = l->component;
    mask = static_cast<ir::WriteMask>(mask | (1u << l->component));
  }
  dst.mask = mask;
  return true;
}

bool Parser::ToSrc(const RawOperand& raw, ir::SrcOperand& src) {
  src.reg = raw.reg;
  src.span = raw.span;
  std::string suffix = ToLowerAscii(raw.suffix);
  SrcMod mod = SrcMod::kNone;
  if (raw.has_suffix) {
    if (suffix.find('_') != std::string::npos) {
      Error(raw.suffix_span, pc::kInvalidModifierCombination,
            "a source takes at most one modifier suffix");
      return false;
    }
    if (suffix == "bias")
      mod = SrcMod::kBias;
    else if (suffix == "bx2")
      mod = SrcMod::kBx2;
    else if (suffix == "x2")
      mod = SrcMod::kX2;
    else if (suffix == "dz" || suffix == "db")
      mod = SrcMod::kDz;
    else if (suffix == "dw" || suffix == "da")
      mod = SrcMod::kDw;
    else {
      Error(raw.suffix_span, pc::kUnknownSourceModifier,
            "unknown source modifier " + Quote("_" + std::string(raw.suffix)) +
                "; the source modifiers are _bias, _bx2, _x2, _dz (_db) and _dw (_da)");
      return false;
    }
  }
  if (raw.complement && mod != SrcMod::kNone) {
    Error(raw.suffix_span, pc::kInvalidModifierCombination,
          "the complement '1 - r' cannot be combined with another modifier");
    return false;
  }
  if (raw.negate) {
    switch (mod) {
      case SrcMod::kNone:
        mod = SrcMod::kNeg;
        break;
      case SrcMod::kBias:
        mod = SrcMod::kBiasNeg;
        break;
      case SrcMod::kBx2:
        mod = SrcMod::kBx2Neg;
        break;
      case SrcMod::kX2:
        mod = SrcMod::kX2Neg;
        break;
      default:
        Error(raw.prefix_span, pc::kInvalidModifierCombination,
              "the projective divides _dz and _dw cannot be negated");
        return false;
    }
  }
  if (raw.complement) mod = SrcMod::kComp;
  src.mod = mod;
  if (!raw.has_letters) {
    src.swizzle = ir::kSwizzleIdentity;
    return true;
  }
  std::string letters = ToLowerAscii(raw.letters);
  auto bad = [&](std::string why) {
    Error(raw.letters_span, pc::kInvalidSelector,
          "invalid selector " + Quote("." + std::string(raw.letters)) + "; " + why);
    return false;
  };
  if (letters.find('_') != std::string::npos)
    return bad("a source modifier goes before the selector, as in 'r0_bx2.a'");
  if (letters.size() > 4) return bad("a selector has at most 4 components");
  int set = -1;
  int comps[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < letters.size(); ++i) {
    std::optional<Letter> l = ReadLetter(letters[i]);
    if (!l) return bad("use the letters r, g, b, a or x, y, z, w");
    if (set >= 0 && l->set != set) return bad("do not mix rgba and xyzw letters");
    set = l->set;
    comps[i] = l->component;
  }
  // A short selector repeats its last letter (`.a` = .aaaa, `.xyz` = .xyzz), as D3D does.
  ir::Swizzle swz = 0;
  for (size_t ch = 0; ch < 4; ++ch) {
    int c = comps[ch < letters.size() ? ch : letters.size() - 1];
    swz = static_cast<ir::Swizzle>(swz | (c << (2 * ch)));
  }
  src.swizzle = swz;
  return true;
}

}  // namespace

ir::Program Parse(const SourceFile& file, Diagnostics& diags) {
  return Parser(file, diags).Run();
}

}  // namespace ps1x
