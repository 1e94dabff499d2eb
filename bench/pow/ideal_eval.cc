#include "bench/pow/ideal_eval.h"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace ps1x::bench {
namespace {

using Vec = std::array<double, 4>;

struct State {
  std::array<Vec, 6> r{};
  std::array<Vec, 8> c{};
  Vec v{};
  Vec t{};
};

Vec Read(const State& s, const ir::SrcOperand& src) {
  Vec raw{};
  switch (src.reg.file) {
    case ir::RegFile::kTemp:
      raw = s.r[src.reg.index];
      break;
    case ir::RegFile::kInput:
      raw = s.v;
      break;
    case ir::RegFile::kConst:
      raw = s.c[src.reg.index];
      break;
    case ir::RegFile::kTexture:
      raw = s.t;
      break;
  }
  Vec out{};
  for (int ch = 0; ch < 4; ++ch) {
    double a = raw[size_t(ir::SwizzleComponent(src.swizzle, ch))];
    switch (src.mod) {
      case ir::SrcMod::kNone:
      case ir::SrcMod::kDz:
      case ir::SrcMod::kDw:
        break;
      case ir::SrcMod::kNeg:
        a = -a;
        break;
      case ir::SrcMod::kBias:
        a = a - 0.5;
        break;
      case ir::SrcMod::kBiasNeg:
        a = -(a - 0.5);
        break;
      case ir::SrcMod::kBx2:
        a = 2 * (a - 0.5);
        break;
      case ir::SrcMod::kBx2Neg:
        a = -2 * (a - 0.5);
        break;
      case ir::SrcMod::kComp:
        a = 1 - a;
        break;
      case ir::SrcMod::kX2:
        a = 2 * a;
        break;
      case ir::SrcMod::kX2Neg:
        a = -2 * a;
        break;
    }
    out[size_t(ch)] = a;
  }
  return out;
}

}  // namespace

double IdealR0(const ir::Program& program, double x, std::string* unsupported) {
  State s;
  s.v = {x, x, x, x};
  s.t = {x, x, x, 1};
  for (const ir::Constant& d : program.defs)
    for (int ch = 0; ch < 4; ++ch)
      s.c[d.index][size_t(ch)] = std::clamp(double(d.value[size_t(ch)]), -1.0, 1.0);
  const auto& ins = program.instructions;
  for (size_t i = 0; i < ins.size();) {
    // A co-issued pair reads before either half writes.
    const size_t count = i + 1 < ins.size() && ins[i + 1].coissue ? 2 : 1;
    std::vector<std::pair<const ir::Instruction*, Vec>> results;
    for (size_t k = i; k < i + count; ++k) {
      const ir::Instruction& in = ins[k];
      Vec a{}, b{}, c{}, res{};
      if (in.num_src > 0) a = Read(s, in.src[0]);
      if (in.num_src > 1) b = Read(s, in.src[1]);
      if (in.num_src > 2) c = Read(s, in.src[2]);
      for (int ch = 0; ch < 4; ++ch) {
        const size_t h = size_t(ch);
        switch (in.op) {
          case ir::Opcode::kMov:
          case ir::Opcode::kTexcrd:
            res[h] = a[h];
            break;
          case ir::Opcode::kAdd:
            res[h] = a[h] + b[h];
            break;
          case ir::Opcode::kSub:
            res[h] = a[h] - b[h];
            break;
          case ir::Opcode::kMul:
            res[h] = a[h] * b[h];
            break;
          case ir::Opcode::kMad:
            res[h] = a[h] * b[h] + c[h];
            break;
          case ir::Opcode::kNop:
          case ir::Opcode::kDp3:
          case ir::Opcode::kDp4:
          case ir::Opcode::kLrp:
          case ir::Opcode::kCnd:
          case ir::Opcode::kCmp:
          case ir::Opcode::kBem:
          case ir::Opcode::kTexcoord:
          case ir::Opcode::kTexkill:
          case ir::Opcode::kTex:
          case ir::Opcode::kTexld:
          case ir::Opcode::kTexbem:
          case ir::Opcode::kTexbeml:
          case ir::Opcode::kTexreg2ar:
          case ir::Opcode::kTexreg2gb:
          case ir::Opcode::kTexm3x2pad:
          case ir::Opcode::kTexm3x2tex:
          case ir::Opcode::kTexm3x3pad:
          case ir::Opcode::kTexm3x3tex:
          case ir::Opcode::kTexm3x3spec:
          case ir::Opcode::kTexm3x3vspec:
          case ir::Opcode::kTexreg2rgb:
          case ir::Opcode::kTexdp3tex:
          case ir::Opcode::kTexm3x2depth:
          case ir::Opcode::kTexdp3:
          case ir::Opcode::kTexm3x3:
          case ir::Opcode::kTexdepth:
            *unsupported = "instruction " + std::string(ir::Info(in.op).mnemonic) +
                           " has no ideal-math evaluation";
            return std::numeric_limits<double>::quiet_NaN();
        }
        res[h] *= in.shift >= 0 ? double(1 << in.shift) : 1.0 / double(1 << -in.shift);
        if (in.saturate) res[h] = std::clamp(res[h], 0.0, 1.0);
      }
      results.emplace_back(&in, res);
    }
    for (auto& [in, res] : results) {
      if (in->dst.reg.file != ir::RegFile::kTemp) {
        *unsupported = "a destination other than r#";
        return std::numeric_limits<double>::quiet_NaN();
      }
      for (int ch = 0; ch < 4; ++ch)
        if (in->dst.mask & (1 << ch)) s.r[in->dst.reg.index][size_t(ch)] = res[size_t(ch)];
    }
    i += count;
  }
  return s.r[0][0];
}

}  // namespace ps1x::bench
