#include "runtime/compare/gpu_trace.h"

#include <cmath>
#include <cstring>

#include "backend/reflection.h"

namespace ps1x::compare {
namespace {

tex::Float4 Vec4At(std::span<const uint8_t> bytes, size_t index) {
  tex::Float4 v;
  std::memcpy(v.data(), bytes.data() + index * 16, 16);
  return v;
}

GpuTraceRecord RecordAt(std::span<const uint8_t> bytes, uint32_t k) {
  const size_t base = backend::TraceRecordBase(k);
  GpuTraceRecord rec;
  for (size_t i = 0; i < 6; ++i)
    rec.registers.r[i] = Vec4At(bytes, base + backend::kTraceSlotR + i);
  for (size_t i = 0; i < 6; ++i)
    rec.registers.t[i] = Vec4At(bytes, base + backend::kTraceSlotT + i);
  for (size_t i = 0; i < 2; ++i)
    rec.registers.v[i] = Vec4At(bytes, base + backend::kTraceSlotV + i);
  const tex::Float4 state = Vec4At(bytes, base + backend::kTraceSlotState);
  rec.discarded = state[0] != 0;
  rec.depth = state[1];
  rec.depth_written = state[2] != 0;
  return rec;
}

}  // namespace

Result<GpuTrace> DecodeGpuTrace(std::span<const uint8_t> bytes, size_t instructions) {
  const size_t vec4s = backend::TraceVec4Count(uint32_t(instructions));
  if (instructions > 4096 || bytes.size() < vec4s * 16) {
    return Error{ErrorKind::kInvalidRequest,
                 "the trace buffer holds " + std::to_string(bytes.size()) + " bytes, a trace of " +
                     std::to_string(instructions) + " instructions needs " +
                     std::to_string(vec4s * 16)};
  }
  const tex::Float4 header = Vec4At(bytes, 0);
  if (header[0] != 1.0f)
    return Error{ErrorKind::kInvalidRequest,
                 "the traced fragment did not run (the pixel was not drawn)"};
  if (header[1] != float(instructions))
    return Error{ErrorKind::kInvalidRequest,
                 "the trace buffer is for a program of a different length"};
  GpuTrace t;
  t.initial = RecordAt(bytes, 0);
  for (uint32_t k = 1; k <= instructions; ++k) t.steps.push_back(RecordAt(bytes, k));
  const size_t end = backend::TraceRecordBase(uint32_t(instructions) + 1);
  const tex::Float4 state = Vec4At(bytes, end);
  t.completed = state[3] == 1.0f;
  t.end.registers = t.steps.empty() ? t.initial.registers : t.steps.back().registers;
  t.end.discarded = state[0] != 0;
  t.end.depth = state[1];
  t.end.depth_written = state[2] != 0;
  if (t.completed && !t.end.discarded) {
    const tex::Float4 codes = Vec4At(bytes, end + 1);
    std::array<uint8_t, 4> rgba8{};
    bool valid = true;
    for (size_t c = 0; c < 4; ++c) {
      if (!(codes[c] >= 0 && codes[c] <= 255) || codes[c] != std::floor(codes[c])) valid = false;
      rgba8[c] = valid ? uint8_t(codes[c]) : 0;
    }
    if (valid) t.rgba8 = rgba8;
  }
  return t;
}

}  // namespace ps1x::compare
