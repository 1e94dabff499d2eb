// The simple executor (internal.h): one instruction at a time over a batch of 64 pixels,
// structure of arrays, a loop per lane. TracePixel runs it on one pixel; the tiled executor is
// tested against it bit for bit.
#include <algorithm>
#include <memory>

#include "frontend/ir/analysis.h"
#include "frontend/semantics/semantics.h"
#include "frontend/support/check.h"
#include "runtime/interpreter/internal.h"
#include "runtime/interpreter/thread_pool.h"
#include "runtime/texture/sampler.h"

namespace ps1x::interp::detail {
namespace {

using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;

// Pixels per batch: one instruction runs over this many pixels before the next one starts.
constexpr int kBatch = 64;

// One 4-vector register for a batch of pixels, channel-major (structure of arrays).
struct Vec {
  alignas(32) float c[4][kBatch];
};

struct Lanes {
  alignas(32) float v[kBatch];
};

// Applies `f` to n lanes.
template <class F>
inline void Map(const float* in, float* out, int n, F f) {
  for (int i = 0; i < n; ++i) out[i] = f(in[i]);
}

void ApplyModLanes(const float* in, float* out, int n, SrcMod mod) {
  // One loop per modifier so each loop is a straight, vectorizable line of sem:: code.
#define PS1X_MOD_CASE(m)                                                     \
  case SrcMod::m:                                                            \
    Map(in, out, n, [](float x) { return sem::ApplySrcMod(x, SrcMod::m); }); \
    break;
  switch (mod) {
    PS1X_MOD_CASE(kNone)
    PS1X_MOD_CASE(kNeg)
    PS1X_MOD_CASE(kBias)
    PS1X_MOD_CASE(kBiasNeg)
    PS1X_MOD_CASE(kBx2)
    PS1X_MOD_CASE(kBx2Neg)
    PS1X_MOD_CASE(kComp)
    PS1X_MOD_CASE(kX2)
    PS1X_MOD_CASE(kX2Neg)
    PS1X_MOD_CASE(kDz)
    PS1X_MOD_CASE(kDw)
  }
#undef PS1X_MOD_CASE
}

template <Rounding R>
void QuantizeLanes(float* x, int n, float scale) {
  const sem::QuantizeStep step = sem::QuantizeStepOf(scale);
  for (int i = 0; i < n; ++i) x[i] = sem::Dequantize(sem::Round(x[i] * scale, R), step);
}

// sem::Store over n lanes.
void StoreLanes(float* x, int n, const NumericModel& m) {
  if (m.clamp_range) {
    const float lo = m.range_min, hi = m.range_max;
    for (int i = 0; i < n; ++i) x[i] = sem::Clamp(x[i], lo, hi);
  }
  if (!m.quantize_register_writes || !m.quantizes()) return;
  switch (m.rounding) {
    case Rounding::kNearestEven:
      return QuantizeLanes<Rounding::kNearestEven>(x, n, m.scale);
    case Rounding::kNearestUp:
      return QuantizeLanes<Rounding::kNearestUp>(x, n, m.scale);
    case Rounding::kTowardZero:
      return QuantizeLanes<Rounding::kTowardZero>(x, n, m.scale);
    case Rounding::kFloor:
      return QuantizeLanes<Rounding::kFloor>(x, n, m.scale);
  }
}

// Shift, _sat and Store over n lanes (semantics.h RESULT PIPELINE).
void FinishLanes(float* x, int n, const ir::Instruction& inst, const NumericModel& m) {
  if (inst.shift != 0) {
    const float f = sem::ShiftFactor(inst.shift);
    for (int i = 0; i < n; ++i) x[i] = x[i] * f;
  }
  if (inst.saturate)
    for (int i = 0; i < n; ++i) x[i] = sem::Saturate(x[i]);
  StoreLanes(x, n, m);
}

class Executor {
 public:
  explicit Executor(const Prepared& prep) : prep_(prep), model_(*prep.model) {
    // Constants are the same for every pixel and no instruction writes them.
    for (int i = 0; i < kNumConstants; ++i)
      for (int ch = 0; ch < 4; ++ch) std::fill_n(c_[i].c[ch], kBatch, prep.constants[i][ch]);
  }

  /// Runs pixels [first, first + n) (n <= kBatch) and writes their results into `out`.
  /// With `trace`, n must be 1.
  void RunBatch(size_t first, int n, Output* out, Trace* trace);

 private:
  Vec& Reg(const ir::Register& r) {
    switch (r.file) {
      case RegFile::kTemp:
        return r_[r.index];
      case RegFile::kTexture:
        return t_[r.index];
      case RegFile::kInput:
        return v_[r.index];
      case RegFile::kConst:
        return c_[r.index];
    }
    return r_[0];
  }
  bool Is14() const { return prep_.version >= 14; }

  void Load(size_t first);
  // Source operand s of `inst` (swizzle and modifier applied) into `dst`.
  void ReadSource(const ir::SrcOperand& src, Vec& dst);
  void Arith(const ir::Instruction& inst, Vec& result);
  void Texture(const ir::Instruction& inst);
  void Commit(const ir::Instruction& inst, Vec& result);
  void FetchLane(int stage, const float* coord, float* out);
  void Snapshot(RegisterFile* rf) const;

  const Prepared& prep_;
  const NumericModel& model_;
  int n_ = 0;

  Vec r_[6]{};
  Vec t_[6]{};
  Vec v_[kNumColors]{};
  Vec c_[kNumConstants]{};
  Vec tc_[kNumTexcoords]{};
  Vec src_[ir::kMaxSources]{};
  Vec result_[2]{};
  Lanes pad_[6]{};  // texm3x2pad/texm3x3pad dot products, by destination register
  uint8_t discarded_[kBatch]{};
  float depth_[kBatch]{};
  bool depth_written_ = false;
};

void Executor::Load(size_t first) {
  const Inputs& in = *prep_.inputs;
  // Inputs the program never reads are skipped (their registers are never observed).
  for (int lane = 0; lane < n_; ++lane) {
    size_t p = first + lane;
    for (int i = 0; i < kNumColors && prep_.reads_colors; ++i) {
      Float4 v = InputAt(in, in.colors[i], p);
      for (int ch = 0; ch < 4; ++ch) v_[i].c[ch][lane] = sem::LoadColor(v[ch], model_);
    }
    for (int i = 0; i < kNumTexcoords && prep_.reads_texcoords; ++i) {
      Float4 v = InputAt(in, in.texcoords[i], p);
      for (int ch = 0; ch < 4; ++ch) tc_[i].c[ch][lane] = v[ch];
    }
    discarded_[lane] = 0;
    depth_[lane] = 0;
  }
  for (auto& r : r_)
    for (auto& ch : r.c) std::fill_n(ch, n_, 0.0f);
  if (prep_.reads_texcoords) {
    for (int i = 0; i < 6; ++i)
      for (int ch = 0; ch < 4; ++ch) std::copy_n(tc_[i].c[ch], n_, t_[i].c[ch]);
    for (auto& p : pad_) std::fill_n(p.v, n_, 0.0f);
  }
  depth_written_ = false;
}

void Executor::ReadSource(const ir::SrcOperand& src, Vec& dst) {
  const Vec& reg = Reg(src.reg);
  for (int ch = 0; ch < 4; ++ch)
    ApplyModLanes(reg.c[ir::SwizzleComponent(src.swizzle, ch)], dst.c[ch], n_, src.mod);
}

void Executor::Arith(const ir::Instruction& inst, Vec& res) {
  const int n = n_;
  for (int s = 0; s < inst.num_src; ++s) ReadSource(inst.src[s], src_[s]);
  const Vec& a = src_[0];
  const Vec& b = src_[1];
  const Vec& c = src_[2];
  const ir::WriteMask mask = inst.dst.mask;
  auto per_channel = [&](auto f) {
    for (int ch = 0; ch < 4; ++ch) {
      if (!(mask & (1 << ch))) continue;
      float* out = res.c[ch];
      const float *pa = a.c[ch], *pb = b.c[ch], *pc = c.c[ch];
      for (int i = 0; i < n; ++i) out[i] = f(pa[i], pb[i], pc[i]);
    }
  };
  switch (inst.op) {
    case Opcode::kMov:
      per_channel([](float x, float, float) { return x; });
      break;
    case Opcode::kAdd:
      per_channel([](float x, float y, float) { return x + y; });
      break;
    case Opcode::kSub:
      per_channel([](float x, float y, float) { return x - y; });
      break;
    case Opcode::kMul:
      per_channel([](float x, float y, float) { return x * y; });
      break;
    case Opcode::kMad:
      per_channel([](float x, float y, float z) { return sem::Mad(x, y, z); });
      break;
    case Opcode::kLrp:
      per_channel([](float f, float x, float y) { return sem::Lrp(f, x, y); });
      break;
    case Opcode::kCmp:
      per_channel([](float s0, float s1, float s2) { return sem::Cmp(s0, s1, s2); });
      break;
    case Opcode::kCnd:
      if (!Is14() && inst.coissue && !(mask & ir::kMaskA) &&
          model_.quirk_coissued_cnd_selects_src1) {
        per_channel([](float, float s1, float) { return s1; });
      } else {
        per_channel([](float s0, float s1, float s2) { return sem::Cnd(s0, s1, s2); });
      }
      break;
    case Opcode::kDp3:
    case Opcode::kDp4: {
      float* out = res.c[0];
      for (int i = 0; i < n; ++i) {
        const float pa[4] = {a.c[0][i], a.c[1][i], a.c[2][i], a.c[3][i]};
        const float pb[4] = {b.c[0][i], b.c[1][i], b.c[2][i], b.c[3][i]};
        out[i] = inst.op == Opcode::kDp3 ? sem::Dp3(pa, pb) : sem::Dp4(pa, pb);
      }
      for (int ch = 1; ch < 4; ++ch) std::copy_n(out, n, res.c[ch]);
      break;
    }
    case Opcode::kBem: {
      const auto& m = prep_.inputs->stages[inst.dst.reg.index % kMaxStages].bumpenv;
      for (int i = 0; i < n; ++i) {
        res.c[0][i] = sem::BumpOffset(a.c[0][i], m[0], b.c[0][i], m[2], b.c[1][i]);
        res.c[1][i] = sem::BumpOffset(a.c[1][i], m[1], b.c[0][i], m[3], b.c[1][i]);
      }
      for (int ch = 2; ch < 4; ++ch) std::fill_n(res.c[ch], n, 0.0f);
      break;
    }
    case Opcode::kNop:
    case Opcode::kTexcoord:
    case Opcode::kTexcrd:
    case Opcode::kTexkill:
    case Opcode::kTex:
    case Opcode::kTexld:
    case Opcode::kTexbem:
    case Opcode::kTexbeml:
    case Opcode::kTexreg2ar:
    case Opcode::kTexreg2gb:
    case Opcode::kTexm3x2pad:
    case Opcode::kTexm3x2tex:
    case Opcode::kTexm3x3pad:
    case Opcode::kTexm3x3tex:
    case Opcode::kTexm3x3spec:
    case Opcode::kTexm3x3vspec:
    case Opcode::kTexreg2rgb:
    case Opcode::kTexdp3tex:
    case Opcode::kTexm3x2depth:
    case Opcode::kTexdp3:
    case Opcode::kTexm3x3:
    case Opcode::kTexdepth:
      PS1X_UNREACHABLE("not an arithmetic opcode");
  }
  for (int ch = 0; ch < 4; ++ch)
    if (mask & (1 << ch)) FinishLanes(res.c[ch], n, inst, model_);
}

void Executor::Commit(const ir::Instruction& inst, Vec& result) {
  Vec& dst = Reg(inst.dst.reg);
  for (int ch = 0; ch < 4; ++ch)
    if (inst.dst.mask & (1 << ch)) std::copy_n(result.c[ch], n_, dst.c[ch]);
}

void Executor::FetchLane(int stage, const float* coord, float* out) {
  const float c[4] = {sem::SampleCoordinate(coord[0]), sem::SampleCoordinate(coord[1]),
                      sem::SampleCoordinate(coord[2]), sem::SampleCoordinate(coord[3])};
  Float4 f = Sample(prep_.inputs->stages[stage], c, model_.filter);
  for (int ch = 0; ch < 4; ++ch) out[ch] = f[ch];
}

void Executor::Texture(const ir::Instruction& inst) {
  const int n = n_;
  const int m = inst.dst.reg.index;
  const int stage = m % kMaxStages;
  const StageArray& stages = prep_.inputs->stages;
  Vec& res = result_[0];
  bool writes = true;    // writes the destination register
  bool fetched = false;  // `res` holds a texture fetch (quantize_texture_fetches applies)
  if (inst.num_src > 0) ReadSource(inst.src[0], src_[0]);
  if (inst.num_src > 1) ReadSource(inst.src[1], src_[1]);
  const Vec& s = src_[0];
  auto tc_at = [&](int set, int lane, float* v) {
    const Vec& t = tc_[(set < 0 ? 0 : set) % kNumTexcoords];
    for (int ch = 0; ch < 4; ++ch) v[ch] = t.c[ch][lane];
  };
  auto src_at = [&](int lane, float* v) {
    for (int ch = 0; ch < 4; ++ch) v[ch] = s.c[ch][lane];
  };
  auto put = [&](int lane, const float* v) {
    for (int ch = 0; ch < 4; ++ch) res.c[ch][lane] = v[ch];
  };
  // D3DTTFF_PROJECTED divide of a 1.0-1.3 `tex`/`texbem` base coordinate.
  auto project = [&](float* v) {
    const StageState& st = stages[stage];
    if (st.projected == 0) return;
    if (st.texture && st.texture->type == TextureType::kCube) return;
    int k = st.projected >= 2 && st.projected <= 4 ? st.projected : 4;
    sem::ProjectedDivide(v, v[k - 1]);
  };
  float v[4], w[4], f[4];
  switch (inst.op) {
    case Opcode::kTex:
      for (int i = 0; i < n; ++i) {
        tc_at(stage, i, v);
        project(v);
        FetchLane(stage, v, f);
        put(i, f);
      }
      fetched = true;
      break;
    case Opcode::kTexcoord:
      for (int i = 0; i < n; ++i) {
        tc_at(stage, i, v);
        for (int ch = 0; ch < 3; ++ch) v[ch] = sem::TexcoordValue(sem::Saturate(v[ch]), model_);
        v[3] = sem::TexcoordValue(1.0f, model_);
        put(i, v);
      }
      break;
    case Opcode::kTexkill:
      writes = false;
      for (int i = 0; i < n; ++i) {
        if (Is14()) {
          const Vec& r = Reg(inst.dst.reg);
          for (int ch = 0; ch < 4; ++ch) v[ch] = r.c[ch][i];
        } else {
          tc_at(stage, i, v);
        }
        if (sem::Killed(v)) discarded_[i] = 1;
      }
      break;
    case Opcode::kTexbem:
    case Opcode::kTexbeml: {
      const auto& mat = stages[stage].bumpenv;
      for (int i = 0; i < n; ++i) {
        tc_at(stage, i, v);
        project(v);
        src_at(i, w);
        float c[4] = {sem::BumpOffset(v[0], mat[0], w[0], mat[2], w[1]),
                      sem::BumpOffset(v[1], mat[1], w[0], mat[3], w[1]), 0.0f, 1.0f};
        FetchLane(stage, c, f);
        if (inst.op == Opcode::kTexbeml) {
          for (float& x : f) x = sem::Fetched(x, model_);
          float l = (w[2] * stages[stage].lscale) + stages[stage].loffset;
          if (model_.quirk_texbeml_clamp_luminance) l = sem::Saturate(l);
          for (float& x : f) x = x * l;
        }
        put(i, f);
      }
      fetched = inst.op == Opcode::kTexbem;
      break;
    }
    case Opcode::kTexreg2ar:
    case Opcode::kTexreg2gb:
    case Opcode::kTexreg2rgb:
      for (int i = 0; i < n; ++i) {
        src_at(i, w);
        float c[4] = {0, 0, 0, 1};
        if (inst.op == Opcode::kTexreg2ar) {
          c[0] = w[3], c[1] = w[0];
        } else if (inst.op == Opcode::kTexreg2gb) {
          c[0] = w[1], c[1] = w[2];
        } else {
          c[0] = w[0], c[1] = w[1], c[2] = w[2];
        }
        FetchLane(stage, c, f);
        put(i, f);
      }
      fetched = true;
      break;
    case Opcode::kTexm3x2pad:
    case Opcode::kTexm3x3pad:
      writes = false;
      for (int i = 0; i < n; ++i) {
        tc_at(m, i, v);
        src_at(i, w);
        pad_[stage].v[i] = sem::Dp3(v, w);
      }
      break;
    case Opcode::kTexm3x2tex:
    case Opcode::kTexm3x2depth: {
      const int p = (m + kMaxStages - 1) % kMaxStages;
      for (int i = 0; i < n; ++i) {
        tc_at(m, i, v);
        src_at(i, w);
        float d = sem::Dp3(v, w);
        if (inst.op == Opcode::kTexm3x2depth) {
          depth_[i] = sem::DepthRatio(pad_[p].v[i], d);
        } else {
          float c[4] = {pad_[p].v[i], d, 0.0f, 1.0f};
          FetchLane(stage, c, f);
          put(i, f);
        }
      }
      if (inst.op == Opcode::kTexm3x2depth) {
        writes = false;
        depth_written_ = true;
      }
      fetched = inst.op == Opcode::kTexm3x2tex;
      break;
    }
    case Opcode::kTexm3x3tex:
    case Opcode::kTexm3x3:
    case Opcode::kTexm3x3spec:
    case Opcode::kTexm3x3vspec: {
      const int p0 = (m + kMaxStages - 2) % kMaxStages;
      const int p1 = (m + kMaxStages - 1) % kMaxStages;
      for (int i = 0; i < n; ++i) {
        tc_at(m, i, v);
        src_at(i, w);
        float nvec[4] = {pad_[p0].v[i], pad_[p1].v[i], sem::Dp3(v, w), 1.0f};
        if (inst.op == Opcode::kTexm3x3) {
          put(i, nvec);
          continue;
        }
        if (inst.op == Opcode::kTexm3x3tex) {
          FetchLane(stage, nvec, f);
        } else {
          float e[3];
          if (inst.op == Opcode::kTexm3x3spec) {
            for (int ch = 0; ch < 3; ++ch) e[ch] = src_[1].c[ch][i];
          } else {
            e[0] = tc_[p0].c[3][i];
            e[1] = tc_[p1].c[3][i];
            e[2] = v[3];
          }
          float r[4] = {0, 0, 0, 1};
          sem::Reflect(nvec, e, r);
          FetchLane(stage, r, f);
        }
        put(i, f);
      }
      fetched = inst.op != Opcode::kTexm3x3;
      break;
    }
    case Opcode::kTexdp3:
    case Opcode::kTexdp3tex:
      for (int i = 0; i < n; ++i) {
        tc_at(m, i, v);
        src_at(i, w);
        float d = sem::Dp3(v, w);
        if (inst.op == Opcode::kTexdp3) {
          float dv[4] = {d, d, d, d};
          put(i, dv);
        } else {
          float c[4] = {d, 0.0f, 0.0f, 1.0f};
          FetchLane(stage, c, f);
          put(i, f);
        }
      }
      fetched = inst.op == Opcode::kTexdp3tex;
      break;
    case Opcode::kTexld:
    case Opcode::kTexcrd: {
      const SrcMod mod = inst.num_src > 0 ? inst.src[0].mod : SrcMod::kNone;
      for (int i = 0; i < n; ++i) {
        src_at(i, v);
        if (mod == SrcMod::kDz) sem::ProjectiveDivide(v, v[2]);
        if (mod == SrcMod::kDw) sem::ProjectiveDivide(v, v[3]);
        if (inst.op == Opcode::kTexld) {
          FetchLane(stage, v, f);
          put(i, f);
        } else {
          for (float& x : v) x = sem::TexcoordValue(x, model_);
          put(i, v);
        }
      }
      fetched = inst.op == Opcode::kTexld;
      break;
    }
    case Opcode::kTexdepth:
      writes = false;
      depth_written_ = true;
      for (int i = 0; i < n; ++i) {
        const Vec& r5 = Reg(inst.dst.reg);
        depth_[i] = sem::DepthRatio(r5.c[0][i], r5.c[1][i]);
      }
      break;
    case Opcode::kNop:
    case Opcode::kMov:
    case Opcode::kAdd:
    case Opcode::kSub:
    case Opcode::kMad:
    case Opcode::kMul:
    case Opcode::kDp3:
    case Opcode::kDp4:
    case Opcode::kLrp:
    case Opcode::kCnd:
    case Opcode::kCmp:
    case Opcode::kBem:
      PS1X_UNREACHABLE("not a texture opcode");
  }
  if (!writes) return;
  const bool quantize_fetch = fetched && inst.op != Opcode::kTexbeml;
  for (int ch = 0; ch < 4; ++ch) {
    if (!(inst.dst.mask & (1 << ch))) continue;
    if (quantize_fetch)
      for (int i = 0; i < n; ++i) res.c[ch][i] = sem::Fetched(res.c[ch][i], model_);
    FinishLanes(res.c[ch], n, inst, model_);
  }
  Commit(inst, res);
}

void Executor::Snapshot(RegisterFile* rf) const {
  auto copy = [](const Vec& v, Float4& out) {
    for (int ch = 0; ch < 4; ++ch) out[ch] = v.c[ch][0];
  };
  for (int i = 0; i < 6; ++i) copy(r_[i], rf->r[i]);
  for (int i = 0; i < 6; ++i) copy(t_[i], rf->t[i]);
  for (int i = 0; i < kNumColors; ++i) copy(v_[i], rf->v[i]);
  for (int i = 0; i < kNumConstants; ++i) copy(c_[i], rf->c[i]);
}

void Executor::RunBatch(size_t first, int n, Output* out, Trace* trace) {
  n_ = n;
  Load(first);
  if (trace) Snapshot(&trace->initial);
  const auto& insts = prep_.program->instructions;
  // A co-issued pair: both halves compute into result_[0] / result_[1] from the pre-pair
  // registers, then both commit.
  for (size_t i = 0; i < insts.size(); ++i) {
    const ir::Instruction& inst = insts[i];
    size_t group_end = i;
    if (inst.op == Opcode::kNop) {
    } else if (ir::IsTexture(inst.op)) {
      Texture(inst);
    } else {
      const bool paired = i + 1 < insts.size() && insts[i + 1].coissue &&
                          ir::IsArith(insts[i + 1].op) && insts[i + 1].op != Opcode::kNop;
      Arith(inst, result_[0]);
      if (paired) {
        Arith(insts[i + 1], result_[1]);
        Commit(inst, result_[0]);
        Commit(insts[i + 1], result_[1]);
        group_end = i + 1;
      } else {
        Commit(inst, result_[0]);
      }
    }
    if (trace) {
      for (size_t k = i; k <= group_end; ++k) {
        TraceStep step;
        step.index = k;
        Snapshot(&step.registers);
        step.discarded = discarded_[0];
        step.depth_written = depth_written_;
        step.depth = depth_[0];
        trace->steps.push_back(step);
      }
    }
    i = group_end;
  }
  const Float4& clear = prep_.inputs->clear;
  for (int lane = 0; lane < n; ++lane) {
    size_t p = first + lane;
    Float4 color;
    for (int ch = 0; ch < 4; ++ch) color[ch] = r_[0].c[ch][lane];
    if (discarded_[lane]) color = clear;
    std::array<uint8_t, 4> rgba8;
    for (int ch = 0; ch < 4; ++ch) rgba8[ch] = sem::OutputUnorm8(color[ch]);
    if (trace) {
      trace->color = color;
      trace->rgba8 = rgba8;
      trace->discarded = discarded_[lane];
      trace->depth_written = depth_written_;
      trace->depth = depth_[lane];
    }
    if (out) {
      if (!out->color.empty()) out->color[p] = color;
      out->rgba8[p] = rgba8;
      out->discarded[p] = discarded_[lane];
      if (prep_.writes_depth) out->depth[p] = depth_[lane];
    }
  }
}
}  // namespace

void RunSimple(const Prepared& prep, Output* out, int threads) {
  const size_t count = size_t(out->width) * size_t(out->height);
  const size_t batches = (count + kBatch - 1) / kBatch;
  TileQueue queue(batches, 16);
  RunWorkers(WorkerCount(count, threads), [&](int) {
    auto exec = std::make_unique<Executor>(prep);
    size_t b0 = 0, b1 = 0;
    while (queue.Next(&b0, &b1)) {
      for (size_t b = b0; b < b1; ++b) {
        size_t first = b * kBatch;
        int n = static_cast<int>(std::min<size_t>(kBatch, count - first));
        exec->RunBatch(first, n, out, nullptr);
      }
    }
  });
}

void TraceSimple(const Prepared& prep, size_t pixel, Trace* trace) {
  auto exec = std::make_unique<Executor>(prep);
  exec->RunBatch(pixel, 1, nullptr, trace);
}

}  // namespace ps1x::interp::detail
