#include "backend/glsl/trace.h"

#include "backend/glsl/instructions.h"
#include "backend/glsl/operands.h"
#include "frontend/ir/analysis.h"

namespace ps1x::glsl {
namespace {

std::string Store(uint32_t index, const std::string& value) {
  return std::string("    ") + kTraceInstance + ".regs[" + std::to_string(index) + "] = " + value +
         ";\n";
}

std::string Guarded(const std::string& stores) {
  return std::string("  if (") + kTraceHere + ") {\n" + stores + "  }\n";
}

}  // namespace

backend::TraceUse TraceUseFor(const ir::Program& program, const TraceOptions& trace) {
  backend::TraceUse use;
  use.present = true;
  use.instructions = uint32_t(program.instructions.size());
  use.size = 16 * backend::TraceVec4Count(use.instructions);
  use.x = trace.x;
  use.y = trace.y;
  return use;
}

std::string TraceWriter::Declarations() const {
  return "layout(std430, set = " + std::to_string(reflection_.trace.set) +
         ", binding = " + std::to_string(reflection_.trace.binding) +
         ") buffer Ps1xTrace {\n"
         "  vec4 regs[];  // header, one record of 16 per instruction, end state, output\n"
         "} " +
         kTraceInstance + ";\n";
}

bool TraceWriter::DepthWrittenBy(size_t end) const {
  return ir::WritesDepthBefore(program_, end);
}

std::string TraceWriter::State(bool depth_written, const char* last) const {
  const std::string killed =
      reflection_.discards ? std::string("(") + kKilledFlag + " ? 1.0 : 0.0)" : "0.0";
  return "vec4(" + killed + ", " + (depth_written ? "gl_FragDepth, 1.0" : "0.0, 0.0") + ", " +
         last + ")";
}

std::string TraceWriter::Record(uint32_t k, bool depth_written) const {
  const uint32_t base = backend::TraceRecordBase(k);
  const int version = program_.version.code();
  std::string out;
  for (int i = 0; i < 6; ++i)
    if (lowered_.temps & (1u << i))
      out += Store(base + backend::kTraceSlotR + uint32_t(i), "R" + std::to_string(i));
  for (int i = 0; i < 6; ++i) {
    const uint32_t slot = base + backend::kTraceSlotT + uint32_t(i);
    if (version < 14) {
      if (lowered_.textures & (1u << i)) out += Store(slot, "T" + std::to_string(i));
    } else if (reflection_.FindInput(backend::InputUse::Kind::kTexcoord, i) ||
               lowered_.known_texcoords[size_t(i)]) {
      out += Store(slot, TexcoordInputName(i));
    }
  }
  for (int i = 0; i < 2; ++i)
    if (lowered_.colors & (1u << i))
      out += Store(base + backend::kTraceSlotV + uint32_t(i), "V" + std::to_string(i));
  out += Store(base + backend::kTraceSlotState, State(depth_written, "0.0"));
  return out;
}

std::string TraceWriter::Prologue() const {
  const std::string x = std::to_string(trace_.x), y = std::to_string(trace_.y);
  std::string out = "  // trace: the registers of pixel (" + x + ", " + y + ") into " +
                    kTraceInstance + ".regs\n";
  out += std::string("  bool ") + kTraceHere + " = all(equal(gl_FragCoord.xy, vec2(" + x + ".5, " +
         y + ".5)));\n";
  out += Guarded(
      Store(0, "vec4(1.0, " + std::to_string(program_.instructions.size()) + ".0, 0.0, 0.0)") +
      Record(0, false));
  return out;
}

std::string TraceWriter::AfterGroup(const IssueGroup& g) const {
  const bool depth = DepthWrittenBy(g.first + g.count);
  std::string stores;
  for (size_t k = 0; k < g.count; ++k) stores += Record(uint32_t(g.first + k + 1), depth);
  return Guarded(stores);
}

std::string TraceWriter::BeforeEpilogue() const {
  const uint32_t n = uint32_t(program_.instructions.size());
  return Guarded(Store(backend::TraceRecordBase(n + 1),
                       State(DepthWrittenBy(program_.instructions.size()), "1.0")));
}

std::string TraceWriter::AfterEpilogue(const std::string& codes) const {
  const uint32_t n = uint32_t(program_.instructions.size());
  return Guarded(Store(backend::TraceRecordBase(n + 1) + 1, codes));
}

}  // namespace ps1x::glsl
