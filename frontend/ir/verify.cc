#include "frontend/ir/verify.h"

#include <iterator>

namespace ps1x::ir {
namespace {

constexpr size_t kOpcodeCount = 0
#define PS1X_OPCODE(name, mnemonic, d3d, has_dst, nsrc, vmin, vmax, kind) +1
#include "frontend/ir/opcodes.def"
#undef PS1X_OPCODE
    ;

bool ValidFile(RegFile f) {
  return static_cast<uint8_t>(f) <= static_cast<uint8_t>(RegFile::kTexture);
}

}  // namespace

std::vector<std::string> Verify(const Program& program) {
  std::vector<std::string> problems;
  if (program.version.major != 1 || program.version.minor > 4)
    problems.push_back("version " + std::to_string(program.version.major) + "." +
                       std::to_string(program.version.minor) + " is not ps.1.0 ... ps.1.4");
  const int count = static_cast<int>(program.instructions.size());
  if (program.phase_index < -1 || program.phase_index > count)
    problems.push_back("phase_index " + std::to_string(program.phase_index) + " is outside [-1, " +
                       std::to_string(count) + "]");
  for (int i = 0; i < count; ++i) {
    const Instruction& inst = program.instructions[i];
    std::string where = "instruction " + std::to_string(i) + ": ";
    if (static_cast<size_t>(inst.op) >= kOpcodeCount) {
      problems.push_back(where + "opcode " + std::to_string(static_cast<int>(inst.op)) +
                         " is not in the opcode table");
      continue;
    }
    const OpcodeInfo& info = Info(inst.op);
    where = "instruction " + std::to_string(i) + " (" + std::string(info.mnemonic) + "): ";
    if (inst.has_dst != info.has_dst)
      problems.push_back(where + (info.has_dst ? "has no destination" : "has a destination"));
    if (inst.num_src != info.num_src)
      problems.push_back(where + std::to_string(inst.num_src) + " sources instead of " +
                         std::to_string(info.num_src));
    if (inst.shift < -3 || inst.shift > 3)
      problems.push_back(where + "result shift " + std::to_string(inst.shift) +
                         " is outside [-3, 3]");
    if (inst.has_dst) {
      if (!ValidFile(inst.dst.reg.file)) problems.push_back(where + "destination register file");
      if (inst.dst.mask == 0 || inst.dst.mask > kMaskAll)
        problems.push_back(where + "write mask " + std::to_string(inst.dst.mask) +
                           " is not a non-empty 4-bit mask");
    }
    for (int s = 0; s < inst.num_src && s < kMaxSources; ++s) {
      const SrcOperand& src = inst.src[s];
      if (!ValidFile(src.reg.file))
        problems.push_back(where + "source " + std::to_string(s) + " register file");
      if (static_cast<uint8_t>(src.mod) > static_cast<uint8_t>(SrcMod::kDw))
        problems.push_back(where + "source " + std::to_string(s) + " modifier " +
                           std::to_string(static_cast<int>(src.mod)) + " is not a ps.1.x code");
    }
    if (inst.coissue && i == 0) problems.push_back(where + "the first instruction is co-issued");
    if (inst.coissue && i > 0 && i == program.phase_index)
      problems.push_back(where + "co-issued with an instruction before the phase marker");
  }
  return problems;
}

}  // namespace ps1x::ir
