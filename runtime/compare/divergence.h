// The first instruction where the GPU and the reference interpreter diverge on one pixel:
// the GPU's trace (the traced variant's register dumps, gpu_trace.h) against the
// interpreter's TracePixel on the same inputs, instruction by instruction.
//
// At each instruction the register it writes is compared (texkill: the discard flag;
// texdepth, texm3x2depth: the depth; the pads and nop write nothing visible). Before the
// first instruction the loaded colours v0/v1 the shader reads are compared; after the last,
// the RGBA8 output codes. Values are compared bit for bit in profiles that clamp or quantize
// (+0 and -0 count as equal, as do two NaNs), and within a relative 2^-16 (of the larger
// magnitude, at least 1) in `float`.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "frontend/ir/program.h"
#include "frontend/source.h"
#include "runtime/compare/gpu_trace.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::compare {

struct Divergence {
  enum class Where { kInputs, kInstruction, kOutput };
  Where where = Where::kInstruction;
  size_t index = 0;         ///< the instruction (kInstruction)
  int line = 0;             ///< 1-based source line, 0 when unknown
  std::string instruction;  ///< canonical text (kInstruction)
  std::string what;         ///< "r0", "t1", "v0", "discard", "depth", "rgba8"
  tex::Float4 reference{};
  tex::Float4 gpu{};
};

/// Relative tolerance of register values in profiles that neither clamp nor quantize.
inline constexpr float kFloatRegisterTolerance = 1.0f / 65536.0f;

/// Whether two register values agree (see above).
bool SameValue(float reference, float gpu, bool exact);

/// The first divergence of the two traces of `program`, or nullopt when they agree
/// everywhere. `source` (may be null) gives line numbers.
std::optional<Divergence> FindDivergence(const ir::Program& program, const SourceFile* source,
                                         const interp::Trace& reference, const GpuTrace& gpu,
                                         bool exact);

/// One sentence: "the executions first diverge at SHADER:LINE: `add r1, r0, v0`: r1 is
/// (...) on the reference and (...) on the GPU".
std::string DescribeDivergence(const Divergence& d, const std::string& shader);

}  // namespace ps1x::compare
