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
#include "frontend/parser_internal.h"
#include "frontend/suggest.h"

namespace ps1x {
namespace parse_detail {

namespace pc = parse_codes;
using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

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

bool LooksLikeRegister(std::string_view text) {
  if (text.size() < 2 || !IsDigit(text[1])) return false;
  char c = text[0];
  return c == 'r' || c == 't' || c == 'c' || c == 'v' || c == 'R' || c == 'T' || c == 'C' ||
         c == 'V';
}

bool IsStatementWord(std::string_view text) {
  std::string lower = ToLowerAscii(text);
  if (lower.size() >= 3 && (lower[0] == 'p' || lower[0] == 'v') && lower[1] == 's' &&
      (lower[2] == '.' || lower[2] == '_'))
    return true;
  std::string_view base = std::string_view(lower).substr(0, lower.find('_'));
  return base == "def" || base == "phase" || ir::LookupMnemonic(base).has_value();
}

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

}  // namespace parse_detail

ir::Program Parse(const SourceFile& file, Diagnostics& diags) {
  return parse_detail::Parser(file, diags).Run();
}

}  // namespace ps1x
