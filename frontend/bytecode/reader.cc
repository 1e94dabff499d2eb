#include "frontend/bytecode/reader.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "frontend/bytecode/codes.h"
#include "frontend/bytecode/format.h"
#include "frontend/ir/printer.h"
#include "frontend/ir/verify.h"
#include "frontend/validate/validate.h"

namespace ps1x::bytecode {
namespace {

namespace bc = ::ps1x::bytecode_codes;
using ir::Opcode;
using ir::RegFile;

// Streams larger than this are not pixel shaders (listing spans are 32-bit offsets).
constexpr size_t kMaxTokens = (size_t(64) << 20) / 4;

std::string Hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", unsigned(v));
  return buf;
}

std::string HexShort(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", unsigned(v));
  return buf;
}

// D3DSPR_* names (§7.4).
const char* RegisterTypeName(uint32_t type) {
  static const char* const kNames[] = {
      "TEMP",      "INPUT",    "CONST",       "TEXTURE",  "RASTOUT", "ATTROUT",  "TEXCRDOUT",
      "CONSTINT",  "COLOROUT", "DEPTHOUT",    "SAMPLER",  "CONST2",  "CONST3",   "CONST4",
      "CONSTBOOL", "LOOP",     "TEMPFLOAT16", "MISCTYPE", "LABEL",   "PREDICATE"};
  return type < std::size(kNames) ? kNames[type] : nullptr;
}

// Names of the D3D9 opcodes that exist only in vertex shaders or from ps.2.0, so that a
// stream using one is named for what it is.
const char* OtherOpcodeName(uint32_t op) {
  struct Row {
    uint16_t op;
    const char* name;
  };
  static const Row kRows[] = {
      {6, "rcp"},          {7, "rsq"},     {10, "min"},    {11, "max"},    {12, "slt"},
      {13, "sge"},         {14, "exp"},    {15, "log"},    {16, "lit"},    {17, "dst"},
      {19, "frc"},         {20, "m4x4"},   {21, "m4x3"},   {22, "m3x4"},   {23, "m3x3"},
      {24, "m3x2"},        {25, "call"},   {26, "callnz"}, {27, "loop"},   {28, "ret"},
      {29, "endloop"},     {30, "label"},  {31, "dcl"},    {32, "pow"},    {33, "crs"},
      {34, "sgn"},         {35, "abs"},    {36, "nrm"},    {37, "sincos"}, {38, "rep"},
      {39, "endrep"},      {40, "if"},     {41, "ifc"},    {42, "else"},   {43, "endif"},
      {44, "break"},       {45, "breakc"}, {46, "mova"},   {47, "defb"},   {48, "defi"},
      {75, "texm3x3diff"}, {78, "expp"},   {79, "logp"},   {90, "dp2add"}, {91, "dsx"},
      {92, "dsy"},         {93, "texldd"}, {94, "setp"},   {95, "texldl"}, {96, "breakp"}};
  for (const Row& r : kRows)
    if (r.op == op) return r.name;
  return nullptr;
}

// The ps.1.x instruction of a D3D opcode: the one of the stream's version, else the one of
// another ps.1.x version (the validator then names the version rule).
std::optional<Opcode> LookupOpcode(uint32_t op, int version) {
  if (op > 0xFFFF) return std::nullopt;
  if (auto o = ir::FromD3D(uint16_t(op), version)) return o;
  for (int v = 10; v <= 14; ++v)
    if (auto o = ir::FromD3D(uint16_t(op), v)) return o;
  return std::nullopt;
}

bool UsesXyzw(Opcode op) {
  return op == Opcode::kTexld || op == Opcode::kTexcrd;
}

struct Problem {
  int where;  // -1: the instruction token; k: parameter k
  uint16_t code;
  std::string message;
};

class Reader {
 public:
  Reader(std::span<const uint32_t> tokens, ReadResult& result)
      : tokens_(tokens), result_(result), diags_(result.diagnostics) {}

  void Run();
  std::string TakeText() { return std::move(text_); }
  std::vector<uint32_t> TakeOffsets() { return std::move(offsets_); }
  ir::Program& program() { return program_; }

 private:
  void Line(size_t token_index) {
    offsets_.push_back(uint32_t(token_index * 4));
    line_begin_ = uint32_t(text_.size());
  }
  Span Append(std::string_view s) {
    const uint32_t b = uint32_t(text_.size());
    text_ += s;
    return {b, uint32_t(text_.size())};
  }
  Span EndLine() {
    Span whole{line_begin_, uint32_t(text_.size())};
    text_ += '\n';
    return whole;
  }
  void Error(Span span, uint16_t code, std::string message) {
    diags_.AddError(span, code, std::move(message));
  }

  bool ReadVersion();
  bool ReadStatement();  // false: stop reading
  bool ReadComment(uint32_t token);
  bool ReadDef(uint32_t token);
  bool ReadInstruction(uint32_t token);
  bool DecodeRegister(uint32_t token, int k, ir::Register& reg, std::vector<Problem>& problems);
  void DecodeDestination(uint32_t token, int k, ir::Instruction& ins,
                         std::vector<Problem>& problems);
  void DecodeSource(uint32_t token, int k, ir::SrcOperand& src, std::vector<Problem>& problems);

  std::span<const uint32_t> tokens_;
  ReadResult& result_;
  Diagnostics& diags_;
  std::string text_;
  std::vector<uint32_t> offsets_;
  uint32_t line_begin_ = 0;
  size_t pos_ = 0;
  int version_ = 11;
  bool saw_instruction_ = false;  // an instruction or the phase token (no def after)
  ir::Program program_;
};

void Reader::Run() {
  if (tokens_.size() > kMaxTokens) {
    Line(0);
    Span s = Append("(" + std::to_string(tokens_.size()) + " tokens)");
    EndLine();
    Error(s, bc::kStreamTooLarge,
          "the token stream is larger than 64 MiB; it is not a pixel shader");
    return;
  }
  if (tokens_.empty()) {
    Line(0);
    Span s = Append("(empty stream)");
    EndLine();
    Error(s, bc::kShortStream,
          "the stream has no tokens; a ps.1.x shader starts with a version token such as "
          "0xffff0101");
    return;
  }
  if (!ReadVersion()) return;
  pos_ = 1;
  while (ReadStatement()) {
  }
}

bool Reader::ReadVersion() {
  const uint32_t t = tokens_[0];
  Line(0);
  const uint32_t major = (t >> 8) & 0xFF, minor = t & 0xFF;
  const bool pixel = (t & 0xFFFF0000) == kPixelVersionBase;
  const bool vertex = (t & 0xFFFF0000) == kVertexVersionBase;
  if (pixel && major == 1 && minor <= 4) {
    version_ = int(10 + minor);
    program_.version = {1, uint8_t(minor)};
    Span s = Append("ps." + std::to_string(major) + "." + std::to_string(minor));
    program_.version_span = s;
    EndLine();
    return true;
  }
  Span s = Append(Hex(t));
  EndLine();
  std::string name = std::to_string(major) + "." + std::to_string(minor);
  if (pixel)
    Error(s, bc::kNotPixelShader1x,
          "the version token " + Hex(t) + " is ps." + name +
              "; ps1x reads ps.1.0 to ps.1.4 token streams only");
  else if (vertex)
    Error(s, bc::kNotPixelShader1x,
          "the version token " + Hex(t) + " is a vs." + name +
              " vertex shader; ps1x reads ps.1.0 to ps.1.4 pixel shaders only");
  else
    Error(s, bc::kNotPixelShader1x,
          "the first token " + Hex(t) +
              " is not a pixel shader version token (0xffff0100 to 0xffff0104)");
  return false;
}

bool Reader::ReadStatement() {
  const size_t n = tokens_.size();
  if (pos_ >= n) {
    Line(n);
    Span s = Append("(end of stream)");
    EndLine();
    Error(s, bc::kMissingEnd, "the stream ends without the end token 0x0000ffff");
    return false;
  }
  const uint32_t t = tokens_[pos_];
  const uint32_t op = t & 0xFFFF;
  if (t & kParameterBit) {
    Line(pos_);
    Span s = Append(Hex(t));
    EndLine();
    Error(s, bc::kInstructionExpected,
          Hex(t) +
              " has bit 31 set, which marks a parameter token, where an instruction "
              "token belongs; a parameter too many, or a wrong operand count before it");
    return false;
  }
  if (op == 0xFFFF) {
    Line(pos_);
    Span s = Append(t == kEndToken ? "end" : Hex(t));
    EndLine();
    if (t != kEndToken)
      Error(s, bc::kReservedBits,
            "the end token is exactly 0x0000ffff, but " + Hex(t) + " has other bits set");
    if (pos_ + 1 < n) {
      const size_t extra = n - pos_ - 1;
      Line(pos_ + 1);
      Span e = Append(Hex(tokens_[pos_ + 1]));
      if (extra > 1)
        Append(" (and " + std::to_string(extra - 1) +
               (extra == 2 ? " more token)" : " more tokens)"));
      EndLine();
      Error(e, bc::kDataAfterEnd,
            std::to_string(extra) + (extra == 1 ? " token follows" : " tokens follow") +
                " the end token; the stream must end with it");
    }
    return false;
  }
  if (op == kCommentOpcode) return ReadComment(t);
  if (op == 0xFFFD) {
    Line(pos_);
    Span s = Append("phase");
    Span whole = EndLine();
    if (t != kPhaseToken)
      Error(s, bc::kReservedBits,
            "the phase token is exactly 0x0000fffd, but " + Hex(t) + " has other bits set");
    if (program_.phase_index >= 0)
      Error(s, bc::kDuplicatePhase, "a second phase token; a ps.1.4 shader has at most one");
    else {
      program_.phase_index = int(program_.instructions.size());
      program_.phase_span = whole;
    }
    saw_instruction_ = true;
    ++pos_;
    return true;
  }
  if (op == 0x51) return ReadDef(t);
  return ReadInstruction(t);
}

bool Reader::ReadComment(uint32_t t) {
  const size_t n = tokens_.size();
  const uint32_t len = (t >> kCommentLengthShift) & kCommentLengthMask;
  Line(pos_);
  Span s = Append("// comment, " + std::to_string(len) + (len == 1 ? " token" : " tokens"));
  EndLine();
  if (pos_ + 1 + len > n) {
    Error(s, bc::kCommentPastEnd,
          "the comment announces " + std::to_string(len) + " tokens but only " +
              std::to_string(n - pos_ - 1) + " follow it in the stream");
    return false;
  }
  Comment c;
  c.offset = uint32_t(pos_ * 4);
  c.payload.assign(tokens_.begin() + long(pos_ + 1), tokens_.begin() + long(pos_ + 1 + len));
  result_.comments.push_back(std::move(c));
  pos_ += 1 + len;
  return true;
}

bool Reader::ReadDef(uint32_t t) {
  const size_t n = tokens_.size();
  Line(pos_);
  if (pos_ + 6 > n) {
    Span s = Append("def");
    EndLine();
    Error(s, bc::kOperandsPastEnd,
          "def takes a destination and 4 value tokens, but the stream ends after " +
              std::to_string(n - pos_ - 1));
    return false;
  }
  const uint32_t d = tokens_[pos_ + 1];
  ir::Constant def;
  std::vector<Problem> problems;
  if (t & ~uint32_t(0xFFFF)) {
    if (t & kCoissueBit) problems.push_back({-1, bc::kMisplacedCoissue, "def cannot be co-issued"});
    if (t & kInstructionReserved)
      problems.push_back({-1, bc::kReservedBits,
                          "the def token " + Hex(t) + " has bits other than the opcode set"});
  }
  bool dst_ok = true;
  if (!(d & kParameterBit)) {
    problems.push_back(
        {0, bc::kMissingParameterBit,
         "the destination token " + Hex(d) + " lacks bit 31, which every parameter token has"});
    dst_ok = false;
  } else if (RegisterType(d) != uint32_t(RegFile::kConst)) {
    problems.push_back({0, bc::kInvalidDef, "def defines a constant register c#"});
    dst_ok = false;
  } else if (RegisterNumber(d) >= MaxRegisterCount(RegFile::kConst)) {
    problems.push_back({0, bc::kRegisterNumber,
                        "register c" + std::to_string(RegisterNumber(d)) +
                            " does not exist in any ps.1.x version, which have c0 to c7"});
    dst_ok = false;
  } else if ((d & 0x0FFF0000) != 0x000F0000 || (d & kParameterReserved)) {
    problems.push_back({0, bc::kInvalidDef,
                        "the def destination " + Hex(d) +
                            " must write all four components and carry no modifier"});
    dst_ok = false;
  }
  def.index = uint8_t(RegisterNumber(d) & 0xFF);
  for (int k = 0; k < 4; ++k) {
    uint32_t bits = tokens_[pos_ + 2 + size_t(k)];
    std::memcpy(&def.value[size_t(k)], &bits, sizeof bits);
    if (!std::isfinite(def.value[size_t(k)]))
      problems.push_back(
          {1 + k, bc::kInvalidDef, "def value " + Hex(bits) + " is not a finite number"});
  }
  if (saw_instruction_)
    problems.push_back(
        {-1, bc::kMisplacedDef, "def must come before every instruction and the phase token"});
  // The listing line.
  Span spans[5];
  spans[0] = Append("def");
  Append(" ");
  Span ds = dst_ok ? Append("c" + std::to_string(RegisterNumber(d))) : Append(Hex(d));
  Span params[5] = {ds, {}, {}, {}, {}};
  for (int k = 0; k < 4; ++k) {
    Append(", ");
    float v = def.value[size_t(k)];
    uint32_t bits = tokens_[pos_ + 2 + size_t(k)];
    params[1 + k] = Append(std::isfinite(v) ? ir::PrintFloat(v) : Hex(bits));
  }
  def.span = EndLine();
  for (Problem& p : problems)
    Error(p.where < 0 ? spans[0] : params[p.where], p.code, std::move(p.message));
  program_.defs.push_back(def);
  pos_ += 6;
  return true;
}

bool Reader::DecodeRegister(uint32_t tok, int k, ir::Register& reg,
                            std::vector<Problem>& problems) {
  const uint32_t type = RegisterType(tok);
  const uint32_t number = RegisterNumber(tok);
  if (type > uint32_t(RegFile::kTexture)) {
    const char* name = RegisterTypeName(type);
    problems.push_back({k, bc::kRegisterType,
                        "register type " + std::to_string(type) +
                            (name ? std::string(" (") + name + ")" : std::string()) +
                            " is no ps.1.x pixel shader register; they are r#, v#, c# and t#"});
    return false;
  }
  reg.file = RegFile(type);
  const uint32_t count = MaxRegisterCount(reg.file);
  if (number >= count) {
    const char letter = "rvct"[type];
    problems.push_back({k, bc::kRegisterNumber,
                        "register " + std::string(1, letter) + std::to_string(number) +
                            " does not exist in any ps.1.x version, which have " + letter +
                            "0 to " + letter + std::to_string(count - 1)});
    return false;
  }
  reg.index = uint8_t(number);
  return true;
}

void Reader::DecodeDestination(uint32_t tok, int k, ir::Instruction& ins,
                               std::vector<Problem>& problems) {
  ir::DstOperand& dst = ins.dst;
  if (!DecodeRegister(tok, k, dst.reg, problems)) return;
  dst.mask = ir::WriteMask((tok >> 16) & 0xF);
  if (tok & kParameterReserved)
    problems.push_back({k, bc::kReservedBits,
                        "bits " + HexShort(tok & kParameterReserved) + " of the destination " +
                            Hex(tok) + " are set; ps.1.x has no relative addressing"});
  if (tok & 0x00E00000)
    problems.push_back({k, bc::kReservedBits,
                        "the destination " + Hex(tok) +
                            " has a result modifier other than _sat (_pp or _centroid exist "
                            "from ps.2.0)"});
  if (dst.mask == 0)
    problems.push_back(
        {k, bc::kEmptyWriteMask, "the destination " + Hex(tok) + " writes no component"});
  ins.saturate = (tok >> 20) & 1;
  const uint32_t shift = (tok >> 24) & 0xF;
  if (shift <= 3 || shift >= 13) {
    ins.shift = int8_t(shift >= 8 ? int(shift) - 16 : int(shift));
  } else {
    problems.push_back({k, bc::kResultShift,
                        "result shift " + std::to_string(shift) + " of the destination " +
                            Hex(tok) + " is none of _x2, _x4, _x8, _d2, _d4, _d8"});
  }
}

void Reader::DecodeSource(uint32_t tok, int k, ir::SrcOperand& src,
                          std::vector<Problem>& problems) {
  if (!DecodeRegister(tok, k, src.reg, problems)) return;
  src.swizzle = ir::Swizzle((tok >> 16) & 0xFF);
  if (tok & kParameterReserved)
    problems.push_back({k, bc::kReservedBits,
                        "bits " + HexShort(tok & kParameterReserved) + " of the source " +
                            Hex(tok) + " are set; ps.1.x has no relative addressing"});
  const uint32_t mod = (tok >> 24) & 0xF;
  if (mod > uint32_t(ir::SrcMod::kDw))
    problems.push_back(
        {k, bc::kSourceModifier,
         "source modifier " + std::to_string(mod) + " of " + Hex(tok) +
             (mod <= 13 ? " (_abs, -_abs or !) exists from ps.2.0 only" : " is reserved")});
  else
    src.mod = ir::SrcMod(mod);
}

bool Reader::ReadInstruction(uint32_t t) {
  const size_t n = tokens_.size();
  const uint32_t op = t & 0xFFFF;
  Line(pos_);
  std::optional<Opcode> opcode = LookupOpcode(op, version_);
  if (!opcode) {
    Span s = Append(Hex(t));
    EndLine();
    const char* other = OtherOpcodeName(op);
    Error(s, bc::kUnknownOpcode,
          "opcode " + std::to_string(op) + " (" + HexShort(op) + ") is no ps.1.x instruction" +
              (other ? std::string("; it is the D3D opcode of ") + other +
                           ", which ps.1.x pixel shaders do not have"
                     : std::string()));
    return false;
  }
  const ir::OpcodeInfo& info = ir::Info(*opcode);
  const size_t count = (info.has_dst ? 1 : 0) + info.num_src;
  if (pos_ + 1 + count > n) {
    Span s = Append(std::string(info.mnemonic));
    EndLine();
    Error(s, bc::kOperandsPastEnd,
          std::string(info.mnemonic) + " takes " + std::to_string(count) +
              " parameter tokens, but the stream ends after " + std::to_string(n - pos_ - 1));
    return false;
  }
  ir::Instruction ins;
  ins.op = *opcode;
  ins.coissue = (t & kCoissueBit) != 0;
  ins.has_dst = info.has_dst;
  ins.num_src = info.num_src;
  std::vector<Problem> problems;
  if (t & kInstructionReserved) {
    std::string m = "bits " + Hex(t & kInstructionReserved) + " of the instruction token " +
                    Hex(t) + " are set; ps.1.x uses only the opcode and the co-issue bit";
    if (t & 0x0F000000) m += " (the length field exists from ps.2.0)";
    problems.push_back({-1, bc::kReservedBits, std::move(m)});
  }
  if (ins.coissue) {
    const int here = int(program_.instructions.size());
    if (here == 0)
      problems.push_back({-1, bc::kMisplacedCoissue,
                          "the first instruction has the co-issue bit set, but there is no "
                          "instruction before it to pair with"});
    else if (here == program_.phase_index)
      problems.push_back({-1, bc::kMisplacedCoissue,
                          "the first instruction after the phase token cannot be co-issued"});
  }
  std::vector<bool> bad(count, false);
  for (size_t k = 0; k < count; ++k) {
    const uint32_t p = tokens_[pos_ + 1 + k];
    const size_t before = problems.size();
    if (!(p & kParameterBit)) {
      problems.push_back(
          {int(k), bc::kMissingParameterBit,
           "parameter token " + Hex(p) + " lacks bit 31, which every parameter token has"});
    } else if (info.has_dst && k == 0) {
      DecodeDestination(p, 0, ins, problems);
    } else {
      DecodeSource(p, int(k), ins.src[k - (info.has_dst ? 1 : 0)], problems);
    }
    bad[k] = problems.size() != before;
  }
  // The listing line, with a span for the mnemonic and each parameter.
  std::vector<Span> spans(count);
  if (ins.coissue) Append("+");
  std::string mnemonic(info.mnemonic);
  static const char* const kShift[] = {"_d8", "_d4", "_d2", "", "_x2", "_x4", "_x8"};
  if (ins.shift >= -3 && ins.shift <= 3) mnemonic += kShift[ins.shift + 3];
  if (ins.saturate) mnemonic += "_sat";
  Span mnemonic_span = Append(mnemonic);
  for (size_t k = 0; k < count; ++k) {
    Append(k == 0 ? " " : ", ");
    const uint32_t p = tokens_[pos_ + 1 + k];
    if (bad[k])
      spans[k] = Append(Hex(p));
    else if (info.has_dst && k == 0)
      spans[k] = Append(ir::PrintDstOperand(ins.dst));
    else
      spans[k] =
          Append(ir::PrintSrcOperand(ins.src[k - (info.has_dst ? 1 : 0)], UsesXyzw(*opcode)));
  }
  ins.span = EndLine();
  ins.mnemonic_span = mnemonic_span;
  for (size_t k = 0; k < count; ++k) {
    if (info.has_dst && k == 0)
      ins.dst.span = spans[k];
    else
      ins.src[k - (info.has_dst ? 1 : 0)].span = spans[k];
  }
  for (Problem& p : problems)
    Error(p.where < 0 ? mnemonic_span : spans[size_t(p.where)], p.code, std::move(p.message));
  program_.instructions.push_back(ins);
  saw_instruction_ = true;
  pos_ += 1 + count;
  return true;
}

void Finish(Reader& reader, std::string name, const FrontendOptions& options, ReadResult& result) {
  auto listing = std::make_shared<SourceFile>(std::move(name), reader.TakeText());
  listing->SetStreamOffsets(reader.TakeOffsets());
  result.listing = listing;
  if (result.diagnostics.HasErrors()) return;
  ir::Program& program = reader.program();
  if (!options.skip_validation) Validate(program, options.validate, result.diagnostics);
  if (result.diagnostics.HasErrors()) return;
  // What leaves the front end is well formed; validated, it is executable (ir::Verify).
  ir::CheckValid(
      program, options.skip_validation ? ir::VerifyLevel::kStructure : ir::VerifyLevel::kExecutable,
      "the bytecode reader");
  result.program = std::move(program);
}

}  // namespace

ReadResult Read(std::string name, std::span<const uint32_t> tokens,
                const FrontendOptions& options) {
  ReadResult result;
  Reader reader(tokens, result);
  reader.Run();
  Finish(reader, std::move(name), options, result);
  return result;
}

ReadResult ReadBytes(std::string name, std::string_view bytes, const FrontendOptions& options) {
  if (bytes.size() < 4 || bytes.size() % 4 != 0) {
    ReadResult result;
    const bool short_stream = bytes.size() < 4;
    const uint32_t at = uint32_t(bytes.size() / 4 * 4);
    std::string shown = "(";
    for (size_t i = at; i < bytes.size(); ++i) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%s%02x", i == at ? "" : " ",
                    unsigned(static_cast<unsigned char>(bytes[i])));
      shown += buf;
    }
    shown += short_stream && bytes.empty() ? "empty stream)" : ")";
    std::string text = shown + "\n";
    result.diagnostics.AddError(
        {0, uint32_t(shown.size())}, short_stream ? bc::kShortStream : bc::kPartialToken,
        short_stream ? "the stream is " + std::to_string(bytes.size()) +
                           " bytes long, shorter than one 4-byte token"
                     : "the stream is " + std::to_string(bytes.size()) +
                           " bytes long, not a whole number of 4-byte tokens (" +
                           std::to_string(bytes.size() % 4) + " bytes left over)");
    result.listing = std::make_shared<SourceFile>(std::move(name), std::move(text));
    result.listing->SetStreamOffsets({at});
    return result;
  }
  if (bytes.size() / 4 > kMaxTokens) {
    ReadResult result;
    std::string shown = "(" + std::to_string(bytes.size() / 4) + " tokens)";
    result.diagnostics.AddError({0, uint32_t(shown.size())}, bc::kStreamTooLarge,
                                "the token stream is larger than 64 MiB; it is not a pixel shader");
    result.listing = std::make_shared<SourceFile>(std::move(name), shown + "\n");
    result.listing->SetStreamOffsets({0});
    return result;
  }
  std::vector<uint32_t> tokens(bytes.size() / 4);
  for (size_t i = 0; i < tokens.size(); ++i) {
    uint32_t v = 0;
    for (int b = 3; b >= 0; --b)
      v = (v << 8) | static_cast<unsigned char>(bytes[i * 4 + size_t(b)]);
    tokens[i] = v;
  }
  return Read(std::move(name), tokens, options);
}

}  // namespace ps1x::bytecode
