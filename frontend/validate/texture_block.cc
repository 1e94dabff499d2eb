// The shape of the ps.1.0-1.3 texture block (§4.4, §10): destinations in strictly increasing
// order, sources below their destination, and complete texm3x2/texm3x3 sequences. What the
// texture instructions read and write is checked in data_flow.cc.
#include <optional>

#include "frontend/validate/context.h"

namespace ps1x::validate {
namespace {

using ir::Opcode;
using ir::RegFile;

// An open texm3x2pad/texm3x3pad group.
struct TexmGroup {
  bool three = false;  // texm3x3 (two pads) or texm3x2 (one pad)
  int pads = 0;        // pads seen so far
  size_t first = 0;    // index of the first pad
};

class TextureBlock {
 public:
  explicit TextureBlock(Context& ctx) : ctx_(ctx) {}

  void Run() {
    for (size_t i = 0; i < ctx_.size(); ++i) {
      if (!ctx_.usable[i] || !ir::IsTexture(ctx_.At(i).op)) continue;
      const ir::Instruction& ins = ctx_.At(i);
      if (ins.dst.reg.file != RegFile::kTexture) continue;  // reported by registers.cc
      CheckOrder(i);
      CheckSourceBelow(ins);
      Group(i);
    }
    if (open_) Unfinished();
  }

 private:
  void CheckOrder(size_t i) {
    const ir::Instruction& ins = ctx_.At(i);
    if (prev_ && ins.dst.reg.index <= ctx_.At(*prev_).dst.reg.index) {
      const ir::Instruction& prev = ctx_.At(*prev_);
      ctx_.Error(ins.dst.span, codes::kTexDstOrder,
                 ins.dst.reg.index == prev.dst.reg.index
                     ? RegName(ins.dst.reg) +
                           " is already the destination of a texture "
                           "instruction; each t# can be written once"
                     : "texture instructions must write t# registers in increasing order, and " +
                           RegName(ins.dst.reg) + " comes after " + RegName(prev.dst.reg))
          .notes.push_back({prev.dst.span, "the previous texture destination is here"});
    }
    prev_ = i;
  }

  void CheckSourceBelow(const ir::Instruction& ins) {
    if (ins.num_src == 0) return;
    const ir::SrcOperand& src = ins.src[0];
    if (src.reg.file != RegFile::kTexture) return;
    // §4.4: every sequence is written "t(m), t(n) where m > n".
    if (src.reg.index >= ins.dst.reg.index) {
      ctx_.Error(src.span, codes::kTexSrcNotBelowDst,
                 "the source of " + std::string(Mnemonic(ins)) +
                     " must be a lower texture register than its destination " +
                     RegName(ins.dst.reg));
    }
  }

  void Unfinished() {
    const ir::Instruction& pad = ctx_.At(open_->first);
    ctx_.Error(pad.mnemonic_span, codes::kTexmIncomplete,
               open_->three ? "texm3x3pad needs a second texm3x3pad and then texm3x3tex, "
                              "texm3x3, texm3x3spec or texm3x3vspec"
                            : "texm3x2pad must be followed by texm3x2tex or texm3x2depth");
    open_.reset();
  }

  // Checks instruction i (a member of the open group) against the group's first pad.
  void CheckMember(size_t i) {
    const ir::Instruction& ins = ctx_.At(i);
    const ir::Instruction& pad = ctx_.At(open_->first);
    const int want = pad.dst.reg.index + open_->pads;
    if (ins.dst.reg.index != want) {
      ctx_.Error(ins.dst.span, codes::kTexmDstSequence,
                 "this step of the " + std::string(open_->three ? "texm3x3" : "texm3x2") +
                     " sequence must write t" + std::to_string(want))
          .notes.push_back({pad.dst.span, "the sequence starts here"});
    }
    if (ins.num_src > 0 && pad.num_src > 0 && !(ins.src[0].reg == pad.src[0].reg)) {
      ctx_.Error(ins.src[0].span, codes::kTexmSourceMismatch,
                 "every step of the sequence must read the same source " + RegName(pad.src[0].reg))
          .notes.push_back({pad.src[0].span, "the sequence starts here"});
    }
  }

  void Group(size_t i) {
    const Opcode op = ctx_.At(i).op;
    if (open_) {
      const bool next_pad = open_->three && open_->pads == 1 && op == Opcode::kTexm3x3pad;
      const bool end = open_->three ? open_->pads == 2 && IsTexm3x3End(op)
                                    : open_->pads == 1 && IsTexm3x2End(op);
      if (next_pad || end) {
        CheckMember(i);
        if (end) {
          open_.reset();
        } else {
          ++open_->pads;
        }
        return;
      }
      Unfinished();
    }
    if (IsTexmPad(op)) {
      open_ = TexmGroup{op == Opcode::kTexm3x3pad, 1, i};
      return;
    }
    if (IsTexm3x2End(op) || IsTexm3x3End(op)) {
      ctx_.Error(ctx_.At(i).mnemonic_span, codes::kTexmIncomplete,
                 std::string(Mnemonic(ctx_.At(i))) + " must follow " +
                     (IsTexm3x2End(op) ? "a texm3x2pad" : "two texm3x3pad instructions"));
    }
  }

  Context& ctx_;
  std::optional<size_t> prev_;
  std::optional<TexmGroup> open_;
};

}  // namespace

void CheckTextureBlock(Context& ctx) {
  if (ctx.Is14()) return;
  TextureBlock(ctx).Run();
}

}  // namespace ps1x::validate
