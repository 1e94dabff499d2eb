#include "backend/glsl/check.h"

#include <string>

#include "backend/glsl/codes.h"
#include "frontend/ir/printer.h"

namespace ps1x::glsl {
namespace {

using ir::Opcode;
using ir::RegFile;

// Register-file sizes the generated declarations provide (the largest over all versions).
int FileSize(RegFile file) {
  switch (file) {
    case RegFile::kTemp:
      return 6;
    case RegFile::kInput:
      return 2;
    case RegFile::kConst:
      return backend::kMaxConstants;
    case RegFile::kTexture:
      return backend::kMaxStages;
  }
  return 0;
}

bool IsKnownFile(RegFile file) {
  return file == RegFile::kTemp || file == RegFile::kInput || file == RegFile::kConst ||
         file == RegFile::kTexture;
}

struct Checker {
  const ir::Program& program;
  Diagnostics& diags;
  bool ok = true;

  void Error(Span span, std::string message) {
    diags.AddError(span, kUnsupportedProgram, std::move(message));
    ok = false;
  }

  void Operand(ir::Register reg, Span span) {
    if (!IsKnownFile(reg.file) || reg.index >= FileSize(reg.file))
      Error(span, "register " + (IsKnownFile(reg.file) ? ir::PrintRegister(reg) : "?") +
                      " has no GLSL variable (the program was not validated)");
  }

  // texm3x2 / texm3x3 terminators read the dot products of the pads right before them.
  void PadsBefore(size_t i, int count) {
    const ir::Instruction& term = program.instructions[i];
    const Opcode pad = count == 1 ? Opcode::kTexm3x2pad : Opcode::kTexm3x3pad;
    for (int k = 1; k <= count; ++k) {
      if (i < size_t(k) || program.instructions[i - k].op != pad ||
          program.instructions[i - k].dst.reg.index + k != term.dst.reg.index) {
        Error(term.span, "'" + std::string(ir::Info(term.op).mnemonic) +
                             "' must follow its pad instructions on the registers before it "
                             "(the program was not validated)");
        return;
      }
    }
  }

  void Run() {
    const int v = program.version.code();
    if (program.version.major != 1 || v < 10 || v > 14)
      Error(program.version_span, "only ps.1.0 to ps.1.4 can be translated");
    for (const ir::Constant& c : program.defs)
      if (c.index >= backend::kMaxConstants) Error(c.span, "def register out of range");
    for (size_t i = 0; i < program.instructions.size(); ++i) {
      const ir::Instruction& inst = program.instructions[i];
      const ir::OpcodeInfo& info = ir::Info(inst.op);
      if (v < info.min_version || v > info.max_version) {
        Error(inst.span, "'" + std::string(info.mnemonic) + "' does not exist in ps.1." +
                             std::to_string(v - 10) + " (the program was not validated)");
        continue;
      }
      if (inst.num_src != info.num_src || inst.has_dst != info.has_dst) {
        Error(inst.span, "instruction operands do not match '" + std::string(info.mnemonic) +
                             "' (the program was not validated)");
        continue;
      }
      if (inst.coissue &&
          (i == 0 || program.instructions[i - 1].coissue || inst.op == Opcode::kNop ||
           program.instructions[i - 1].op == Opcode::kNop || !ir::IsArith(inst.op) ||
           !ir::IsArith(program.instructions[i - 1].op)))
        Error(inst.span,
              "a co-issued instruction must follow one arithmetic instruction "
              "(the program was not validated)");
      if (inst.has_dst) {
        Operand(inst.dst.reg, inst.dst.span);
        const RegFile f = inst.dst.reg.file;
        const bool read_only =
            f == RegFile::kInput || f == RegFile::kConst || (v >= 14 && f == RegFile::kTexture);
        if (inst.op == Opcode::kTexkill ? f != RegFile::kTemp && f != RegFile::kTexture : read_only)
          Error(inst.dst.span, "register " + ir::PrintRegister(inst.dst.reg) +
                                   " cannot be written (the program was not validated)");
      }
      for (int s = 0; s < inst.num_src; ++s) {
        Operand(inst.src[s].reg, inst.src[s].span);
        // ps.1.4: only texld, texcrd (and texkill, through its operand) read t#.
        if (v >= 14 && inst.src[s].reg.file == RegFile::kTexture && ir::IsArith(inst.op))
          Error(inst.src[s].span, "arithmetic cannot read " + ir::PrintRegister(inst.src[s].reg) +
                                      " in ps.1.4 (the program was not validated)");
      }
      if (v < 14) {
        if (inst.op == Opcode::kTexm3x2tex || inst.op == Opcode::kTexm3x2depth) PadsBefore(i, 1);
        if (inst.op == Opcode::kTexm3x3tex || inst.op == Opcode::kTexm3x3 ||
            inst.op == Opcode::kTexm3x3spec || inst.op == Opcode::kTexm3x3vspec)
          PadsBefore(i, 2);
      }
    }
  }
};

}  // namespace

bool CheckProgram(const ir::Program& program, const backend::SamplerVariant& variant,
                  Diagnostics& diags) {
  Checker c{program, diags};
  for (int s = 0; s < backend::kMaxStages; ++s) {
    const uint8_t p = variant.projected[s];
    if (p != 0 && p != 2 && p != 3 && p != 4) {
      diags.AddError({}, kInvalidVariant,
                     "stage " + std::to_string(s) +
                         " projection must be 0 (off), 2, 3 or 4 coordinates, got " +
                         std::to_string(p));
      c.ok = false;
    }
    if (static_cast<int>(variant.type[s]) > static_cast<int>(backend::TextureType::kCube)) {
      diags.AddError({}, kInvalidVariant,
                     "stage " + std::to_string(s) + " has an unknown texture type");
      c.ok = false;
    }
  }
  c.Run();
  return c.ok;
}

}  // namespace ps1x::glsl
