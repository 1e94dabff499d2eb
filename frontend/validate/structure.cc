// Program structure: the phase marker (§2.5), texture-before-arithmetic order (§3.1), slot
// limits with their exceptions (§3.2) and the once-per-shader instructions (§3.2, §10).
#include <algorithm>

#include "frontend/validate/context.h"

namespace ps1x::validate {
namespace {

using ir::Opcode;

// One block of the slot and order rules: the whole program in 1.0-1.3, each phase in 1.4.
struct Block {
  int arith = 0;
  int texture = 0;
  int total = 0;
  int first_arith = -1;  // instruction index
  bool order_reported = false;
  bool arith_reported = false;
  bool texture_reported = false;
  bool total_reported = false;
};

struct Limits {
  int arith;
  int texture;
  int total;
};

Limits LimitsOf(int version) {
  // §3.2: 1.0 has 8 in all (tex not counted); 1.1-1.3 4 + 8; 1.4 6 + 8 per phase.
  if (version == 10) return {8, 4, 8};
  if (version == 14) return {8, 6, 14};
  return {8, 4, 12};
}

void CountSlots(Context& ctx, size_t i, Block& b, const Limits& lim) {
  const ir::Instruction& ins = ctx.At(i);
  ir::SlotCost cost = ir::SlotCostOf(ins.op, ctx.version);
  // §3.2: a co-issued pair takes one arithmetic slot; the first half pays for it. A half that
  // costs more (cmp in ps.1.2/1.3, 2 slots) makes the pair cost that much, whichever half it
  // is, so the second half pays only what it costs beyond the first.
  if (ins.coissue && ir::IsArith(ins.op)) {
    const int first = i > 0 ? ir::SlotCostOf(ctx.At(i - 1).op, ctx.version).arith : 0;
    cost.arith = uint8_t(std::max(0, int(cost.arith) - first));
  }
  b.arith += cost.arith;
  b.texture += cost.texture;
  if (cost.counts_toward_total) b.total += cost.arith + cost.texture;
  const std::string where = ctx.Is14() ? " per phase" : "";
  if (cost.arith > 0 && b.arith > lim.arith && !b.arith_reported) {
    b.arith_reported = true;
    ctx.Error(ins.mnemonic_span, codes::kArithSlots,
              "too many arithmetic instructions: " + ctx.VersionName() + " allows " +
                  std::to_string(lim.arith) + " arithmetic slots" + where + " and this reaches " +
                  std::to_string(b.arith));
  }
  if (cost.texture > 0 && b.texture > lim.texture && !b.texture_reported) {
    b.texture_reported = true;
    ctx.Error(ins.mnemonic_span, codes::kTextureSlots,
              "too many texture instructions: " + ctx.VersionName() + " allows " +
                  std::to_string(lim.texture) + " texture slots" + where + " and this reaches " +
                  std::to_string(b.texture));
  }
  // Only ps.1.0's total is tighter than texture + arithmetic.
  if (ctx.version == 10 && cost.counts_toward_total && b.total > lim.total && !b.total_reported &&
      !b.arith_reported && !b.texture_reported) {
    b.total_reported = true;
    ctx.Error(ins.mnemonic_span, codes::kTotalSlots,
              "too many instructions: ps.1.0 allows 8 slots in all (tex not counted) and this "
              "reaches " +
                  std::to_string(b.total));
  }
}

void CheckOrder(Context& ctx, size_t i, Block& b) {
  const ir::Instruction& ins = ctx.At(i);
  // nop takes no slot and belongs to neither block.
  if (ins.op == Opcode::kNop) return;
  if (ir::IsArith(ins.op)) {
    if (b.first_arith < 0) b.first_arith = static_cast<int>(i);
    return;
  }
  if (b.first_arith >= 0 && !b.order_reported) {
    b.order_reported = true;
    ctx.Error(ins.mnemonic_span, codes::kTextureAfterArith,
              std::string("texture instructions must come before arithmetic instructions") +
                  (ctx.Is14() ? " in each phase" : "") + "; move " + std::string(Mnemonic(ins)) +
                  " up")
        .notes.push_back({ctx.At(static_cast<size_t>(b.first_arith)).mnemonic_span,
                          "the first arithmetic instruction is here"});
  }
}

}  // namespace

void CheckStructure(Context& ctx) {
  const ir::Program& p = ctx.program;
  if (p.phase_index >= 0 && !ctx.Is14()) {
    ctx.Error(p.phase_span, codes::kPhaseVersion,
              "the phase marker exists only in ps.1.4; remove it");
  }
  const bool phases = ctx.Is14() && p.phase_index >= 0;
  const Limits lim = LimitsOf(ctx.version);
  Block blocks[2];
  int cmp = 0, dp4 = 0, bem = 0, texdepth = 0;
  for (size_t i = 0; i < ctx.size(); ++i) {
    if (!ctx.usable[i]) continue;
    const ir::Instruction& ins = ctx.At(i);
    const int phase = ctx.Is14() ? p.PhaseOf(i) : 2;
    Block& b = blocks[phase - 1];
    CheckOrder(ctx, i, b);
    CountSlots(ctx, i, b, lim);
    const bool old_slots = ctx.version == 12 || ctx.version == 13;
    if (ins.op == Opcode::kCmp && old_slots && ++cmp == 4) {
      ctx.Error(ins.mnemonic_span, codes::kCmpCount,
                "a " + ctx.VersionName() + " shader can use cmp at most 3 times");
    }
    if (ins.op == Opcode::kDp4 && old_slots && ++dp4 == 5) {
      ctx.Error(ins.mnemonic_span, codes::kDp4Count,
                "a " + ctx.VersionName() + " shader can use dp4 at most 4 times");
    }
    if (ins.op == Opcode::kBem) {
      if (++bem == 2) {
        ctx.Error(ins.mnemonic_span, codes::kBemCount, "bem can be used only once in a shader");
      } else if (phase != 1) {
        ctx.Error(ins.mnemonic_span, codes::kBemPhase,
                  phases ? "bem is allowed only in phase 1; move it before the phase marker"
                         : "bem needs a phase marker after it; bem is allowed only in phase 1");
      }
    }
    if (ins.op == Opcode::kTexdepth && ++texdepth == 2) {
      ctx.Error(ins.mnemonic_span, codes::kTexdepthCount,
                "texdepth can be used only once in a shader");
    }
    if ((ins.op == Opcode::kTexkill || ins.op == Opcode::kTexdepth) && ctx.Is14() && phase == 1) {
      ctx.Error(ins.mnemonic_span, codes::kPhase2Only,
                std::string(Mnemonic(ins)) + " belongs to phase 2; move it after the phase marker")
          .notes.push_back({p.phase_span, "the phase marker is here"});
    }
  }
}

}  // namespace ps1x::validate
