// What the interpreter's two executors share (not part of the interface): the prepared
// program and the entry points of each executor.
//
// - The simple executor (simple_executor.cc) runs one instruction at a time over a batch of
//   64 pixels with a loop per lane; it is the executor TracePixel uses and the reference the
//   tiled executor is tested against (Options::engine = Engine::kSimple).
// - The tiled executor (tiled_executor.cc, docs/interpreter.md) plans the program once into
//   kernels chosen per (opcode, modifiers, mask, result pipeline), runs them over tiles of
//   pixels with SIMD loops, and spreads the tiles over a pool of threads.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "runtime/interpreter/interpreter.h"

namespace ps1x::interp::detail {

/// What every thread shares: the program, the model and the loaded constants.
struct Prepared {
  const ir::Program* program = nullptr;
  const NumericModel* model = nullptr;
  const Inputs* inputs = nullptr;
  int version = 11;
  std::array<Float4, kNumConstants> constants{};
  bool writes_depth = false;
  bool reads_colors = false;     // some source is a v#
  bool reads_texcoords = false;  // a texture instruction or a t# source
};

/// Verifies the program and the inputs and fills `prep`; an empty string or the message.
std::string Prepare(const ir::Program& program, const NumericModel& model, const Inputs& in,
                    Prepared* prep);

/// The value of input `in` of `all` at `pixel` (y * width + x).
inline Float4 InputAt(const Inputs& all, const PixelInput& in, size_t pixel) {
  if (!in.pixels.empty()) return in.pixels[pixel];
  if (!in.gradient) return in.value;
  const size_t w = size_t(all.width);
  return in.gradient->At(int(pixel % w), int(pixel / w), all.width, all.height);
}

/// The simple executor over the whole image on `threads` threads (`out->color` as RunTiled).
void RunSimple(const Prepared& prep, Output* out, int threads);
/// The simple executor for one pixel, recording the trace.
void TraceSimple(const Prepared& prep, size_t pixel, Trace* trace);
/// The tiled executor over the whole image on `threads` threads (`optimize` as
/// Options::optimize); `baseline_simd` forces the
/// kernels of the baseline instruction set. `out->color` is written unless it is empty.
void RunTiled(const Prepared& prep, Output* out, int threads, bool baseline_simd, bool optimize);

}  // namespace ps1x::interp::detail
