// Co-issue rules (§5.5, §10; read ports across a pair §2.2). The second half of a pair is the
// instruction with `coissue` set; its partner is the instruction before it.
#include <array>

#include "frontend/validate/context.h"

namespace ps1x::validate {
namespace {

using ir::Opcode;

bool NeverPaired(Opcode op) {
  return ir::Info(op).never_paired();
}

bool HasColour(ir::WriteMask m) {
  return (m & ir::kMaskRgb) != 0;
}
bool HasAlpha(ir::WriteMask m) {
  return (m & ir::kMaskA) != 0;
}

// Returns false when the pair is malformed enough that its other rules say nothing useful.
bool CheckPartner(Context& ctx, size_t i) {
  const ir::Instruction& ins = ctx.At(i);
  if (ir::IsTexture(ins.op)) {
    ctx.Error(ins.span, codes::kCoissueOpcode,
              "texture instructions cannot be co-issued; remove the '+'");
    return false;
  }
  const bool at_block_start =
      i == 0 || (ctx.program.phase_index >= 0 && static_cast<int>(i) == ctx.program.phase_index);
  if (at_block_start || ir::IsTexture(ctx.At(i - 1).op)) {
    ctx.Error(ins.span, codes::kCoissueNoPartner,
              "the first arithmetic instruction cannot be co-issued; remove the '+'");
    return false;
  }
  const ir::Instruction& prev = ctx.At(i - 1);
  if (prev.coissue) {
    ctx.Error(ins.span, codes::kCoissueChain,
              "a pair has only two halves; the previous instruction is already co-issued");
    return false;
  }
  if (!ctx.usable[i - 1]) return false;
  for (const ir::Instruction* half : {&prev, &ins}) {
    if (NeverPaired(half->op)) {
      ctx.Error(half->mnemonic_span, codes::kCoissueOpcode,
                std::string(Mnemonic(*half)) + " cannot be co-issued");
      return false;
    }
  }
  return true;
}

// §10 also says that the partner of a dp3 writes alpha only: dp3 may not write alpha here,
// so it is the colour half, and the pipe rules below make its partner the alpha half.
void CheckHalves(Context& ctx, size_t i) {
  const ir::Instruction& a = ctx.At(i - 1);
  const ir::Instruction& b = ctx.At(i);
  const bool dp3a = a.op == Opcode::kDp3, dp3b = b.op == Opcode::kDp3;
  if (dp3a && dp3b) {
    ctx.Error(b.mnemonic_span, codes::kCoissueTwoDp3, "two dp3 instructions cannot be paired");
    return;
  }
  for (const ir::Instruction* half : {&a, &b}) {
    if (half->op == Opcode::kDp3 && HasAlpha(half->dst.mask)) {
      ctx.Error(half->dst.span, codes::kCoissueDp3Alpha,
                "a co-issued dp3 cannot write alpha; write .rgb");
      return;
    }
  }
  for (const ir::Instruction* half : {&a, &b}) {
    if (HasColour(half->dst.mask) && HasAlpha(half->dst.mask)) {
      ctx.Error(half->dst.span, codes::kCoissueBothPipes,
                "each half of a pair writes either colour or alpha, not both; use .rgb or .a");
      return;
    }
  }
  if (HasColour(a.dst.mask) == HasColour(b.dst.mask)) {
    ctx.Error(b.dst.span, codes::kCoissueSamePipe,
              HasColour(a.dst.mask)
                  ? "both halves of the pair write colour; one half must write only .a"
                  : "both halves of the pair write alpha; one half must write colour");
    return;
  }
  if (ctx.version == 10 && !(a.dst.reg == b.dst.reg)) {
    ctx.Error(
        b.dst.span, codes::kCoissueDst10,
        "both halves of a ps.1.0 pair must write the same register, here " + RegName(a.dst.reg));
  }
}

void CheckPairPorts(Context& ctx, size_t i) {
  // §2.2: at most three different registers of one type across both halves.
  std::array<std::array<bool, 256>, 4> seen{};
  std::array<int, 4> count{};
  for (size_t k : {i - 1, i}) {
    const ir::Instruction& ins = ctx.At(k);
    for (int j = 0; j < ins.num_src; ++j) {
      const ir::Register reg = ins.src[j].reg;
      const int f = static_cast<int>(reg.file) & 3;
      if (seen[f][reg.index]) continue;
      seen[f][reg.index] = true;
      if (++count[f] == 4) {
        ctx.Error(ins.src[j].span, codes::kCoissueReadPorts,
                  "a co-issued pair can read at most 3 different registers of one type and " +
                      RegName(reg) + " is a fourth");
      }
    }
  }
}

}  // namespace

void CheckCoissue(Context& ctx) {
  for (size_t i = 0; i < ctx.size(); ++i) {
    if (!ctx.At(i).coissue || !ctx.usable[i]) continue;
    if (!CheckPartner(ctx, i)) continue;
    CheckHalves(ctx, i);
    CheckPairPorts(ctx, i);
  }
}

}  // namespace ps1x::validate
