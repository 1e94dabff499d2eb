#include "runtime/interpreter/tiled_plan.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "frontend/semantics/semantics.h"
#include "frontend/semantics/value_analysis.h"
#include "frontend/support/check.h"
#include "runtime/texture/fetch_range.h"

namespace ps1x::interp::tiled {
namespace {

using detail::Prepared;
using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

constexpr int QuantizerOf(const NumericModel& m, bool enabled) {
  return enabled && m.quantizes() ? 1 + int(m.rounding) : 0;
}

// QuantizerOf for a pipeline that ends in _sat (`sat`) and/or the range clamp (`clamp`):
// kEvenBounded where they bound |v * scale| to kBoundedRoundLimit and the codes to those whose
// product with the step's high part is exact (tiled_kernels.h).
// `bound`: the largest |v| the quantizer can see (0: none known).
int BoundedQuantizerOf(const NumericModel& m, bool enabled, double bound) {
  const int q = QuantizerOf(m, enabled);
  if (q != 1 + int(Rounding::kNearestEven) || !(bound > 0)) return q;
  const sem::QuantizeStep step = sem::QuantizeStepOf(m.scale);
  const double exact =
      step.lo == 0.0f ? double(tiled::kBoundedRoundLimit) : sem::ExactHiProductLimit(step);
  const double codes = bound * double(m.scale);
  return codes <= double(tiled::kBoundedRoundLimit) && codes <= exact ? tiled::kEvenBounded : q;
}

int BoundedQuantizerOf(const NumericModel& m, bool enabled, bool sat, bool clamp) {
  const double bound =
      clamp ? std::max(std::fabs(double(m.range_min)), std::fabs(double(m.range_max)))
      : sat ? 1.0
            : 0.0;
  return BoundedQuantizerOf(m, enabled, bound);
}

// The largest |v| the fetch quantization of `stage` can see (0: none known).
double FetchBound(const tex::StageState& stage) {
  const sem::DrawFacts::Range r = tex::SampledRange(stage);
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) return 0.0;
  return std::max(std::fabs(double(r.lo)), std::fabs(double(r.hi)));
}

// The quantizer of fetches from `stage` (0: fetches are not quantized).
int FetchQuantizerOf(const NumericModel& m, const tex::StageState& stage) {
  return BoundedQuantizerOf(m, m.quantize_texture_fetches, FetchBound(stage));
}

// Whether the range clamp and Quantize commute: Clamp(Quantize(x)) is Quantize(Clamp(x)), bit
// for bit, for every float x (NaN included), when the bounds lie below and above zero and
// Quantize returns them unchanged. Quantize is monotone, so a value beyond a bound quantizes
// to the bound or beyond it; NaN becomes range_min either way (semantics.h Max), and a zero
// keeps its sign through both orders (no bound is zero).
bool ClampCommutesWithQuantize(const NumericModel& m) {
  if (!m.clamp_range) return true;
  return m.range_min < 0.0f && m.range_max > 0.0f && sem::Quantize(m.range_min, m) == m.range_min &&
         sem::Quantize(m.range_max, m) == m.range_max;
}

// Whether Quantize returns +0 and -0 as they are (the sign of a zero it would not change).
bool QuantizeKeepsZeros(const NumericModel& m) {
  return std::signbit(sem::Quantize(-0.0f, m)) && !std::signbit(sem::Quantize(0.0f, m));
}

FinishParams QuantizeParams(const NumericModel& m) {
  FinishParams p;
  p.scale = m.scale;
  const sem::QuantizeStep step = sem::QuantizeStepOf(m.scale);
  p.step_hi = step.hi;
  p.step_lo = step.lo;
  p.lo = m.range_min;
  p.hi = m.range_max;
  return p;
}

void MarkUse(Plan* plan, const ir::Register& r) {
  if (r.index < 8) plan->used[size_t(r.file)] |= uint8_t(1u << r.index);
}

tiled::Op PerChannelOp(Opcode op) {
  constexpr std::pair<Opcode, tiled::Op> kOps[] = {
      {Opcode::kMov, tiled::Op::kMov}, {Opcode::kAdd, tiled::Op::kAdd},
      {Opcode::kSub, tiled::Op::kSub}, {Opcode::kMul, tiled::Op::kMul},
      {Opcode::kMad, tiled::Op::kMad}, {Opcode::kLrp, tiled::Op::kLrp},
      {Opcode::kCmp, tiled::Op::kCmp}, {Opcode::kCnd, tiled::Op::kCnd}};
  for (const auto& [from, to] : kOps)
    if (from == op) return to;
  PS1X_UNREACHABLE("not a per-channel arithmetic opcode");
}

// `clamp`, `store_q`: the range clamp sides and the quantizer of the step's Finish (for its
// fused kernel where there is one).
void PlanArith(const Prepared& prep, const KernelTable& k, int clamp, int store_q, Step* st) {
  const ir::Instruction& inst = *st->inst;
  const NumericModel& m = *prep.model;
  const uint8_t mask = inst.dst.mask;
  switch (inst.op) {
    case Opcode::kDp3:
      st->kind = Kind::kDp3;
      st->src[0].channels = st->src[1].channels = 0x7;
      break;
    case Opcode::kDp4:
      st->kind = Kind::kDp4;
      st->src[0].channels = st->src[1].channels = 0xF;
      break;
    case Opcode::kBem:
      st->kind = Kind::kBem;
      st->src[0].channels = st->src[1].channels = 0x3;
      break;
    default: {
      st->kind = Kind::kPerChannel;
      tiled::Op op = PerChannelOp(inst.op);
      // semantics.h quirk_coissued_cnd_selects_src1: the pair's cnd writes s1.
      if (inst.op == Opcode::kCnd && prep.version < 14 && inst.coissue && !(mask & ir::kMaskA) &&
          m.quirk_coissued_cnd_selects_src1) {
        op = tiled::Op::kMov;
        st->op_src[0] = 1;
      }
      st->op = k.ops[int(op)];
      if (store_q == 0 || store_q == tiled::kEvenBounded)
        st->fused = k.fused[int(op)][inst.shift != 0][inst.saturate][clamp][store_q != 0];
      for (int s = 0; s < inst.num_src; ++s) st->src[s].channels = mask;
      if (op == tiled::Op::kMov && st->op_src[0] == 1) {
        st->src[0].channels = 0;
        st->src[2].channels = 0;
      }
      break;
    }
  }
  for (int s = inst.num_src; s < ir::kMaxSources; ++s) st->src[s].channels = 0;
}

// The step of one instruction: its sources, its result pipeline and, for arithmetic, its
// operation (PlanArith). `store`: the value analysis's plan of its Store, or null to run every
// step the model enables.
Step PlanStep(const Prepared& prep, const KernelTable& k, Plan* plan, const ir::Instruction& inst,
              const sem::StorePlan* store) {
  const NumericModel& m = *prep.model;
  Step st;
  st.inst = &inst;
  MarkUse(plan, inst.dst.reg);
  if (inst.dst.reg.file == RegFile::kInput && inst.dst.reg.index < 8)
    plan->written_v |= uint8_t(1u << inst.dst.reg.index);
  for (int s = 0; s < inst.num_src; ++s) {
    const ir::SrcOperand& src = inst.src[s];
    MarkUse(plan, src.reg);
    st.src[s].reg = src.reg;
    for (int ch = 0; ch < 4; ++ch) st.src[s].comp[ch] = ir::SwizzleComponent(src.swizzle, ch);
    const bool identity =
        src.mod == SrcMod::kNone || src.mod == SrcMod::kDz || src.mod == SrcMod::kDw;
    st.src[s].mod = identity ? nullptr : k.mods[int(src.mod)];
  }
  st.params = plan->quantize;
  st.params.shift = sem::ShiftFactor(inst.shift);
  // _sat leaves a value in [+0, 1] (never -0 or NaN: Saturate(-0) = +0), which a range clamp
  // whose min is below 0 and whose max is at least 1 returns unchanged, bit for bit; such a
  // clamp is left out.
  int clamp = m.clamp_range && !(inst.saturate && m.range_min < 0.0f && m.range_max >= 1.0f)
                  ? tiled::kClampBoth
                  : tiled::kClampNone;
  bool quantize = m.quantize_register_writes;
  if (store) {
    // The analysis proves values equal, and a zero's sign is not a value: a step it leaves out
    // stays where it could turn -0 into +0 (or back), so that r0's floats keep every bit. A
    // clamp side does that only at a bound of zero (Max(-0, +0) = +0), the quantization only
    // where its rounding does (round=up: floor(-0 + 0.5) = +0).
    int sides = 0;
    if (store->clamp && store->clamp_below) sides |= tiled::kClampBelow;
    if (store->clamp && store->clamp_above) sides |= tiled::kClampAbove;
    if (m.range_min == 0.0f) sides |= tiled::kClampBelow;
    if (m.range_max == 0.0f) sides |= tiled::kClampAbove;
    clamp &= sides;
    quantize = quantize && (store->quantize || !QuantizeKeepsZeros(m));
  }
  // A range clamp that the analysis left out still bounds the value: it proved the value
  // within the range.
  const int store_q = BoundedQuantizerOf(m, quantize, inst.saturate, m.clamp_range);
  st.finish = k.finish[inst.shift != 0][inst.saturate][clamp][store_q];
  if (ir::IsTexture(inst.op)) {
    st.kind = Kind::kTexture;
    plan->any_texture = true;
    // A fetch quantized, then clamped by a Store that does nothing else: one pass, clamp
    // first (Finish's order), where the two commute.
    const int fetch_q = FetchQuantizerOf(m, prep.inputs->stages[inst.dst.reg.index % kMaxStages]);
    if (fetch_q != 0 && inst.shift == 0 && !inst.saturate && store_q == 0 &&
        ClampCommutesWithQuantize(m))
      st.fetch_finish = k.finish[0][0][clamp][fetch_q];
    if (inst.dst.reg.index < 8) plan->tc_used |= uint8_t(1u << inst.dst.reg.index);
  } else {
    PlanArith(prep, k, clamp, store_q, &st);
  }
  return st;
}

// The value analysis's StorePlans for the program with the draw's constants known, as the
// scene runner compiles the GLSL (docs/value-analysis.md "Constants known when compiled"):
// every c# the program does not def becomes a def of its API value, which LoadConstant loads
// as the interpreter loads the API value. The stages' textures (tex::FetchRange) and the inputs
// that are one value over the image (KnownInputs) are facts too.
std::vector<sem::StorePlan> PlanStoresForInputs(const Prepared& prep) {
  const ir::Program& program = *prep.program;
  ir::Program specialized = program;
  std::vector<ir::Constant> defs;
  for (uint8_t i = 0; i < kNumConstants; ++i)
    if (std::none_of(program.defs.begin(), program.defs.end(),
                     [&](const ir::Constant& c) { return c.index == i; }))
      defs.push_back({i, prep.inputs->constants[i], program.version_span});
  specialized.defs.insert(specialized.defs.begin(), defs.begin(), defs.end());
  sem::DrawFacts facts = KnownInputs(*prep.inputs);
  tex::SetFetchFacts(prep.inputs->stages, *prep.model, &facts);
  return sem::PlanStores(specialized, *prep.model, facts);
}

// Whether a texture step writes its destination (TileExecutor::Texture).
bool TextureWrites(Opcode op) {
  return op != Opcode::kTexkill && op != Opcode::kTexm3x2pad && op != Opcode::kTexm3x3pad &&
         op != Opcode::kTexm3x2depth && op != Opcode::kTexdepth;
}

// Plan::starts: a register needs its starting value unless the first instruction (or
// co-issued pair) that names it writes all four of its channels and reads none of it; a
// texture step that does not write its destination counts as reading it.
void PlanStarts(Plan* plan) {
  std::array<uint8_t, 4> decided{};
  const std::vector<Step>& steps = plan->steps;
  for (size_t i = 0; i < steps.size();) {
    const size_t end = steps[i].pair_first ? i + 2 : i + 1;
    std::array<uint8_t, 4> read{};
    uint8_t written[4][8] = {};
    auto mark = [](std::array<uint8_t, 4>& bits, const ir::Register& r) {
      if (r.index < 8) bits[size_t(r.file)] |= uint8_t(1u << r.index);
    };
    for (size_t j = i; j < end; ++j) {
      const Step& st = steps[j];
      const ir::Instruction& inst = *st.inst;
      for (int s = 0; s < inst.num_src; ++s)
        if (st.kind == Kind::kTexture || st.src[s].channels) mark(read, st.src[s].reg);
      if (st.kind != Kind::kTexture || TextureWrites(inst.op)) {
        if (inst.dst.reg.index < 8)
          written[size_t(inst.dst.reg.file)][inst.dst.reg.index] |= inst.dst.mask;
      } else {
        mark(read, inst.dst.reg);
      }
    }
    for (RegFile f : {RegFile::kTemp, RegFile::kTexture})
      for (int r = 0; r < 8; ++r) {
        const uint8_t bit = uint8_t(1u << r);
        const uint8_t w = written[size_t(f)][r];
        if ((decided[size_t(f)] & bit) || (!(read[size_t(f)] & bit) && !w)) continue;
        decided[size_t(f)] |= bit;
        if ((read[size_t(f)] & bit) || w != 0xF) plan->starts[size_t(f)] |= bit;
      }
    i = end;
  }
  // A register named nowhere in the steps (none, as `used` comes from them) keeps its start.
  for (RegFile f : {RegFile::kTemp, RegFile::kTexture})
    plan->starts[size_t(f)] |= plan->used[size_t(f)] & uint8_t(~decided[size_t(f)]);
}

}  // namespace

Plan MakePlan(const Prepared& prep, const KernelTable& k, bool optimize) {
  Plan plan;
  plan.k = &k;
  const NumericModel& m = *prep.model;
  plan.quantize = QuantizeParams(m);
  const int color_q = BoundedQuantizerOf(m, m.quantize_color_inputs, true, false);
  plan.load_color = k.finish[0][1][0][color_q];
  if (color_q == 0 || color_q == tiled::kEvenBounded)
    plan.color_gradient = k.gradient_color[color_q != 0];
  if (int q = QuantizerOf(m, m.quantize_texture_fetches); q != 0) {
    plan.fetch_quantize = k.finish[0][0][0][q];
    for (int i = 0; i < kMaxStages; ++i) {
      plan.stage_fetch_quantize[size_t(i)] =
          k.finish[0][0][0][FetchQuantizerOf(m, prep.inputs->stages[i])];
    }
  }
  plan.texcoord_quantize = m.quantize_texcoords && m.quantizes();
  if (plan.texcoord_quantize)
    plan.texcoord_kernel = k.finish[0][0][0][QuantizerOf(m, m.quantize_texcoords)];
  plan.inputs = tiled::MakeTileInputs(*prep.inputs);
  for (int i = 0; i < kNumColors; ++i)
    if (plan.color_gradient && plan.inputs.colors[i])
      plan.finished_colors[i] =
          FinishGradient(k, color_q != 0, plan.quantize, *plan.inputs.colors[i]);
  const std::vector<sem::StorePlan> stores =
      optimize ? PlanStoresForInputs(prep) : std::vector<sem::StorePlan>{};
  auto store_of = [&](size_t i) { return i < stores.size() ? &stores[i] : nullptr; };
  const auto& insts = prep.program->instructions;
  for (size_t i = 0; i < insts.size(); ++i) {
    const ir::Instruction& inst = insts[i];
    if (inst.op == Opcode::kNop) continue;
    Step st = PlanStep(prep, k, &plan, inst, store_of(i));
    if (st.kind != Kind::kTexture) {
      // The pairing rule of the simple executor: an arithmetic instruction followed by a
      // co-issued arithmetic one.
      st.pair_first = i + 1 < insts.size() && insts[i + 1].coissue &&
                      ir::IsArith(insts[i + 1].op) && insts[i + 1].op != Opcode::kNop;
      // A lone per-channel operation may write the destination as it goes when no source
      // reads that register unmodified (a modified source is read from its own copy).
      st.direct = !st.pair_first && st.kind == Kind::kPerChannel;
      for (int s = 0; s < inst.num_src; ++s)
        if (!st.src[s].mod && st.src[s].reg.file == inst.dst.reg.file &&
            st.src[s].reg.index == inst.dst.reg.index)
          st.direct = false;
    }
    plan.steps.push_back(st);
    if (st.pair_first) {
      ++i;
      plan.steps.push_back(PlanStep(prep, k, &plan, insts[i], store_of(i)));
    }
  }
  // Every TC(i) behind a t# the program names is loaded, and t# starts as TC(i).
  plan.tc_used |= plan.used[size_t(RegFile::kTexture)];
  PlanStarts(&plan);
  return plan;
}

}  // namespace ps1x::interp::tiled
