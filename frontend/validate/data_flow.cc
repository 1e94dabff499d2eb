// What each instruction reads and writes, per register component (§2.3, §2.6, §10):
// reads of unwritten r#/t# components, the ps.1.4 alpha loss at the phase marker, r0 fully
// written at the end, the ps.1.0-1.3 texture-register life cycle (unreadable pad/texkill/depth
// results, one level of dependent read, texbem results, the ps.1.0 read rules, texbem source
// rereads), negation of saturated values (1.0/1.1), and the ps.1.4 texture destinations and
// dependent reads.
//
// The halves of a co-issued pair read their sources before either writes (§5.5), so a pair
// is processed as "all reads, then all writes".
#include <algorithm>
#include <array>
#include <optional>

#include "frontend/validate/context.h"

namespace ps1x::validate {
namespace {

using ir::Opcode;
using ir::RegFile;

constexpr int kLostAtPhase = -2;

struct Component {
  int writer = -1;   // instruction index of the last write; -1 while unwritten
  bool sat = false;  // the last write used _sat
  int lost = -1;     // why it is unwritten again: kLostAtPhase, or the texcrd that lost it
};

struct RegState {
  std::array<Component, 4> comp;
  ir::WriteMask reported = 0;  // unwritten components already reported (no cascades)
  // ps.1.0-1.3 t# registers.
  int tex_writer = -1;      // the texture instruction that last wrote it
  bool unreadable = false;  // written by texkill, a pad or texm3x2depth
  bool depth = false;       // written by texm3x2depth
  int level = 0;            // dependent-read depth of the value (tex/texcoord: 0)
  bool from_texbem = false;
  int tex_reader = -1;     // first texture instruction that read it
  int texbem_reader = -1;  // first texbem/texbeml that read it
  bool rule_reported = false;
  // ps.1.4: the texture instruction of the current phase that wrote it.
  int phase_tex_writer = -1;

  ir::WriteMask Written() const {
    ir::WriteMask m = 0;
    for (int c = 0; c < 4; ++c)
      if (comp[c].writer >= 0) m |= 1 << c;
    return m;
  }
};

class DataFlow {
 public:
  explicit DataFlow(Context& ctx) : ctx_(ctx) {}

  void Run() {
    const ir::Program& p = ctx_.program;
    for (size_t i = 0; i < ctx_.size();) {
      if (ctx_.Is14() && p.phase_index >= 0 && static_cast<int>(i) == p.phase_index) {
        EnterPhase2();
      }
      size_t end = i + 1;
      // Only a well-formed pair is read as one; coissue.cc reports the others.
      if (end < ctx_.size() && ctx_.At(end).coissue && !ctx_.At(i).coissue &&
          ir::IsArith(ctx_.At(i).op) && ir::IsArith(ctx_.At(end).op) &&
          !(p.phase_index >= 0 && static_cast<int>(end) == p.phase_index)) {
        ++end;
      }
      for (size_t k = i; k < end; ++k) Reads(k);
      for (size_t k = i; k < end; ++k) Writes(k);
      i = end;
    }
    CheckOutput();
  }

 private:
  RegState* Lookup(ir::Register reg) {
    if (reg.index >= RegisterCount(reg.file, ctx_.version)) return nullptr;
    if (reg.file == RegFile::kTemp) return &temps_[reg.index];
    if (reg.file == RegFile::kTexture && !ctx_.Is14()) return &textures_[reg.index];
    return nullptr;
  }

  const ir::Instruction& At(int i) const { return ctx_.At(static_cast<size_t>(i)); }

  // The first instruction after `from` that writes one of `mask` of `reg`.
  std::optional<size_t> LaterWrite(ir::Register reg, ir::WriteMask mask, size_t from) const {
    for (size_t k = from + 1; k < ctx_.size(); ++k) {
      const ir::Instruction& ins = ctx_.At(k);
      if (ins.has_dst && ins.dst.reg == reg && (WrittenMask(ins) & mask)) return k;
    }
    return std::nullopt;
  }

  void EnterPhase2() {
    // §2.3/§2.5: the alpha of every temporary does not survive the phase marker.
    for (RegState& r : temps_) {
      Component& a = r.comp[3];
      if (a.writer >= 0) a = {-1, false, kLostAtPhase};
      r.reported &= ~ir::kMaskA;
      r.phase_tex_writer = -1;
    }
  }

  // The r5-after-texdepth rule (§4.5); true when the use was reported.
  bool UsesR5AfterTexdepth(ir::Register reg, Span span) {
    if (texdepth_ < 0 || r5_reported_ || !(reg == ir::Register{RegFile::kTemp, 5})) return false;
    r5_reported_ = true;
    ctx_.Error(span, codes::kTexdepthR5Reused, "r5 cannot be used after texdepth")
        .notes.push_back({At(texdepth_).mnemonic_span, "texdepth is here"});
    return true;
  }

  // Reports the components of `mask` that are unwritten; returns the unreported missing ones.
  void ReportUnwritten(size_t k, ir::Register reg, RegState& r, ir::WriteMask mask, Span span,
                       uint16_t code) {
    const ir::WriteMask missing = mask & ~r.Written() & ~r.reported;
    if (missing == 0) return;
    r.reported |= missing;
    const std::string what = RegName(reg) + "." + ComponentNames(missing);
    bool all_phase = true;
    int texcrd = -1;
    for (int c = 0; c < 4; ++c) {
      if (!(missing & (1 << c))) continue;
      if (r.comp[c].lost != kLostAtPhase) all_phase = false;
      if (r.comp[c].lost >= 0) texcrd = r.comp[c].lost;
    }
    if (all_phase && reg.file == RegFile::kTemp) {
      ctx_.Error(span, codes::kAlphaLostAtPhase,
                 what +
                     " does not survive the phase marker; write it again in phase 2 before "
                     "reading it")
          .notes.push_back({ctx_.program.phase_span, "the phase marker is here"});
      return;
    }
    if (texcrd >= 0) {
      ctx_.Error(span, code,
                 what + " is undefined after a texcrd that writes .rg; write it before reading it")
          .notes.push_back({At(texcrd).dst.span, "the texcrd is here"});
      return;
    }
    const std::optional<size_t> later = LaterWrite(reg, missing, k);
    // The whole register is named without components: "r1", "r1.a".
    const std::string name =
        RegName(reg) + ((mask & ~r.Written()) == ir::kMaskAll ? "" : "." + ComponentNames(missing));
    std::string message;
    if (code == codes::kReadUndefinedTexture) {
      message = later ? name + " is read before a texture instruction defines it"
                      : name + " is read but no texture instruction defines it";
    } else {
      message = name + (later ? " is read before it is written" : " is read but never written");
    }
    Diagnostic& d = ctx_.Error(span, code, std::move(message));
    if (later) d.notes.push_back({ctx_.At(*later).dst.span, "the first write is here"});
  }

  // §10: ps.1.0/1.1 cannot negate a value whose last writer saturated it.
  void CheckNegateSaturated(const RegState& r, const ir::SrcOperand& src, ir::WriteMask mask) {
    if (ctx_.version > 11 || !IsNegating(src.mod)) return;
    for (int c = 0; c < 4; ++c) {
      if (!(mask & (1 << c)) || r.comp[c].writer < 0 || !r.comp[c].sat) continue;
      ctx_.Error(src.span, codes::kNegateSaturated,
                 ctx_.VersionName() + " cannot negate " + RegName(src.reg) +
                     ", whose last write used _sat")
          .notes.push_back({At(r.comp[c].writer).dst.span, "the saturated write is here"});
      return;
    }
  }

  void ReadTemp(size_t k, ir::Register reg, ir::WriteMask mask, const ir::SrcOperand* src,
                Span span) {
    RegState* r = Lookup(reg);
    if (!r) return;
    if (UsesR5AfterTexdepth(reg, span)) return;
    ReportUnwritten(k, reg, *r, mask, span, codes::kReadUnwritten);
    if (src) CheckNegateSaturated(*r, *src, mask);
  }

  // ps.1.4 texld from r(n) (§2.5, §10).
  void TexldSource(size_t k, const ir::SrcOperand& src) {
    RegState* r = Lookup(src.reg);
    if (!r || ctx_.program.PhaseOf(k) == 1) return;  // phase 1: reported by registers.cc
    if (UsesR5AfterTexdepth(src.reg, src.span)) return;
    // The coordinates are r(n).xyz; any other selector was reported by modifiers.cc.
    const ir::WriteMask mask = ir::kMaskRgb;
    const int phase_start = std::max(ctx_.program.phase_index, 0);
    for (int c = 0; c < 4; ++c) {
      const int w = r->comp[c].writer;
      if (!(mask & (1 << c)) || w < phase_start || !ir::IsTexture(At(w).op)) continue;
      ctx_.Error(src.span, codes::kDependentReadSameBlock,
                 "texld cannot read " + RegName(src.reg) +
                     " in the texture block that writes it; a dependent read needs a value "
                     "from phase 1")
          .notes.push_back({At(w).dst.span, RegName(src.reg) + " is written here"});
      return;
    }
    const ir::WriteMask missing = mask & ~r->Written() & ~r->reported;
    if (missing == 0) return;
    r->reported |= missing;
    const std::string name = RegName(src.reg);
    ctx_.Error(src.span, codes::kTexldRegSourceUnwritten,
               ctx_.program.phase_index < 0
                   ? "texld reads " + name +
                         ".rgb as coordinates, which only phase 1 of a "
                         "two-phase shader can provide; add a phase marker"
                   : "texld reads " + name + ".rgb as coordinates but phase 1 does not write " +
                         name + "." + ComponentNames(missing));
  }

  // A ps.1.0-1.3 t# source.
  void ReadTexture(size_t k, int j) {
    const ir::Instruction& ins = ctx_.At(k);
    const ir::SrcOperand& src = ins.src[j];
    RegState* t = Lookup(src.reg);
    if (!t) return;
    const bool tex_op = ir::IsTexture(ins.op);
    // t(n) with n >= m is reported by texture_block.cc.
    if (tex_op && ins.dst.reg.file == RegFile::kTexture && src.reg.index >= ins.dst.reg.index) {
      return;
    }
    if (t->unreadable) {
      if (t->rule_reported) return;
      t->rule_reported = true;
      const ir::Instruction& w = At(t->tex_writer);
      ctx_.Error(src.span, codes::kUnreadableTexResult,
                 RegName(src.reg) + " holds no readable value after " + std::string(Mnemonic(w)) +
                     "; do not read it")
          .notes.push_back({w.dst.span, "it is written here"});
      return;
    }
    const ir::WriteMask mask = ReadMask(ins, j);
    if (mask & ~t->Written()) {
      ReportUnwritten(k, src.reg, *t, mask, src.span, codes::kReadUndefinedTexture);
      return;
    }
    if (tex_op) {
      if (t->from_texbem) {
        ctx_.Error(src.span, codes::kTexbemFeedsTexture,
                   "the result of " + std::string(Mnemonic(At(t->tex_writer))) +
                       " cannot be read by another texture instruction")
            .notes.push_back({At(t->tex_writer).dst.span, "it is written here"});
      } else if (t->level >= 1) {
        ctx_.Error(src.span, codes::kDependentReadDepth,
                   RegName(src.reg) +
                       " already holds a dependent read and ps.1.x allows only "
                       "one level of them")
            .notes.push_back({At(t->tex_writer).dst.span, "it is written here"});
      }
      if (t->texbem_reader >= 0 && !IsTexbem(ins.op)) Reread(*t, src.span);
      if (t->tex_reader < 0) t->tex_reader = static_cast<int>(k);
      if (IsTexbem(ins.op) && t->texbem_reader < 0) t->texbem_reader = static_cast<int>(k);
      return;
    }
    if (ctx_.version == 10 && t->tex_reader >= 0) {
      if (!t->rule_reported) {
        t->rule_reported = true;
        ctx_.Error(src.span, codes::kTexReadByBoth10,
                   "in ps.1.0 a texture register read by a texture instruction cannot also be "
                   "read by arithmetic")
            .notes.push_back({At(t->tex_reader).src[0].span,
                              "the texture instruction reads it "
                              "here"});
      }
    } else if (t->texbem_reader >= 0) {
      Reread(*t, src.span);
    }
    CheckNegateSaturated(*t, src, mask);
  }

  // §4.4/§10 (D9 only): a register read by texbem/texbeml is read only by texbem/texbeml.
  void Reread(RegState& t, Span span) {
    if (ctx_.version == 10 || t.rule_reported) return;
    t.rule_reported = true;
    ctx_.D9Rule(span, codes::kTexbemSourceReread,
                "the D3D9 documentation does not allow reading a texbem source again except "
                "with texbem or texbeml")
        .notes.push_back({At(t.texbem_reader).src[0].span, "texbem reads it here"});
  }

  void Reads(size_t k) {
    if (!ctx_.usable[k]) return;
    const ir::Instruction& ins = ctx_.At(k);
    if (ctx_.Is14() && ins.op == Opcode::kTexkill && ins.dst.reg.file == RegFile::kTemp) {
      // §10: a ps.1.4 texkill of r# tests (reads) rgb.
      ReadTemp(k, ins.dst.reg, ir::kMaskRgb, nullptr, ins.dst.span);
    }
    // A second texdepth is reported by structure.cc, not as a use of r5 after the first.
    if (ins.op == Opcode::kTexdepth && texdepth_ < 0 &&
        ins.dst.reg == ir::Register{RegFile::kTemp, 5}) {
      ReadTemp(k, ins.dst.reg, ir::kMaskRg, nullptr, ins.dst.span);  // depth = r5.r / r5.g
    }
    for (int j = 0; j < ins.num_src; ++j) {
      const ir::SrcOperand& src = ins.src[j];
      if (src.reg.file == RegFile::kTemp) {
        if (ins.op == Opcode::kTexld) {
          TexldSource(k, src);
        } else {
          ReadTemp(k, src.reg, ReadMask(ins, j), &src, src.span);
        }
      } else if (src.reg.file == RegFile::kTexture && !ctx_.Is14()) {
        ReadTexture(k, j);
      }
    }
  }

  void WriteComponents(RegState& r, size_t k, ir::WriteMask mask, bool sat) {
    for (int c = 0; c < 4; ++c)
      if (mask & (1 << c)) r.comp[c] = {static_cast<int>(k), sat, -1};
    r.reported &= ~mask;
  }

  void WriteTexture(size_t k, RegState& t) {
    const ir::Instruction& ins = ctx_.At(k);
    if (!ir::IsTexture(ins.op)) {
      if (t.depth) {
        ctx_.Error(ins.dst.span, codes::kTexm3x2depthRewrite,
                   RegName(ins.dst.reg) +
                       " holds the texm3x2depth result and cannot be written "
                       "again")
            .notes.push_back({At(t.tex_writer).dst.span, "texm3x2depth writes it here"});
        t.depth = false;
      }
      WriteComponents(t, k, ins.dst.mask, ins.saturate);
      t.unreadable = false;
      return;
    }
    t.tex_writer = static_cast<int>(k);
    if (ins.op == Opcode::kTexkill || IsTexmPad(ins.op) || ins.op == Opcode::kTexm3x2depth) {
      t.unreadable = true;
      t.depth = ins.op == Opcode::kTexm3x2depth;
      return;
    }
    WriteComponents(t, k, ir::kMaskAll, false);
    t.unreadable = false;
    t.from_texbem = IsTexbem(ins.op);
    t.level = 0;
    if (ins.num_src > 0 && ins.src[0].reg.file == RegFile::kTexture) {
      if (const RegState* s = Lookup(ins.src[0].reg)) t.level = s->level + 1;
    }
  }

  void Writes(size_t k) {
    const ir::Instruction& ins = ctx_.At(k);
    if (!ins.has_dst) return;
    if (ins.op == Opcode::kTexdepth && ctx_.usable[k]) {
      if (texdepth_ < 0) texdepth_ = static_cast<int>(k);
      return;
    }
    RegState* r = Lookup(ins.dst.reg);
    if (!r) return;
    if (ins.dst.reg.file == RegFile::kTexture) {
      WriteTexture(k, *r);
      return;
    }
    const ir::WriteMask mask = WrittenMask(ins);
    if (mask == 0) return;
    if (UsesR5AfterTexdepth(ins.dst.reg, ins.dst.span)) return;
    if (ctx_.Is14() && ir::IsTexture(ins.op) && ctx_.usable[k]) {
      // §10: each r# is the destination of at most one texture instruction per phase.
      if (r->phase_tex_writer >= 0) {
        ctx_.Error(ins.dst.span, codes::kTexDstTwicePerPhase,
                   RegName(ins.dst.reg) +
                       " is already the destination of a texture instruction in this phase")
            .notes.push_back({At(r->phase_tex_writer).dst.span, "the first one is here"});
      }
      r->phase_tex_writer = static_cast<int>(k);
    }
    WriteComponents(*r, k, mask, ins.saturate);
    if (ins.op == Opcode::kTexcrd && mask == ir::kMaskRg) {
      // §10: a .rg texcrd leaves blue undefined; the earlier blue is lost.
      r->comp[2] = {-1, false, static_cast<int>(k)};
    }
  }

  void CheckOutput() {
    const RegState& r0 = temps_[0];
    const ir::WriteMask missing = ir::kMaskAll & ~r0.Written();
    if (missing == 0) return;
    const Span span = ctx_.program.version_span;
    if (missing == ir::kMaskA && r0.comp[3].lost == kLostAtPhase) {
      ctx_.Error(span, codes::kOutputNotWritten,
                 "r0.a is not written after the phase marker, which loses it; write r0.a in "
                 "phase 2")
          .notes.push_back({ctx_.program.phase_span, "the phase marker is here"});
      return;
    }
    ctx_.Error(span, codes::kOutputNotWritten,
               "the shader never writes r0." + ComponentNames(missing) +
                   ", but every component of r0 is part of the output colour");
  }

  Context& ctx_;
  std::array<RegState, kMaxRegisters> temps_{};
  std::array<RegState, kMaxRegisters> textures_{};
  int texdepth_ = -1;
  bool r5_reported_ = false;
};

}  // namespace

void CheckDataFlow(Context& ctx) {
  DataFlow(ctx).Run();
}

}  // namespace ps1x::validate
