#include "runtime/compare/divergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "frontend/ir/analysis.h"
#include "frontend/ir/printer.h"

namespace ps1x::compare {
namespace {

bool SameVec(const tex::Float4& a, const tex::Float4& b, bool exact) {
  for (size_t c = 0; c < 4; ++c)
    if (!SameValue(a[c], b[c], exact)) return false;
  return true;
}

bool ReadsColor(const ir::Program& program, int index) {
  for (const ir::Instruction& inst : program.instructions)
    for (int s = 0; s < inst.num_src; ++s)
      if (inst.src[s].reg.file == ir::RegFile::kInput && inst.src[s].reg.index == index)
        return true;
  return false;
}

std::string Floats(const tex::Float4& v) {
  std::string s = "(";
  for (size_t c = 0; c < 4; ++c) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(v[c]));
    s += buf;
    if (c < 3) s += ", ";
  }
  return s + ")";
}

}  // namespace

bool SameValue(float reference, float gpu, bool exact) {
  if (std::isnan(reference) || std::isnan(gpu)) return std::isnan(reference) && std::isnan(gpu);
  if (reference == gpu) return true;  // also +0 == -0
  if (exact) return false;
  const float scale = std::max({1.0f, std::fabs(reference), std::fabs(gpu)});
  return std::fabs(reference - gpu) <= kFloatRegisterTolerance * scale;
}

std::optional<Divergence> FindDivergence(const ir::Program& program, const SourceFile* source,
                                         const interp::Trace& reference, const GpuTrace& gpu,
                                         bool exact) {
  for (int i = 0; i < interp::kNumColors; ++i) {
    if (!ReadsColor(program, i)) continue;
    const tex::Float4& a = reference.initial.v[size_t(i)];
    const tex::Float4& b = gpu.initial.registers.v[size_t(i)];
    if (!SameVec(a, b, exact))
      return Divergence{Divergence::Where::kInputs, 0, 0, "", "v" + std::to_string(i), a, b};
  }
  const size_t n =
      std::min({program.instructions.size(), reference.steps.size(), gpu.steps.size()});
  for (size_t k = 0; k < n; ++k) {
    const interp::TraceStep& ref = reference.steps[k];
    const GpuTraceRecord& got = gpu.steps[k];
    const size_t index = ref.index;
    if (index >= program.instructions.size()) continue;
    const ir::Instruction& inst = program.instructions[index];
    Divergence d;
    d.index = index;
    d.instruction = ir::PrintInstruction(inst);
    if (source && !inst.span.empty()) d.line = int(source->Locate(inst.span.begin).line);
    if (ir::WritesRegister(inst)) {
      const tex::Float4* a = ref.registers.Find(inst.dst.reg);
      const tex::Float4* b = got.registers.Find(inst.dst.reg);
      if (a && b && !SameVec(*a, *b, exact)) {
        d.what = ir::PrintRegister(inst.dst.reg);
        d.reference = *a;
        d.gpu = *b;
        return d;
      }
    }
    if (ir::Info(inst.op).discards() && ref.discarded != got.discarded) {
      d.what = "discard";
      d.reference = {ref.discarded ? 1.0f : 0.0f, 0, 0, 0};
      d.gpu = {got.discarded ? 1.0f : 0.0f, 0, 0, 0};
      return d;
    }
    if (ir::Info(inst.op).writes_depth() && !SameValue(ref.depth, got.depth, exact)) {
      d.what = "depth";
      d.reference = {ref.depth, 0, 0, 0};
      d.gpu = {got.depth, 0, 0, 0};
      return d;
    }
  }
  if (gpu.rgba8 && !reference.discarded && *gpu.rgba8 != reference.rgba8) {
    Divergence d;
    d.where = Divergence::Where::kOutput;
    d.what = "rgba8";
    for (size_t c = 0; c < 4; ++c) {
      d.reference[c] = float(reference.rgba8[c]);
      d.gpu[c] = float((*gpu.rgba8)[c]);
    }
    return d;
  }
  return std::nullopt;
}

std::string DescribeDivergence(const Divergence& d, const std::string& shader) {
  const std::string values =
      " is " + Floats(d.reference) + " on the reference and " + Floats(d.gpu) + " on the GPU";
  switch (d.where) {
    case Divergence::Where::kInputs:
      return "the executions diverge before the first instruction: the loaded " + d.what + values;
    case Divergence::Where::kOutput:
      return "every register agrees; the executions diverge in the output conversion: the "
             "RGBA8 code" +
             values;
    case Divergence::Where::kInstruction:
      break;
  }
  std::string where = d.line > 0 ? shader + ":" + std::to_string(d.line) + ": " : "";
  std::string what = d.what == "discard" ? "the texkill flag"
                     : d.what == "depth" ? "the depth"
                                         : d.what;
  return "the executions first diverge at " + where + "instruction " + std::to_string(d.index) +
         " `" + d.instruction + "`: " + what + values;
}

}  // namespace ps1x::compare
