// The operand half of the parser (parser_internal.h): registers, source and destination
// modifiers, write masks and source selectors.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/parser_codes.h"
#include "frontend/parser_internal.h"
#include "frontend/suggest.h"
#include "frontend/support/check.h"

namespace ps1x::parse_detail {

namespace pc = parse_codes;
using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

namespace {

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

}  // namespace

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
      case SrcMod::kDz:
      case SrcMod::kDw:
        Error(raw.prefix_span, pc::kInvalidModifierCombination,
              "the projective divides _dz and _dw cannot be negated");
        return false;
      case SrcMod::kNeg:
      case SrcMod::kBiasNeg:
      case SrcMod::kBx2Neg:
      case SrcMod::kComp:
      case SrcMod::kX2Neg:
        PS1X_UNREACHABLE("a suffix alone never gives a negated or complemented modifier");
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

}  // namespace ps1x::parse_detail
