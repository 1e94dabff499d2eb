// The tiled executor's plan (tiled_executor.cc, docs/interpreter.md): the program decided once
// into steps, each naming its kernels (tiled_kernels.h) for its source modifiers, its
// operation and its result pipeline, so that no per-pixel or per-tile decision is left but the
// texture lookups.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "frontend/ir/program.h"
#include "runtime/interpreter/internal.h"
#include "runtime/interpreter/tiled_inputs.h"
#include "runtime/interpreter/tiled_kernels.h"

namespace ps1x::interp::tiled {

enum class Kind : uint8_t { kPerChannel, kDp3, kDp4, kBem, kTexture };

// A source operand: the register, its swizzle and the kernel of its modifier.
struct SrcPlan {
  ir::Register reg;
  int comp[4] = {0, 1, 2, 3};
  tiled::ModKernel mod = nullptr;  // null: the stored value is read as it is
  uint8_t channels = 0;            // the channels the operation reads (bit per channel)
};

// One instruction (or one half of a co-issued pair) with everything decided.
struct Step {
  const ir::Instruction* inst = nullptr;
  Kind kind = Kind::kPerChannel;
  bool pair_first = false;  // this and the next step are a co-issued pair
  bool direct = false;      // a per-channel step that writes the destination in place
  SrcPlan src[ir::kMaxSources];
  tiled::OpKernel op = nullptr;
  int op_src[3] = {0, 1, 2};  // which source feeds each operand of `op`
  FinishKernel finish = nullptr;
  FusedKernel fused = nullptr;  // a per-channel step's op and finish in one, where there is one
  // A texture step's fetch quantization and finish in one (with Plan::quantize's parameters),
  // where they commute; null: the stage's fetch quantization, then `finish`.
  FinishKernel fetch_finish = nullptr;
  FinishParams params;
};

// The program once planned, shared by every worker.
struct Plan {
  const KernelTable* k = nullptr;
  std::vector<Step> steps;
  std::array<uint8_t, 4> used{};  // per RegFile, bit i: register i is referenced
  // Per RegFile (r# and t#), bit i: a step may read register i's starting value (r#: 0, t#:
  // its coordinates), which each tile then loads.
  std::array<uint8_t, 4> starts{};
  uint8_t tc_used = 0;    // TC(i) sets the program reads
  uint8_t written_v = 0;  // v# registers some instruction writes
  FinishKernel load_color = nullptr;
  GradientFinishKernel color_gradient = nullptr;  // load_color fused, where there is one
  FinishKernel fetch_quantize = nullptr;          // null: fetches are not quantized
  // The fetch quantization of each stage's tile: fetch_quantize, or its bounded form where the
  // stage's texture format bounds the values (null where fetch_quantize is).
  std::array<FinishKernel, kMaxStages> stage_fetch_quantize{};
  FinishParams quantize;  // the model's Quantize (and range)
  bool texcoord_quantize = false;
  FinishKernel texcoord_kernel = nullptr;  // the texcoord quantization, where there is one
  bool any_texture = false;
  tiled::TileInputs inputs;  // the gradient inputs' tables
  // The colour gradients finished ahead along an axis (where color_gradient is set).
  std::array<std::optional<FinishedGradient>, kNumColors> finished_colors;
};

/// Plans `prep`'s program for the kernels of `k`. `optimize`: leave out each range clamp side
/// and quantization that the value analysis (frontend/semantics/value_analysis.h) proves
/// cannot change the value.
Plan MakePlan(const detail::Prepared& prep, const KernelTable& k, bool optimize);

}  // namespace ps1x::interp::tiled
