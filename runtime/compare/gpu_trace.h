// The GPU side of a single-pixel trace: the register file the traced variant of the
// generated shader (glsl::Options::trace) stored after each instruction, decoded from the
// trace buffer (layout in backend/reflection.h, kTraceBinding).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "frontend/support/result.h"
#include "runtime/interpreter/interpreter.h"

namespace ps1x::compare {

/// The state after one instruction. Only r, t and v are stored (constants never change);
/// a register the shader does not touch reads as zero.
struct GpuTraceRecord {
  interp::RegisterFile registers;
  bool discarded = false;  ///< the texkill flag so far
  bool depth_written = false;
  float depth = 0;
};

struct GpuTrace {
  GpuTraceRecord initial;                       ///< after loading the inputs
  std::vector<GpuTraceRecord> steps;            ///< one per instruction, in program order
  bool completed = false;                       ///< the shader reached its end
  GpuTraceRecord end;                           ///< the state at the end (when completed)
  std::optional<std::array<uint8_t, 4>> rgba8;  ///< the output codes, when the pixel survived
};

/// Decodes the bytes of a trace buffer of a program with `instructions` instructions.
/// Fails (ErrorKind::kInvalidRequest) when the buffer is too short, or when the traced
/// fragment never ran (the header is still zero: the pixel was not drawn).
Result<GpuTrace> DecodeGpuTrace(std::span<const uint8_t> bytes, size_t instructions);

}  // namespace ps1x::compare
