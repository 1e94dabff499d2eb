#include "backend/glsl/lower.h"

#include "runtime/interpreter/semantics.h"

namespace ps1x::glsl {
namespace {

void Use(LoweredProgram& l, ir::Register reg, int version_code) {
  const uint8_t bit = uint8_t(1u << reg.index);
  switch (reg.file) {
    case ir::RegFile::kTemp:
      l.temps |= bit;
      break;
    case ir::RegFile::kInput:
      l.colors |= bit;
      break;
    case ir::RegFile::kConst:
      l.constants |= bit;
      break;
    case ir::RegFile::kTexture:
      // ps.1.4 t# are the interpolated inputs themselves, not variables.
      if (version_code < 14) l.textures |= bit;
      break;
  }
}

// Instructions that neither read nor write their operand as a register: texkill in ps.1.0-1.3
// tests the coordinate set, the pads and texm3x2depth leave their register unwritten, and
// texdepth only reads r5 (as a source, which Use() records through dst below).
bool TouchesDstRegister(const ir::Instruction& inst, int version_code) {
  switch (inst.op) {
    case ir::Opcode::kTexkill:
      return version_code >= 14;
    case ir::Opcode::kTexm3x2pad:
    case ir::Opcode::kTexm3x3pad:
    case ir::Opcode::kTexm3x2depth:
      return false;
    default:
      return inst.has_dst;
  }
}

}  // namespace

LoweredProgram Lower(const ir::Program& program, const NumericModel& model) {
  LoweredProgram l;
  const int v = program.version.code();
  for (const ir::Constant& c : program.defs) {
    std::array<float, 4> loaded;
    for (int i = 0; i < 4; ++i) loaded[i] = interp::sem::LoadConstant(c.value[i], model);
    l.defs[c.index] = loaded;
  }
  l.temps |= 1;  // r0 is the output
  for (size_t i = 0; i < program.instructions.size(); ++i) {
    const ir::Instruction& inst = program.instructions[i];
    if (inst.coissue && !l.groups.empty())
      ++l.groups.back().count;
    else
      l.groups.push_back({i, 1});
    if (TouchesDstRegister(inst, v)) Use(l, inst.dst.reg, v);
    for (int s = 0; s < inst.num_src; ++s) Use(l, inst.src[s].reg, v);
  }
  return l;
}

}  // namespace ps1x::glsl
