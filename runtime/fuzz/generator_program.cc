#include "runtime/fuzz/generator_program.h"

#include <algorithm>
#include <array>
#include <vector>

#include "frontend/ir/printer.h"
#include "runtime/fuzz/generator_operands.h"
#include "runtime/fuzz/generator_values.h"

namespace ps1x::fuzz::gen {
namespace {

class ProgramBuilder {
 public:
  ProgramBuilder(Rng& rng, int version) : rng_(rng), ver_(version) {
    nr_ = ver_ < 14 ? 2 : 6;
    port_limit_ = {std::pair<char, int>{'c', 2}, std::pair<char, int>{'r', ver_ < 14 ? 2 : 3},
                   std::pair<char, int>{'t', TexPorts()},
                   std::pair<char, int>{'v', ver_ == 10 ? 1 : 2}};
  }

  std::string Build() {
    out_ = "ps.1." + std::to_string(ver_ - 10) + "\n";
    Defs();
    if (ver_ < 14) {
      LegacyTextureBlock();
      ArithBlock(8 - arith_used_, /*phase1=*/false);
    } else {
      const bool two_phases = rng_.Chance(1, 2);
      if (two_phases) {
        Ps14TextureBlock(/*phase1=*/true);
        ArithBlock(8, /*phase1=*/true);
        out_ += "phase\n";
        phase2_ = true;
        for (int i = 0; i < 6; ++i) {
          r_[i] &= uint8_t(~kA);  // alpha is lost at the marker
          tex_written_this_phase_[i] = false;
        }
        Ps14TextureBlock(/*phase1=*/false);
        arith_used_ = 0;
        ArithBlock(8, /*phase1=*/false);
      } else {
        phase2_ = true;
        Ps14TextureBlock(/*phase1=*/false);
        ArithBlock(8, /*phase1=*/false);
      }
    }
    return out_;
  }

 private:
  int TexPorts() const {
    switch (ver_) {
      case 10:
        return 1;
      case 11:
        return 2;
      case 12:
      case 13:
        return 3;
      default:
        return 1;
    }
  }

  // ---- values -----------------------------------------------------------------------------

  // A def value: finite, biased toward the places where numerics break.
  float DefValue() {
    using enum ValueKind;
    static constexpr ValueKind kDefValues[] = {
        kZero,       kOne,  kMinusOne, kAlmostOne, kSignedTie255, kSignedGrid255,
        kOutOfRange, kHalf, kTie4096,  kRounded,   kRounded,      kRounded};
    return BiasedValue(rng_, kDefValues, 1.2f);
  }

  void Defs() {
    const int n = int(rng_.Below(3));
    for (int i = 0; i < n; ++i) {
      int c = int(rng_.Below(8));
      if (defined_[c]) continue;
      defined_[c] = true;
      out_ += "def c" + std::to_string(c);
      for (int k = 0; k < 4; ++k) out_ += ", " + ir::PrintFloat(DefValue());
      out_ += "\n";
    }
  }

  // ---- sources ----------------------------------------------------------------------------

  // A selector for an arithmetic source of `op` writing `mask`.
  char PickSelector(const std::string& op, uint8_t mask) {
    const uint32_t k = rng_.Below(10);
    if (k < 6) return 0;
    if (ver_ == 10) return 'a';
    if (ver_ < 14) {
      if (k >= 8 && mask == kA && op != "dp3" && op != "dp4") return 'b';
      return 'a';
    }
    return "rgba"[rng_.Below(4)];
  }

  SrcMod PickMod(bool allow) {
    if (!allow || rng_.Chance(1, 2)) return SrcMod::kNone;
    static const SrcMod kLegacy[] = {SrcMod::kNeg, SrcMod::kBias,   SrcMod::kBiasNeg,
                                     SrcMod::kBx2, SrcMod::kBx2Neg, SrcMod::kComp};
    static const SrcMod k14[] = {SrcMod::kNeg,    SrcMod::kBias, SrcMod::kBiasNeg, SrcMod::kBx2,
                                 SrcMod::kBx2Neg, SrcMod::kComp, SrcMod::kX2,      SrcMod::kX2Neg};
    return ver_ < 14 ? kLegacy[rng_.Below(6)] : k14[rng_.Below(8)];
  }

  // Whether the register of `s` holds the components `need`.
  bool Readable(const Src& s, uint8_t need) const {
    switch (s.file) {
      case 'c':
        return true;
      case 'v':
        return ver_ < 14 || phase2_;
      case 'r':
        return (r_[s.index] & need) == need;
      case 't':
        return ver_ < 14 && t_[s.index].written && t_[s.index].readable &&
               !t_[s.index].read_by_bem && !(ver_ == 10 && t_[s.index].read_by_tex);
    }
    return false;
  }

  // Whether a component the source reads was last written with _sat (ps.1.0/1.1 forbid
  // negating it).
  bool SaturatedValue(const Src& s, uint8_t comps) const {
    return s.file == 'r' ? (r_sat_[s.index] & comps) != 0 : false;
  }

  // A random readable arithmetic source for channels `channels` of `op`; the fallback is a
  // constant, always readable.
  Src PickSource(const std::string& op, uint8_t mask, uint8_t channels, bool allow_mod) {
    for (int attempt = 0; attempt < 12; ++attempt) {
      Src s;
      const uint32_t f = rng_.Below(10);
      if (f < 4) {
        s.file = 'r';
        s.index = int(rng_.Below(uint32_t(nr_)));
      } else if (f < 6) {
        s.file = 'c';
        s.index = int(rng_.Below(8));
      } else if (f < 8) {
        s.file = 'v';
        s.index = int(rng_.Below(2));
      } else {
        if (ver_ >= 14) continue;
        s.file = 't';
        s.index = int(rng_.Below(4));
      }
      s.sel = PickSelector(op, mask);
      if (!Readable(s, ReadComponents(s, channels))) continue;
      if (s.file == 'r' && s.index == 5 && texdepth_used_) continue;  // r5 is the depth
      // No modifiers on ps.1.4 constants (a D9-documented rule, W2702).
      s.mod = PickMod(allow_mod && !(ver_ == 14 && s.file == 'c'));
      if (ver_ <= 11 && Negates(s.mod) && SaturatedValue(s, ReadComponents(s, channels)))
        s.mod = SrcMod::kNone;
      return s;
    }
    Src c;
    c.index = int(rng_.Below(8));
    return c;
  }

  // Distinct registers per file among `srcs`.
  static int Ports(const std::vector<Src>& srcs, char file) {
    int n = 0;
    for (size_t i = 0; i < srcs.size(); ++i) {
      if (srcs[i].file != file) continue;
      bool seen = false;
      for (size_t j = 0; j < i; ++j) seen |= srcs[j].file == file && srcs[j].index == srcs[i].index;
      n += seen ? 0 : 1;
    }
    return n;
  }

  bool PortsOk(const std::vector<Src>& srcs, int limit_override = 0) const {
    for (const auto& [file, limit] : port_limit_)
      if (Ports(srcs, file) > (limit_override ? limit_override : limit)) return false;
    return true;
  }

  // ---- arithmetic -------------------------------------------------------------------------

  uint8_t PickMask(const std::string& op, bool color_half, bool alpha_half) {
    if (op == "bem") return kR | kG;
    if (alpha_half) return kA;
    if (ver_ < 14) {
      if (color_half) return kRgb;
      if (op == "dp3") return rng_.Chance(1, 2) ? kRgb : kAll;
      const uint32_t k = rng_.Below(4);
      return k < 2 ? kAll : k == 2 ? kRgb : kA;
    }
    if (color_half) {
      uint8_t m = uint8_t(1 + rng_.Below(7));
      return m;
    }
    if (rng_.Chance(1, 2)) return kAll;
    return uint8_t(1 + rng_.Below(15));
  }

  // Builds one arithmetic instruction against the current register state; nullopt when the
  // attempt broke a rule that cannot be repaired cheaply (the caller tries again).
  std::optional<Instr> MakeArith(bool phase1, bool color_half, bool alpha_half,
                                 const std::string& forbid_op, int slots_left) {
    std::vector<std::string> ops = {"mov", "add", "sub", "mul", "mad", "lrp", "dp3", "cnd"};
    if (ver_ >= 12) {
      ops.push_back("dp4");
      ops.push_back("cmp");
    }
    if (ver_ == 14 && phase1 && has_phase_marker_ && !bem_used_ && !color_half && !alpha_half)
      ops.push_back("bem");
    Instr in;
    in.op = ops[rng_.Below(uint32_t(ops.size()))];
    if (in.op == forbid_op) return std::nullopt;
    const bool paired = color_half || alpha_half;
    if (paired && (in.op == "dp4" || in.op == "bem")) return std::nullopt;
    if (alpha_half && in.op == "dp3") return std::nullopt;
    const int cost = (ver_ >= 12 && ver_ <= 13 && (in.op == "cmp" || in.op == "dp4")) ? 2
                     : in.op == "bem"                                                 ? 2
                                                                                      : 1;
    if (cost > slots_left) return std::nullopt;
    if (in.op == "cmp" && ver_ < 14 && cmp_count_ >= 3) return std::nullopt;
    if (in.op == "dp4" && ver_ < 14 && dp4_count_ >= 4) return std::nullopt;
    in.mask = PickMask(in.op, color_half, alpha_half);
    if (color_half && in.op == "dp3" && ver_ < 14) in.mask = kRgb;
    in.dst = in.op == "bem" ? BemDst() : int(rng_.Below(uint32_t(nr_)));
    if (in.op == "bem" && in.dst < 0) return std::nullopt;
    if (in.dst == 5 && texdepth_used_) in.dst = 0;  // nothing may use r5 after texdepth
    // r0 is the output: write it more often.
    if (in.op != "bem" && rng_.Chance(1, 3)) in.dst = 0;
    if (ver_ == 10 && (color_half || alpha_half) && pair_dst_ >= 0) in.dst = pair_dst_;

    static const int kShifts[] = {0, 0, 0, 0, 1, 2, -1, 3, -2, -3};
    in.shift = kShifts[rng_.Below(ver_ < 14 ? 7 : 10)];
    in.sat = rng_.Chance(1, 4);

    const int nsrc = (in.op == "mov")                                                         ? 1
                     : (in.op == "mad" || in.op == "lrp" || in.op == "cnd" || in.op == "cmp") ? 3
                                                                                              : 2;
    const uint8_t channels = in.op == "dp3"   ? kRgb
                             : in.op == "dp4" ? kAll
                             : in.op == "bem" ? uint8_t(kR | kG)
                                              : in.mask;
    for (int i = 0; i < nsrc; ++i) {
      Src s;
      if (in.op == "cnd" && i == 0 && ver_ < 14) {
        s.file = 'r';
        s.index = 0;
        s.sel = 'a';
        if (!Readable(s, kA)) return std::nullopt;
      } else if (in.op == "bem") {
        s = PickSource(in.op, in.mask, channels, true);
        s.sel = 0;
        if (i == 1 && s.file != 'r') return std::nullopt;
        if (i == 0 && s.file != 'r' && s.file != 'c') return std::nullopt;
        if (!Readable(s, channels)) return std::nullopt;
      } else {
        s = PickSource(in.op, in.mask, channels, true);
        if (in.op == "lrp" && i == 0 && ver_ < 14 && s.mod != SrcMod::kComp) s.mod = SrcMod::kNone;
      }
      in.src.push_back(s);
    }
    if (in.op == "cmp" && ver_ >= 12 && ver_ <= 13)
      for (const Src& s : in.src)
        if (s.file == 'r' && s.index == in.dst) return std::nullopt;
    if (!PortsOk(in.src)) return std::nullopt;
    return in;
  }

  // bem's destination: an r# whose stage has not been written by a texture instruction of
  // this phase (bem's destination names the bump-environment stage).
  int BemDst() {
    for (int attempt = 0; attempt < 6; ++attempt) {
      const int d = int(rng_.Below(6));
      if (!tex_written_this_phase_[d]) return d;
    }
    return -1;
  }

  void Apply(const Instr& in) {
    r_[in.dst] |= in.mask;
    r_sat_[in.dst] = uint8_t((r_sat_[in.dst] & ~in.mask) | (in.sat ? in.mask : 0));
    if (in.op == "cmp") ++cmp_count_;
    if (in.op == "dp4") ++dp4_count_;
    if (in.op == "bem") bem_used_ = true;
  }

  int Cost(const Instr& in) const {
    if (in.op == "bem") return 2;
    if (ver_ >= 12 && ver_ <= 13 && (in.op == "cmp" || in.op == "dp4")) return 2;
    return 1;
  }

  void ArithBlock(int slots, bool phase1) {
    // The last block must leave every component of r0 written: keep one slot for that.
    const bool last = !phase1;
    int budget = slots - (last ? 1 : 0);
    const int want = int(rng_.Below(uint32_t(std::max(budget, 0) + 1)));
    int used = 0;
    for (int n = 0; n < 40 && used < want; ++n) {
      if (rng_.Chance(1, 16)) {  // nop costs nothing
        out_ += "nop\n";
        continue;
      }
      const bool pair = rng_.Chance(1, 4);
      if (!pair) {
        auto in = MakeArith(phase1, false, false, "", budget - used);
        if (!in) continue;
        Apply(*in);
        used += Cost(*in);
        out_ += InstrText(*in) + "\n";
        continue;
      }
      // A co-issued pair: a colour half and an alpha half, in either order, both reading the
      // registers as they were before the pair.
      const bool color_first = rng_.Chance(1, 2);
      pair_dst_ = -1;
      auto a = MakeArith(phase1, color_first, !color_first, "", budget - used);
      if (!a) continue;
      pair_dst_ = a->dst;
      // The second half reads the registers before the pair, but the validator also counts
      // the first half's _sat: avoid negating either.
      const std::array<uint8_t, 6> sat_before = r_sat_;
      if (a->sat) r_sat_[a->dst] |= a->mask;
      std::optional<Instr> b;
      for (int k = 0; k < 6 && !b; ++k) {
        b = MakeArith(phase1, !color_first, color_first, a->op == "dp3" ? "dp3" : "", 1);
        if (b) {
          std::vector<Src> both = a->src;
          both.insert(both.end(), b->src.begin(), b->src.end());
          if (!PortsOk(both, 3)) b.reset();
        }
      }
      pair_dst_ = -1;
      r_sat_ = sat_before;
      if (!b) continue;
      b->coissue = true;
      Apply(*a);
      Apply(*b);
      used += std::max(Cost(*a), Cost(*b));  // a pair costs its costlier half
      out_ += InstrText(*a) + "\n" + InstrText(*b) + "\n";
    }
    arith_used_ += used;
    if (last) FinishOutput();
  }

  // Writes the components of r0 that are still unwritten.
  void FinishOutput() {
    uint8_t missing = uint8_t(kAll & ~r_[0]);
    if (missing == 0) return;
    Instr in;
    in.op = "mov";
    in.dst = 0;
    in.mask = ver_ < 14 ? ((missing & kRgb) && (missing & kA) ? kAll
                           : (missing & kA)                   ? kA
                                                              : kRgb)
                        : missing;
    in.src.push_back(PickSource("mov", in.mask, in.mask, true));
    if (ver_ <= 11 && Negates(in.src[0].mod)) in.src[0].mod = SrcMod::kNone;
    if (in.src[0].file == 'r' && in.src[0].index == 5 && texdepth_used_) in.src[0] = Src{};
    Apply(in);
    out_ += InstrText(in) + "\n";
  }

  // ---- ps.1.0-1.3 texture block -----------------------------------------------------------

  // A t(m), m < below, that a texture instruction may read (`bem`: texbem/texbeml, the only
  // readers of a register texbem has read).
  int TexSource(int below, bool bem) {
    std::vector<int> ok;
    for (int m = 0; m < below; ++m)
      if (t_[m].written && t_[m].readable && !t_[m].dependent && !t_[m].from_bem &&
          (bem || !t_[m].read_by_bem))
        ok.push_back(m);
    if (ok.empty()) return -1;
    return ok[rng_.Below(uint32_t(ok.size()))];
  }

  void TexWrite(int n, bool readable, bool dependent, bool from_bem = false) {
    t_[n].written = true;
    t_[n].readable = readable;
    t_[n].dependent = dependent;
    t_[n].from_bem = from_bem;
  }

  void ReadByTex(int m) { t_[m].read_by_tex = true; }

  std::string TexSrcText(int m, bool texm) {
    // _bx2 is the one modifier a ps.1.0-1.3 texture source takes (texm* sources from 1.0).
    return "t" + std::to_string(m) + (texm && rng_.Chance(1, 4) ? "_bx2" : "");
  }

  void LegacyTextureBlock() {
    int slots = 4;
    int next = 0;
    const int target = int(rng_.Below(5));
    for (int unit = 0; unit < target && next < 4 && slots > 0; ++unit) {
      next += int(rng_.Below(2));  // sometimes skip a register
      if (next >= 4) break;
      const int m = TexSource(next, false);
      const int mb = TexSource(next, true);
      std::vector<std::string> kinds = {"tex", "tex", "texcoord", "texkill"};
      if (mb >= 0)
        for (const char* k : {"texbem", "texbeml"}) kinds.push_back(k);
      if (m >= 0) {
        for (const char* k : {"texreg2ar", "texreg2gb", "texm3x2"}) kinds.push_back(k);
        if (ver_ >= 12)
          for (const char* k : {"texreg2rgb", "texdp3", "texdp3tex"}) kinds.push_back(k);
        if (next == 1 && m == 0)
          for (int w = 0; w < 3; ++w) kinds.push_back("texm3x3");
      }
      const std::string k = kinds[rng_.Below(uint32_t(kinds.size()))];
      const std::string tn = "t" + std::to_string(next);
      if (k == "tex" || k == "texcoord" || k == "texkill") {
        out_ += k + " " + tn + "\n";
        TexWrite(next, k != "texkill", false);
        slots -= 1;
        next += 1;
      } else if (k == "texbem" || k == "texbeml") {
        const int cost = ver_ == 10 ? 2 : 1;
        if (cost > slots) break;
        // texbeml also takes an arithmetic slot.
        if (k == "texbeml") arith_used_ += 1;
        out_ += k + " " + tn + ", t" + std::to_string(mb) + "\n";
        ReadByTex(mb);
        t_[mb].read_by_bem = true;
        TexWrite(next, true, true, true);
        slots -= cost;
        next += 1;
      } else if (k == "texm3x2") {
        if (next + 1 >= 4 || slots < 2) continue;
        const std::string s = TexSrcText(m, true);
        const bool depth = ver_ == 13 && rng_.Chance(1, 3);
        out_ += "texm3x2pad " + tn + ", " + s + "\n";
        out_ += std::string(depth ? "texm3x2depth" : "texm3x2tex") + " t" +
                std::to_string(next + 1) + ", " + s + "\n";
        ReadByTex(m);
        TexWrite(next, false, true);
        TexWrite(next + 1, !depth, true);
        slots -= 2;
        next += 2;
      } else if (k == "texm3x3") {
        if (slots < 3) continue;
        const std::string s = TexSrcText(m, true);
        std::vector<std::string> ends = {"texm3x3tex", "texm3x3spec", "texm3x3vspec"};
        if (ver_ >= 12) ends.push_back("texm3x3");
        const std::string end = ends[rng_.Below(uint32_t(ends.size()))];
        out_ += "texm3x3pad t1, " + s + "\ntexm3x3pad t2, " + s + "\n" + end + " t3, " + s;
        if (end == "texm3x3spec") out_ += ", c" + std::to_string(rng_.Below(8));
        out_ += "\n";
        ReadByTex(m);
        TexWrite(1, false, true);
        TexWrite(2, false, true);
        TexWrite(3, true, true);
        slots -= 3;
        next = 4;
      } else {  // texreg2ar/gb/rgb, texdp3, texdp3tex
        out_ += k + " " + tn + ", " + TexSrcText(m, false) + "\n";
        ReadByTex(m);
        TexWrite(next, true, true);
        slots -= 1;
        next += 1;
      }
    }
    // ps.1.0: every slot but `tex` counts toward the total of 8 with the arithmetic.
    if (ver_ == 10) {
      int nontex = 0;
      size_t pos = 0;
      while ((pos = out_.find('\n', pos)) != std::string::npos) {
        const size_t start = pos + 1;
        const size_t end = out_.find('\n', start);
        if (end == std::string::npos) break;
        const std::string line = out_.substr(start, end - start);
        if (line.rfind("tex", 0) == 0 && line.rfind("tex ", 0) != 0)
          nontex += line.rfind("texbem", 0) == 0 ? 2 : 1;  // texbem(l): 2 texture slots
        pos = start;
      }
      arith_used_ += nontex;
    }
  }

  // ---- ps.1.4 texture block ---------------------------------------------------------------

  void Ps14TextureBlock(bool phase1) {
    int slots = 6;
    const int target = int(rng_.Below(4));
    bool kill_done = false;
    for (int unit = 0; unit < target && slots > 0; ++unit) {
      const int d = int(rng_.Below(6));
      if (tex_written_this_phase_[d]) continue;
      if (d == 5 && texdepth_used_) continue;
      const uint32_t k = rng_.Below(10);
      if (!phase1 && k == 9 && !texdepth_used_ && (r_[5] & (kR | kG)) == (kR | kG) &&
          !tex_written_this_phase_[5]) {
        out_ += "texdepth r5\n";
        texdepth_used_ = true;
        slots -= 1;
        continue;
      }
      if (!phase1 && k == 8 && !kill_done) {
        // texkill of a coordinate set, or of a register written in phase 1.
        const int tcoord = int(rng_.Below(6));
        out_ += "texkill t" + std::to_string(tcoord) + "\n";
        kill_done = true;
        slots -= 1;
        continue;
      }
      std::string src;
      bool texcrd = k >= 6;
      uint8_t mask = kAll;
      if (!phase1 && k < 3) {
        // A dependent read from an r# whose xyz phase 1 wrote.
        std::vector<int> ok;
        for (int m = 0; m < 6; ++m)
          if ((phase1_xyz_[m]) && !tex_written_this_phase_[m] && !(texdepth_used_ && m == 5))
            ok.push_back(m);
        if (ok.empty() || texcrd) continue;
        const int m = ok[rng_.Below(uint32_t(ok.size()))];
        Src s;
        s.file = 'r';
        s.index = m;
        s.sel = rng_.Chance(1, 2) ? 'x' : 0;
        if (dz_count_ < 2 && rng_.Chance(1, 3)) {
          s.mod = SrcMod::kDz;
          s.sel = 'x';
          ++dz_count_;
        }
        src = SrcText(s);
      } else {
        Src s;
        s.file = 't';
        s.index = int(rng_.Below(6));
        const char sel = t_selector_[s.index];
        const bool dw = rng_.Chance(1, 4) && sel != 'x';
        if (dw) {
          s.mod = SrcMod::kDw;
          s.sel = 'w';
        } else if (sel != 0) {
          s.sel = sel;
        } else {
          s.sel = rng_.Chance(1, 2) ? 'x' : (rng_.Chance(1, 2) ? 'w' : 0);
          if (s.sel == 0 && texcrd) s.sel = 'x';
        }
        if (texcrd && s.sel == 0) s.sel = 'x';
        // No selector reads like .xyz for the one-selector-per-t# rule.
        t_selector_[s.index] = s.sel == 'w' ? 'w' : 'x';
        // texcrd writes .rgb, or .rg with a _dw source (§10).
        if (texcrd) mask = s.mod == SrcMod::kDw ? uint8_t(kR | kG) : kRgb;
        src = SrcText(s);
      }
      out_ += std::string(texcrd ? "texcrd" : "texld") + " r" + std::to_string(d) +
              (texcrd ? MaskText(mask) : "") + ", " + src + "\n";
      tex_written_this_phase_[d] = true;
      r_[d] = texcrd ? uint8_t((r_[d] & ~kAll) | mask) : kAll;
      if (texcrd && mask == (kR | kG)) r_[d] &= uint8_t(~kB);
      r_sat_[d] = 0;
      if (phase1 && (r_[d] & kRgb) == kRgb) phase1_xyz_[d] = true;
      slots -= 1;
    }
    if (phase1) has_phase_marker_ = true;
  }

  Rng& rng_;
  int ver_;
  int nr_ = 2;
  std::array<std::pair<char, int>, 4> port_limit_{};
  std::string out_;
  std::array<bool, 8> defined_{};
  std::array<uint8_t, 6> r_{};
  std::array<uint8_t, 6> r_sat_{};  // components last written with _sat
  std::array<TexReg, 6> t_{};
  std::array<bool, 6> tex_written_this_phase_{};
  std::array<bool, 6> phase1_xyz_{};
  std::array<char, 6> t_selector_{};
  int arith_used_ = 0;
  int cmp_count_ = 0;
  int dp4_count_ = 0;
  int dz_count_ = 0;
  int pair_dst_ = -1;
  bool bem_used_ = false;
  bool texdepth_used_ = false;
  bool phase2_ = false;
  bool has_phase_marker_ = false;
};

}  // namespace

std::string BuildProgram(Rng& rng, int version) {
  ProgramBuilder builder(rng, version);
  return builder.Build();
}

}  // namespace ps1x::fuzz::gen
