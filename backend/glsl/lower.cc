#include "backend/glsl/lower.h"

#include <utility>

#include "frontend/ir/analysis.h"
#include "frontend/semantics/semantics.h"

namespace ps1x::glsl {

LoweredProgram Lower(const ir::Program& program, const NumericModel& model, bool optimize,
                     const sem::DrawFacts& facts) {
  LoweredProgram l;
  const int v = program.version.code();
  for (const ir::Constant& c : program.defs) {
    std::array<float, 4> loaded;
    for (int i = 0; i < 4; ++i) loaded[i] = sem::LoadConstant(c.value[i], model);
    l.defs[c.index] = loaded;
  }
  l.temps |= 1;  // r0 is the output
  for (size_t i = 0; i < program.instructions.size(); ++i) {
    const ir::Instruction& inst = program.instructions[i];
    if (inst.coissue && !l.groups.empty())
      ++l.groups.back().count;
    else
      l.groups.push_back({i, 1});
  }
  // Register variables: every operand register, except the destinations that name no
  // register (ir::UsesDstRegister); ps.1.4 t# are the interpolated inputs, not variables.
  const ir::Access access = ir::Analyze(program);
  l.temps |= access.registers[size_t(ir::RegFile::kTemp)];
  l.colors = access.registers[size_t(ir::RegFile::kInput)];
  l.constants = access.registers[size_t(ir::RegFile::kConst)];
  if (v < 14) l.textures = access.registers[size_t(ir::RegFile::kTexture)];
  for (size_t i = 0; i < l.known_colors.size(); ++i) {
    if (!(l.colors & (1u << i)) || !facts.colors[i]) continue;
    std::array<float, 4> loaded;
    for (size_t c = 0; c < 4; ++c) loaded[c] = sem::LoadColor((*facts.colors[i])[c], model);
    l.known_colors[i] = loaded;
  }
  if (optimize) {
    sem::ProgramPlan plan = sem::PlanProgram(program, model, facts);
    l.stores = std::move(plan.stores);
    l.output_on_grid = plan.output_on_grid;
    for (const sem::StorePlan& store : l.stores) l.codes = l.codes || store.codes;
  }
  return l;
}

}  // namespace ps1x::glsl
