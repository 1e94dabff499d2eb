// The tiled executor (internal.h, docs/interpreter.md). The program is planned once
// (tiled_plan.h): each instruction becomes a step that names its kernels (tiled_kernels.h)
// for its source modifiers, its operation and its result pipeline, so no per-pixel or
// per-tile decision is left but the texture lookups. A tile of kTile pixels then runs step by step,
// each kernel over every lane of the tile, and a pool of workers takes the tiles from a shared
// queue.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "frontend/ir/analysis.h"
#include "frontend/semantics/semantics.h"
#include "frontend/support/check.h"
#include "runtime/interpreter/internal.h"
#include "runtime/interpreter/thread_pool.h"
#include "runtime/interpreter/tiled_fetch.h"
#include "runtime/interpreter/tiled_inputs.h"
#include "runtime/interpreter/tiled_kernels.h"
#include "runtime/interpreter/tiled_plan.h"
#include "runtime/texture/sampler_lanes.h"

namespace ps1x::interp::detail {
namespace {

using ir::Opcode;
using ir::RegFile;
using ir::SrcMod;
using tiled::FinishKernel;
using tiled::FinishParams;
using tiled::KernelTable;
using tiled::Kind;
using tiled::kTile;
using tiled::Plan;
using tiled::SrcPlan;
using tiled::Step;

// One 4-vector register for a tile of pixels, channel-major (structure of arrays): its four
// channels are arrays of kTile floats in the executor's pool, so that a result is committed
// to its register by swapping arrays instead of copying them. Each array of the pool belongs
// to exactly one channel of one Vec at any time.
struct Vec {
  float* c[4];
};

struct Lanes {
  alignas(64) float v[kTile];
};

class TileExecutor {
 public:
  TileExecutor(const Plan& plan, const Prepared& prep);
  /// Runs pixels [first, first + n) (n <= kTile) and writes their results into `out`.
  void Run(size_t first, int n, Output* out);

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
  float QuantizeTexcoord(float x) const {
    if (!plan_.texcoord_quantize) return x;
    const FinishParams& q = plan_.quantize;
    return sem::Dequantize(sem::Round(x * q.scale, model_.rounding), {q.step_hi, q.step_lo});
  }
  float QuantizeFetch(float x) const {
    if (!plan_.fetch_quantize) return x;
    const FinishParams& q = plan_.quantize;
    return sem::Dequantize(sem::Round(x * q.scale, model_.rounding), {q.step_hi, q.step_lo});
  }

  void Load(size_t first, int n);
  void Arith(const Step& st, Vec& res);
  void Commit(const Step& st, Vec& res);
  void ReadSource(const SrcPlan& src, Vec& dst);
  void Texture(const Step& st, int n);
  void Fetch(int stage, int n, Vec& res);  // samples lanes [0, n) of coord_ into res

  const Plan& plan_;
  const Prepared& prep_;
  const NumericModel& model_;

  Vec r_[6]{};
  Vec t_[6]{};
  Vec v_[kNumColors]{};
  Vec c_[kNumConstants]{};
  Vec tc_[kNumTexcoords]{};
  Vec src_[ir::kMaxSources]{};
  Vec result_[2]{};
  Vec coord_{};     // texture coordinates of a fetch, after SampleCoordinate
  Lanes pad_[6]{};  // texm3x2pad/texm3x3pad dot products, by destination register
  alignas(64) uint8_t discarded_[kTile]{};
  alignas(64) float depth_[kTile]{};
  Vec color_{};
  static constexpr int kNumVecs =
      6 + 6 + kNumColors + kNumConstants + kNumTexcoords + ir::kMaxSources + 2 + 1 + 1;
  alignas(64) float pool_[4 * kNumVecs][kTile]{};
  alignas(64) uint8_t code_[4][kTile]{};
};

TileExecutor::TileExecutor(const Plan& plan, const Prepared& prep)
    : plan_(plan), prep_(prep), model_(*prep.model) {
  int next = 0;
  for (Vec* group : {r_, t_, v_, c_, tc_, src_, result_, &coord_, &color_}) {
    const int count = group == r_ || group == t_ ? 6
                      : group == v_              ? kNumColors
                      : group == c_              ? kNumConstants
                      : group == tc_             ? kNumTexcoords
                      : group == src_            ? ir::kMaxSources
                      : group == result_         ? 2
                                                 : 1;
    for (int i = 0; i < count; ++i)
      for (int ch = 0; ch < 4; ++ch) group[i].c[ch] = pool_[next++];
  }
  PS1X_CHECK(next == 4 * kNumVecs, "every array of the pool belongs to one register");
  // Constants, and inputs that are the same at every pixel, are loaded once: no instruction
  // writes c# or TC(i), and a v# only where `written_v` says so.
  for (int i = 0; i < kNumConstants; ++i)
    for (int ch = 0; ch < 4; ++ch) std::fill_n(c_[i].c[ch], kTile, prep.constants[i][ch]);
  const Inputs& in = *prep.inputs;
  for (int i = 0; i < kNumColors; ++i)
    for (int ch = 0; ch < 4; ++ch)
      std::fill_n(v_[i].c[ch], kTile, sem::LoadColor(in.colors[i].value[ch], model_));
  for (int i = 0; i < kNumTexcoords; ++i)
    for (int ch = 0; ch < 4; ++ch) std::fill_n(tc_[i].c[ch], kTile, in.texcoords[i].value[ch]);
}

void TileExecutor::Load(size_t first, int n) {
  const Inputs& in = *prep_.inputs;
  const uint8_t used_v = plan_.used[size_t(RegFile::kInput)];
  for (int i = 0; i < kNumColors; ++i) {
    if (!(used_v & (1u << i))) continue;
    const PixelInput& input = in.colors[i];
    const tiled::GradientTable* g = plan_.inputs.colors[i] ? &*plan_.inputs.colors[i] : nullptr;
    const auto& finished = plan_.finished_colors[i];
    if (tiled::LoadGradientTile(plan_.color_gradient, plan_.quantize, input, g,
                                finished ? &*finished : nullptr, in.width, first, n, v_[i].c))
      continue;
    if (!tiled::LoadInput(*plan_.k, input, g, in.width, first, n, v_[i].c)) {
      if (plan_.written_v & (1u << i))
        for (int ch = 0; ch < 4; ++ch)
          std::fill_n(v_[i].c[ch], kTile, sem::LoadColor(input.value[ch], model_));
      continue;
    }
    for (int ch = 0; ch < 4; ++ch) plan_.load_color(v_[i].c[ch], plan_.quantize);
  }
  for (int i = 0; i < kNumTexcoords; ++i) {
    const auto& g = plan_.inputs.texcoords[i];
    if (plan_.tc_used & (1u << i))
      tiled::LoadInput(*plan_.k, in.texcoords[i], g ? &*g : nullptr, in.width, first, n, tc_[i].c);
  }
  const uint8_t start_t = plan_.starts[size_t(RegFile::kTexture)];
  for (int i = 0; i < 6; ++i)
    if (start_t & (1u << i))
      for (int ch = 0; ch < 4; ++ch) std::memcpy(t_[i].c[ch], tc_[i].c[ch], sizeof(float) * kTile);
  const uint8_t start_r = plan_.starts[size_t(RegFile::kTemp)];
  for (int i = 0; i < 6; ++i)
    if (start_r & (1u << i))
      for (int ch = 0; ch < 4; ++ch) std::memset(r_[i].c[ch], 0, sizeof(float) * kTile);
  if (plan_.any_texture) std::memset(pad_, 0, sizeof(pad_));
  std::memset(discarded_, 0, sizeof(discarded_));
  if (prep_.writes_depth) std::memset(depth_, 0, sizeof(depth_));
}

void TileExecutor::Arith(const Step& st, Vec& res) {
  // The channels of each source after swizzle and modifier: the register itself, or the
  // modifier's copy of the swizzled component (computed once per component).
  const float* ch[ir::kMaxSources][4];
  for (int s = 0; s < ir::kMaxSources; ++s) {
    const SrcPlan& src = st.src[s];
    for (int c = 0; c < 4; ++c) ch[s][c] = res.c[0];  // a valid array for unread channels
    if (!src.channels) continue;
    const Vec& reg = Reg(src.reg);
    uint8_t done = 0;
    for (int c = 0; c < 4; ++c) {
      if (!(src.channels & (1 << c))) continue;
      const int comp = src.comp[c];
      if (!src.mod) {
        ch[s][c] = reg.c[comp];
        continue;
      }
      if (!(done & (1 << comp))) {
        src.mod(reg.c[comp], src_[s].c[comp]);
        done |= uint8_t(1 << comp);
      }
      ch[s][c] = src_[s].c[comp];
    }
  }
  const ir::WriteMask mask = st.inst->dst.mask;
  const KernelTable& k = *plan_.k;
  switch (st.kind) {
    case Kind::kPerChannel: {
      Vec& out = st.direct ? Reg(st.inst->dst.reg) : res;
      for (int c = 0; c < 4; ++c) {
        if (!(mask & (1 << c))) continue;
        const float* a = ch[st.op_src[0]][c];
        const float* b = ch[st.op_src[1]][c];
        const float* d = ch[st.op_src[2]][c];
        if (st.fused) {
          st.fused(a, b, d, out.c[c], st.params);
          continue;
        }
        st.op(a, b, d, out.c[c]);
        st.finish(out.c[c], st.params);
      }
      break;
    }
    case Kind::kDp3:
    case Kind::kDp4:
      (st.kind == Kind::kDp3 ? k.dp3 : k.dp4)(ch[0], ch[1], res.c[3]);
      st.finish(res.c[3], st.params);
      break;
    case Kind::kBem: {
      const auto& m = prep_.inputs->stages[st.inst->dst.reg.index % kMaxStages].bumpenv;
      const float mat[4] = {m[0], m[1], m[2], m[3]};
      k.bem(ch[0], ch[1], mat, res.c[0], res.c[1]);
      std::fill_n(res.c[2], kTile, 0.0f);
      std::fill_n(res.c[3], kTile, 0.0f);
      for (int c = 0; c < 4; ++c)
        if (mask & (1 << c)) st.finish(res.c[c], st.params);
      break;
    }
    case Kind::kTexture:
      PS1X_UNREACHABLE("a texture step is not arithmetic");
  }
}

void TileExecutor::Commit(const Step& st, Vec& res) {
  if (st.direct) return;
  Vec& dst = Reg(st.inst->dst.reg);
  const uint8_t mask = st.inst->dst.mask;
  if (st.kind == Kind::kDp3 || st.kind == Kind::kDp4) {
    // A dot product is finished once, in the last channel's array, and written to every
    // channel of the mask (the same value the per-channel pipeline would give each): copied
    // to all but the last, which takes the array itself.
    if (!mask) return;
    int last = 3;
    while (!(mask & (1 << last))) --last;
    for (int c = 0; c < last; ++c)
      if (mask & (1 << c)) std::memcpy(dst.c[c], res.c[3], sizeof(float) * kTile);
    std::swap(dst.c[last], res.c[3]);
    return;
  }
  for (int c = 0; c < 4; ++c)
    if (mask & (1 << c)) std::swap(dst.c[c], res.c[c]);
}

void TileExecutor::ReadSource(const SrcPlan& src, Vec& dst) {
  const Vec& reg = Reg(src.reg);
  for (int c = 0; c < 4; ++c) {
    if (src.mod)
      src.mod(reg.c[src.comp[c]], dst.c[c]);
    else
      std::memcpy(dst.c[c], reg.c[src.comp[c]], sizeof(float) * kTile);
  }
}

void TileExecutor::Fetch(int stage, int n, Vec& res) {
  const float* const coord[4] = {coord_.c[0], coord_.c[1], coord_.c[2], coord_.c[3]};
  float* const out[4] = {res.c[0], res.c[1], res.c[2], res.c[3]};
  const bool base = plan_.k == &tiled::BaselineKernels();
  tex::SampleLanes(prep_.inputs->stages[stage], model_.filter, coord, n, out,
                   base ? tex::LaneIsa::kBaseline : tex::LaneIsa::kBest);
}

void TileExecutor::Texture(const Step& step, int n) {
  const ir::Instruction& inst = *step.inst;
  const int m = inst.dst.reg.index;
  const int stage = m % kMaxStages;
  const StageArray& stages = prep_.inputs->stages;
  Vec& res = result_[0];
  bool writes = true;    // writes the destination register
  bool fetched = false;  // `res` holds a texture fetch (quantize_texture_fetches applies)
  if (inst.num_src > 0) ReadSource(step.src[0], src_[0]);
  if (inst.num_src > 1) ReadSource(step.src[1], src_[1]);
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
  auto stash = [&](int lane, const float* c) {  // the coordinate of lane's fetch
    for (int ch = 0; ch < 4; ++ch) coord_.c[ch][lane] = sem::SampleCoordinate(c[ch]);
  };
  // D3DTTFF_PROJECTED divide of a 1.0-1.3 `tex`/`texbem` base coordinate.
  const StageState& sst = stages[stage];
  const bool projects =
      sst.projected != 0 && !(sst.texture && sst.texture->type == TextureType::kCube);
  auto project = [&](float* v) {
    if (!projects) return;
    int k = sst.projected >= 2 && sst.projected <= 4 ? sst.projected : 4;
    sem::ProjectedDivide(v, v[k - 1]);
  };
  float v[4], w[4];
  switch (inst.op) {
    case Opcode::kTex:
      for (int i = 0; i < n && projects; ++i) {
        tc_at(stage, i, v);
        project(v);
        stash(i, v);
      }
      if (!projects) tiled::SampleCoordinates(*plan_.k, tc_[stage % kNumTexcoords].c, coord_.c);
      fetched = true;
      break;
    case Opcode::kTexcoord:
      for (int i = 0; i < n; ++i) {
        tc_at(stage, i, v);
        for (int ch = 0; ch < 3; ++ch) v[ch] = QuantizeTexcoord(sem::Saturate(v[ch]));
        v[3] = QuantizeTexcoord(1.0f);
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
        stash(i, c);
      }
      Fetch(stage, n, res);
      for (int i = 0; inst.op == Opcode::kTexbeml && i < n; ++i) {
        float l = (s.c[2][i] * stages[stage].lscale) + stages[stage].loffset;
        if (model_.quirk_texbeml_clamp_luminance) l = sem::Saturate(l);
        for (int ch = 0; ch < 4; ++ch) res.c[ch][i] = QuantizeFetch(res.c[ch][i]) * l;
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
        stash(i, c);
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
          stash(i, c);
        }
      }
      if (inst.op == Opcode::kTexm3x2depth) writes = false;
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
          stash(i, nvec);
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
          stash(i, r);
        }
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
          stash(i, c);
        }
      }
      fetched = inst.op == Opcode::kTexdp3tex;
      break;
    case Opcode::kTexld:
    case Opcode::kTexcrd: {
      const SrcMod mod = inst.num_src > 0 ? inst.src[0].mod : SrcMod::kNone;
      const bool direct = inst.op == Opcode::kTexld && mod == SrcMod::kNone;
      if (direct) tiled::SampleCoordinates(*plan_.k, s.c, coord_.c);
      if (inst.op == Opcode::kTexcrd && mod != SrcMod::kDz && mod != SrcMod::kDw) {
        // The source's channels become the result (the scratch arrays change hands), each
        // quantized as a texture coordinate over the whole tile.
        for (int ch = 0; ch < 4; ++ch) {
          std::swap(res.c[ch], src_[0].c[ch]);
          if (plan_.texcoord_kernel) plan_.texcoord_kernel(res.c[ch], plan_.quantize);
        }
        break;
      }
      for (int i = 0; i < n && !direct; ++i) {
        src_at(i, v);
        if (mod == SrcMod::kDz) sem::ProjectiveDivide(v, v[2]);
        if (mod == SrcMod::kDw) sem::ProjectiveDivide(v, v[3]);
        if (inst.op == Opcode::kTexld) {
          stash(i, v);
        } else {
          for (float& x : v) x = QuantizeTexcoord(x);
          put(i, v);
        }
      }
      fetched = inst.op == Opcode::kTexld;
      break;
    }
    case Opcode::kTexdepth:
      writes = false;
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
  if (fetched && inst.op != Opcode::kTexbem) Fetch(stage, n, res);  // texbem(l) fetched above
  if (!writes) return;
  const bool quantize_fetch = fetched && inst.op != Opcode::kTexbeml && plan_.fetch_quantize;
  Vec& dst = Reg(inst.dst.reg);
  for (int ch = 0; ch < 4; ++ch) {
    if (!(inst.dst.mask & (1 << ch))) continue;
    if (quantize_fetch && step.fetch_finish) {
      step.fetch_finish(res.c[ch], plan_.quantize);
      continue;
    }
    if (quantize_fetch) plan_.stage_fetch_quantize[size_t(stage)](res.c[ch], plan_.quantize);
    step.finish(res.c[ch], step.params);
  }
  for (int ch = 0; ch < 4; ++ch)
    if (inst.dst.mask & (1 << ch)) std::swap(dst.c[ch], res.c[ch]);
}

void TileExecutor::Run(size_t first, int n, Output* out) {
  Load(first, n);
  const std::vector<Step>& steps = plan_.steps;
  for (size_t i = 0; i < steps.size(); ++i) {
    const Step& st = steps[i];
    if (st.kind == Kind::kTexture) {
      Texture(st, n);
    } else if (st.pair_first) {
      // A co-issued pair: both halves compute from the pre-pair registers, then both commit.
      Arith(st, result_[0]);
      Arith(steps[i + 1], result_[1]);
      Commit(st, result_[0]);
      Commit(steps[i + 1], result_[1]);
      ++i;
    } else {
      Arith(st, result_[0]);
      Commit(st, result_[0]);
    }
  }
  const Float4& clear = prep_.inputs->clear;
  if (n == kTile) {
    const float* r0[4] = {r_[0].c[0], r_[0].c[1], r_[0].c[2], r_[0].c[3]};
    float* color = out->color.empty() ? nullptr : out->color[first].data();
    plan_.k->output_tile(r0, discarded_, clear.data(), color, out->rgba8[first].data(),
                         plan_.quantize);
    std::copy_n(discarded_, n, out->discarded.begin() + std::ptrdiff_t(first));
    if (prep_.writes_depth) std::copy_n(depth_, n, out->depth.begin() + std::ptrdiff_t(first));
    return;
  }
  for (int ch = 0; ch < 4; ++ch)
    plan_.k->output(r_[0].c[ch], discarded_, clear[ch], color_.c[ch], code_[ch]);
  for (int lane = 0; lane < n; ++lane) {
    const size_t p = first + lane;
    for (int ch = 0; ch < 4; ++ch) {
      if (!out->color.empty()) out->color[p][ch] = color_.c[ch][lane];
      out->rgba8[p][ch] = code_[ch][lane];
    }
    out->discarded[p] = discarded_[lane];
  }
  if (prep_.writes_depth) std::copy_n(depth_, n, out->depth.begin() + std::ptrdiff_t(first));
}

}  // namespace

void RunTiled(const Prepared& prep, Output* out, int threads, bool baseline_simd, bool optimize) {
  const KernelTable* avx2 = baseline_simd ? nullptr : tiled::Avx2Kernels();
  const Plan plan = MakePlan(prep, avx2 ? *avx2 : tiled::BaselineKernels(), optimize);
  const size_t count = size_t(out->width) * size_t(out->height);
  const size_t tiles = (count + kTile - 1) / kTile;
  TileQueue queue(tiles, 4);
  RunWorkers(WorkerCount(count, threads), [&](int) {
    auto exec = std::make_unique<TileExecutor>(plan, prep);
    size_t t0 = 0, t1 = 0;
    while (queue.Next(&t0, &t1)) {
      for (size_t t = t0; t < t1; ++t) {
        const size_t first = t * kTile;
        exec->Run(first, static_cast<int>(std::min<size_t>(kTile, count - first)), out);
      }
    }
  });
}

}  // namespace ps1x::interp::detail
