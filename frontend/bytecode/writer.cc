#include "frontend/bytecode/writer.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>

#include "frontend/bytecode/format.h"

namespace ps1x::bytecode {

uint32_t DestinationToken(const ir::DstOperand& dst, int shift, bool saturate) {
  return RegisterBits(dst.reg) | (uint32_t(dst.mask & 0xF) << 16) | (saturate ? 1u << 20 : 0u) |
         (uint32_t(shift & 0xF) << 24);
}

uint32_t SourceToken(const ir::SrcOperand& src) {
  return RegisterBits(src.reg) | (uint32_t(src.swizzle) << 16) |
         (uint32_t(static_cast<uint8_t>(src.mod) & 0xF) << 24);
}

namespace {

void WriteInstruction(const ir::Instruction& ins, std::vector<uint32_t>& out) {
  out.push_back(ir::Info(ins.op).d3d_opcode | (ins.coissue ? kCoissueBit : 0u));
  if (ins.has_dst) out.push_back(DestinationToken(ins.dst, ins.shift, ins.saturate));
  for (int i = 0; i < ins.num_src && i < ir::kMaxSources; ++i)
    out.push_back(SourceToken(ins.src[size_t(i)]));
}

}  // namespace

std::string EncodingProblem(const ir::Program& program) {
  const int v = program.version.code();
  for (const ir::Instruction& ins : program.instructions) {
    const ir::OpcodeInfo& info = ir::Info(ins.op);
    std::optional<ir::Opcode> read_back = ir::FromD3D(info.d3d_opcode, v);
    if (read_back && *read_back != ins.op)
      return std::string(info.mnemonic) + " has no token encoding in ps." +
             std::to_string(program.version.major) + "." + std::to_string(program.version.minor) +
             ": its opcode " + std::to_string(info.d3d_opcode) + " means " +
             std::string(ir::Info(*read_back).mnemonic) + " there";
  }
  return "";
}

std::vector<uint32_t> Write(const ir::Program& program) {
  std::vector<uint32_t> out;
  out.push_back(kPixelVersionBase | uint32_t(program.version.major) << 8 | program.version.minor);
  for (const ir::Constant& def : program.defs) {
    out.push_back(0x51);
    ir::DstOperand dst;
    dst.reg = {ir::RegFile::kConst, def.index};
    out.push_back(DestinationToken(dst, 0, false));
    for (float v : def.value) {
      uint32_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      out.push_back(bits);
    }
  }
  const size_t n = program.instructions.size();
  for (size_t i = 0; i < n; ++i) {
    if (static_cast<int>(i) == program.phase_index) out.push_back(kPhaseToken);
    WriteInstruction(program.instructions[i], out);
  }
  if (program.phase_index >= 0 && static_cast<size_t>(program.phase_index) >= n)
    out.push_back(kPhaseToken);
  out.push_back(kEndToken);
  return out;
}

std::string ToBytes(const std::vector<uint32_t>& tokens) {
  std::string out;
  out.reserve(tokens.size() * 4);
  for (uint32_t t : tokens)
    for (int b = 0; b < 4; ++b) out += static_cast<char>((t >> (8 * b)) & 0xFF);
  return out;
}

std::string ToHex(const std::vector<uint32_t>& tokens) {
  // Statement boundaries: the version token; a comment with its payload; a def with its
  // destination and four literals; any other instruction with the parameter tokens (bit 31)
  // after it; the end token.
  std::string out;
  char buf[16];
  size_t i = 0;
  while (i < tokens.size()) {
    size_t len = 1;
    const uint32_t t = tokens[i];
    if (i > 0 && t != kEndToken && t != kPhaseToken) {
      if ((t & 0xFFFF) == kCommentOpcode)
        len += (t >> kCommentLengthShift) & kCommentLengthMask;
      else if ((t & 0xFFFF) == 0x51)
        len += 5;
      else
        while (i + len < tokens.size() && (tokens[i + len] & kParameterBit)) ++len;
    }
    len = std::min(len, tokens.size() - i);
    for (size_t k = 0; k < len; ++k) {
      std::snprintf(buf, sizeof buf, "0x%08x", unsigned(tokens[i + k]));
      out += buf;
      if (i + k + 1 < tokens.size()) out += k + 1 < len ? ", " : ",";
    }
    out += '\n';
    i += len;
  }
  return out;
}

}  // namespace ps1x::bytecode
