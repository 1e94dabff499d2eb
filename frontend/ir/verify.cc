#include "frontend/ir/verify.h"

#include "frontend/ir/printer.h"
#include "frontend/support/check.h"

namespace ps1x::ir {
namespace {

bool ValidFile(RegFile f) {
  return static_cast<uint8_t>(f) <= static_cast<uint8_t>(RegFile::kTexture);
}

// Registers the largest file of any version holds (§2.1).
int LargestFile(RegFile file) {
  switch (file) {
    case RegFile::kTemp:
      return 6;
    case RegFile::kInput:
      return 2;
    case RegFile::kConst:
      return 8;
    case RegFile::kTexture:
      return 6;
  }
  return 0;
}

class Verifier {
 public:
  Verifier(const Program& p, VerifyLevel level) : p_(p), level_(level) {}

  std::vector<Problem> Run() {
    if (p_.version.major != 1 || p_.version.minor > 4)
      Add(p_.version_span, "version " + std::to_string(p_.version.major) + "." +
                               std::to_string(p_.version.minor) + " is not ps.1.0 ... ps.1.4");
    const int count = static_cast<int>(p_.instructions.size());
    if (p_.phase_index < -1 || p_.phase_index > count)
      Add(p_.phase_span, "phase_index " + std::to_string(p_.phase_index) + " is outside [-1, " +
                             std::to_string(count) + "]");
    const bool executable = level_ == VerifyLevel::kExecutable && problems_.empty();
    if (executable)
      for (const Constant& c : p_.defs)
        if (c.index >= LargestFile(RegFile::kConst))
          Add(c.span, "def writes c" + std::to_string(c.index) + ", beyond c7");
    for (int i = 0; i < count; ++i) {
      const bool sane = Structure(i);
      if (executable && sane) Executable(size_t(i));
    }
    return std::move(problems_);
  }

  /// Per problem of Run(): the index of the instruction it concerns, or -1.
  const std::vector<int>& Instructions() const { return instruction_; }

 private:
  void Add(Span span, std::string message, int instruction = -1) {
    problems_.push_back({span, std::move(message)});
    instruction_.push_back(instruction);
  }

  // The structural checks of instruction i; whether its fields are in range (so that the
  // executable checks may read them).
  bool Structure(int i) {
    const Instruction& inst = p_.instructions[size_t(i)];
    auto add = [&](std::string message) { Add(inst.span, std::move(message), i); };
    if (static_cast<size_t>(inst.op) >= kOpcodeCount) {
      add("opcode " + std::to_string(static_cast<int>(inst.op)) + " is not in the opcode table");
      return false;
    }
    const OpcodeInfo& info = Info(inst.op);
    bool fields_ok = inst.has_dst == info.has_dst && inst.num_src == info.num_src;
    if (inst.has_dst != info.has_dst)
      add(info.has_dst ? "has no destination" : "has a destination");
    if (inst.num_src != info.num_src)
      add(std::to_string(inst.num_src) + " sources instead of " + std::to_string(info.num_src));
    if (inst.shift < -3 || inst.shift > 3)
      add("result shift " + std::to_string(inst.shift) + " is outside [-3, 3]");
    if (inst.has_dst) {
      if (!ValidFile(inst.dst.reg.file)) {
        add("destination register file");
        fields_ok = false;
      }
      if (inst.dst.mask == 0 || inst.dst.mask > kMaskAll)
        add("write mask " + std::to_string(inst.dst.mask) + " is not a non-empty 4-bit mask");
    }
    for (int s = 0; s < inst.num_src && s < kMaxSources; ++s) {
      const SrcOperand& src = inst.src[size_t(s)];
      if (!ValidFile(src.reg.file)) {
        add("source " + std::to_string(s) + " register file");
        fields_ok = false;
      }
      if (static_cast<uint8_t>(src.mod) > static_cast<uint8_t>(SrcMod::kDw))
        add("source " + std::to_string(s) + " modifier " +
            std::to_string(static_cast<int>(src.mod)) + " is not a ps.1.x code");
    }
    if (inst.coissue && i == 0) add("the first instruction is co-issued");
    if (inst.coissue && i > 0 && i == p_.phase_index)
      add("co-issued with an instruction before the phase marker");
    return fields_ok;
  }

  void Executable(size_t i) {
    const Instruction& inst = p_.instructions[i];
    const OpcodeInfo& info = Info(inst.op);
    const int v = p_.version.code();
    auto add = [&](Span span, std::string message) { Add(span, std::move(message), int(i)); };
    if (v < info.min_version || v > info.max_version) {
      add(inst.span,
          "'" + std::string(info.mnemonic) + "' does not exist in ps.1." + std::to_string(v - 10));
      return;
    }
    if (inst.coissue && i > 0) {
      const Instruction& prev = p_.instructions[i - 1];
      if (prev.coissue || !IsArith(inst.op) || !IsArith(prev.op) || inst.op == Opcode::kNop ||
          prev.op == Opcode::kNop)
        add(inst.span, "a co-issued instruction must follow one arithmetic instruction");
    }
    if (inst.has_dst) {
      Operand(inst.dst.reg, inst.dst.span, i);
      const RegFile f = inst.dst.reg.file;
      const bool read_only =
          f == RegFile::kInput || f == RegFile::kConst || (v >= 14 && f == RegFile::kTexture);
      if (info.dst == DstUse::kTested ? f != RegFile::kTemp && f != RegFile::kTexture : read_only)
        add(inst.dst.span, "register " + PrintRegister(inst.dst.reg) + " cannot be written");
    }
    for (int s = 0; s < inst.num_src; ++s) {
      const SrcOperand& src = inst.src[size_t(s)];
      Operand(src.reg, src.span, i);
      // ps.1.4: only texld, texcrd (and texkill, through its operand) read t#.
      if (v >= 14 && src.reg.file == RegFile::kTexture && IsArith(inst.op))
        add(src.span, "arithmetic cannot read " + PrintRegister(src.reg) + " in ps.1.4");
    }
    if (v < 14 && info.is_texm_end()) PadsBefore(i, info);
  }

  void Operand(Register reg, Span span, size_t i) {
    if (reg.index >= LargestFile(reg.file))
      Add(span, "register " + PrintRegister(reg) + " does not exist in any ps.1.x version", int(i));
  }

  // texm3x2 / texm3x3 terminators read the dot products of the pads right before them
  // (nop, which executes nothing, may stand between them).
  void PadsBefore(size_t i, const OpcodeInfo& info) {
    const Instruction& term = p_.instructions[i];
    const int count = info.texm_pads();
    const TexmRole pad = count == 1 ? TexmRole::kPad3x2 : TexmRole::kPad3x3;
    size_t at = i;
    for (int k = 1; k <= count; ++k) {
      while (at > 0 && p_.instructions[at - 1].op == Opcode::kNop) --at;
      const Instruction* before = at > 0 ? &p_.instructions[--at] : nullptr;
      if (before == nullptr || static_cast<size_t>(before->op) >= kOpcodeCount ||
          Info(before->op).texm != pad || before->dst.reg.index + k != term.dst.reg.index) {
        Add(term.span,
            "'" + std::string(info.mnemonic) +
                "' must follow its pad instructions on the registers before it",
            int(i));
        return;
      }
    }
  }

  const Program& p_;
  const VerifyLevel level_;
  std::vector<Problem> problems_;
  std::vector<int> instruction_;  // per problem: the instruction it concerns, or -1
};

}  // namespace

std::vector<Problem> VerifyProgram(const Program& program, VerifyLevel level) {
  return Verifier(program, level).Run();
}

std::vector<std::string> Verify(const Program& program, VerifyLevel level) {
  Verifier v(program, level);
  std::vector<Problem> problems = v.Run();
  std::vector<std::string> out;
  out.reserve(problems.size());
  for (size_t k = 0; k < problems.size(); ++k) {
    const int i = v.Instructions()[k];
    std::string where;
    if (i >= 0) {
      const Instruction& inst = program.instructions[size_t(i)];
      where = "instruction " + std::to_string(i);
      if (static_cast<size_t>(inst.op) < kOpcodeCount)
        where += " (" + std::string(Info(inst.op).mnemonic) + ")";
      where += ": ";
    }
    out.push_back(where + problems[k].message);
  }
  return out;
}

void CheckValid(const Program& program, VerifyLevel level, const char* producer) {
  const std::vector<std::string> problems = Verify(program, level);
  if (problems.empty()) return;
  const std::string message =
      std::string(producer) + " produced an invalid program: " + problems.front();
  PS1X_UNREACHABLE(message.c_str());
}

}  // namespace ps1x::ir
