// The traced variant of a generated shader: stores of the register file into the trace
// buffer (backend/reflection.h kTraceBinding and its layout) after every instruction, made
// only by the fragment at the traced pixel. The stores read the register variables and
// write nothing else, so the shader's arithmetic and its output are unchanged.
#pragma once

#include <string>

#include "backend/glsl/lower.h"
#include "backend/glsl/writer.h"
#include "backend/reflection.h"
#include "frontend/ir/program.h"

namespace ps1x::glsl {

/// The name of the trace buffer instance (`ps1x_trace`, member `regs`).
inline constexpr const char* kTraceInstance = "ps1x_trace";
/// The flag that is true only in the traced fragment.
inline constexpr const char* kTraceHere = "ps1x_trace_here";

/// The trace buffer's reflection for `program` traced at `trace`.
backend::TraceUse TraceUseFor(const ir::Program& program, const TraceOptions& trace);

class TraceWriter {
 public:
  TraceWriter(const ir::Program& program, const LoweredProgram& lowered,
              const backend::Reflection& reflection, const TraceOptions& trace)
      : program_(program), lowered_(lowered), reflection_(reflection), trace_(trace) {}

  /// The storage buffer declaration.
  std::string Declarations() const;
  /// After the prologue: the pixel test, the header and record 0.
  std::string Prologue() const;
  /// After issue group `g`: the record of each of its instructions.
  std::string AfterGroup(const IssueGroup& g) const;
  /// Before the epilogue: the end state.
  std::string BeforeEpilogue() const;
  /// After the epilogue: the output record of the codes `codes` (an expression; the
  /// epilogue's `k` where it computes them).
  std::string AfterEpilogue(const std::string& codes) const;

 private:
  // The stores of record `k`; `depth_written`: gl_FragDepth has been written before it.
  std::string Record(uint32_t k, bool depth_written) const;
  std::string State(bool depth_written, const char* last) const;
  bool DepthWrittenBy(size_t end) const;

  const ir::Program& program_;
  const LoweredProgram& lowered_;
  const backend::Reflection& reflection_;
  TraceOptions trace_;
};

}  // namespace ps1x::glsl
