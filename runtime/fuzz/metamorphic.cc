#include "runtime/fuzz/metamorphic.h"

#include <optional>
#include <utility>

#include "frontend/ir/analysis.h"
#include "frontend/ir/printer.h"
#include "frontend/ir/verify.h"

namespace ps1x::fuzz {
namespace {

using ir::Opcode;

bool Arith(const ir::Instruction& in) {
  return !ir::IsTexture(in.op) && in.op != Opcode::kNop;
}

// Components of register `reg` that instruction `in` reads.
uint8_t ReadsOf(const ir::Instruction& in, ir::Register reg) {
  uint8_t out = 0;
  for (int s = 0; s < in.num_src; ++s)
    if (in.src[s].reg == reg) out |= ir::SourceReadMask(in, s);
  return out;
}

bool Writes(const ir::Instruction& in, ir::Register reg, uint8_t comps) {
  return in.has_dst && in.dst.reg == reg && (in.dst.mask & comps);
}

std::optional<ir::Program> Commute(const ir::Program& p, Rng& rng) {
  std::vector<size_t> at;
  for (size_t i = 0; i < p.instructions.size(); ++i) {
    const Opcode op = p.instructions[i].op;
    if (op == Opcode::kAdd || op == Opcode::kMul || op == Opcode::kMad || op == Opcode::kDp3 ||
        op == Opcode::kDp4)
      at.push_back(i);
  }
  if (at.empty()) return std::nullopt;
  ir::Program q = p;
  ir::Instruction& in = q.instructions[at[rng.Below(uint32_t(at.size()))]];
  if (in.src[0] == in.src[1]) return std::nullopt;
  std::swap(in.src[0], in.src[1]);
  return q;
}

std::optional<ir::Program> ViaFree(const ir::Program& p, Rng& rng) {
  const int temps = p.version.code() >= 14 ? 6 : 2;
  std::vector<bool> used(size_t(temps), false);
  for (const ir::Instruction& in : p.instructions) {
    if (in.has_dst && in.dst.reg.file == ir::RegFile::kTemp) used[in.dst.reg.index] = true;
    for (int s = 0; s < in.num_src; ++s)
      if (in.src[s].reg.file == ir::RegFile::kTemp) used[in.src[s].reg.index] = true;
  }
  int free_reg = -1;
  for (int r = temps - 1; r >= 0 && free_reg < 0; --r)
    if (!used[size_t(r)]) free_reg = r;
  if (free_reg < 0) return std::nullopt;
  std::vector<size_t> at;
  for (size_t i = 0; i < p.instructions.size(); ++i) {
    const ir::Instruction& in = p.instructions[i];
    const bool paired =
        in.coissue || (i + 1 < p.instructions.size() && p.instructions[i + 1].coissue);
    if (Arith(in) && in.dst.reg.file == ir::RegFile::kTemp && !paired && in.op != Opcode::kBem)
      at.push_back(i);
  }
  if (at.empty()) return std::nullopt;
  const size_t i = at[rng.Below(uint32_t(at.size()))];
  ir::Program q = p;
  ir::Instruction compute = p.instructions[i];
  const ir::DstOperand original = compute.dst;
  compute.dst.reg = {ir::RegFile::kTemp, uint8_t(free_reg)};
  ir::Instruction move;
  move.op = Opcode::kMov;
  move.has_dst = true;
  move.dst = original;
  move.num_src = 1;
  move.src[0].reg = compute.dst.reg;
  q.instructions[i] = compute;
  q.instructions.insert(q.instructions.begin() + long(i) + 1, move);
  if (q.phase_index > int(i)) ++q.phase_index;
  return q;
}

std::optional<ir::Program> Split(const ir::Program& p, Rng& rng) {
  std::vector<size_t> at;
  for (size_t i = 1; i < p.instructions.size(); ++i) {
    const ir::Instruction& a = p.instructions[i - 1];
    const ir::Instruction& b = p.instructions[i];
    if (!b.coissue || a.op == Opcode::kCnd || b.op == Opcode::kCnd) continue;
    if (ReadsOf(b, a.dst.reg) & a.dst.mask) continue;
    at.push_back(i);
  }
  if (at.empty()) return std::nullopt;
  ir::Program q = p;
  q.instructions[at[rng.Below(uint32_t(at.size()))]].coissue = false;
  return q;
}

std::optional<ir::Program> Join(const ir::Program& p, Rng& rng) {
  std::vector<size_t> at;
  const size_t n = p.instructions.size();
  for (size_t i = 1; i < n; ++i) {
    const ir::Instruction& a = p.instructions[i - 1];
    const ir::Instruction& b = p.instructions[i];
    if (a.coissue || b.coissue || (i + 1 < n && p.instructions[i + 1].coissue)) continue;
    if (!Arith(a) || !Arith(b) || a.op == Opcode::kCnd || b.op == Opcode::kCnd) continue;
    if (p.phase_index == int(i)) continue;
    const bool ca = (a.dst.mask & 0x8) == 0, cb = (b.dst.mask & 0x8) == 0;
    const bool aa = a.dst.mask == 0x8, ab = b.dst.mask == 0x8;
    if (!((ca && ab) || (aa && cb))) continue;
    if (ReadsOf(b, a.dst.reg) & a.dst.mask) continue;
    if (Writes(b, a.dst.reg, a.dst.mask)) continue;
    at.push_back(i);
  }
  if (at.empty()) return std::nullopt;
  ir::Program q = p;
  q.instructions[at[rng.Below(uint32_t(at.size()))]].coissue = true;
  return q;
}

std::optional<ir::Program> Identity(const ir::Program& p) {
  ir::Program q = p;
  ir::Instruction move;
  move.op = Opcode::kMov;
  move.has_dst = true;
  move.dst.reg = {ir::RegFile::kTemp, 0};
  move.num_src = 1;
  move.src[0].reg = {ir::RegFile::kTemp, 0};
  q.instructions.push_back(move);
  return q;
}

}  // namespace

std::vector<Variant> MetamorphicVariants(const ir::Program& program, Rng& rng, int max) {
  std::vector<Variant> out;
  static const char* kKinds[] = {"commute", "via_free", "split", "join", "identity"};
  for (int attempt = 0; attempt < 4 * max && int(out.size()) < max; ++attempt) {
    const std::string kind = kKinds[rng.Below(5)];
    std::optional<ir::Program> q;
    if (kind == "commute") q = Commute(program, rng);
    if (kind == "via_free") q = ViaFree(program, rng);
    if (kind == "split") q = Split(program, rng);
    if (kind == "join") q = Join(program, rng);
    if (kind == "identity") q = Identity(program);
    if (!q) continue;
    ir::CheckValid(*q, ir::VerifyLevel::kStructure, "a metamorphic rewrite");
    const std::string text = ir::Print(*q);
    auto compiled = CompileShader(text);
    if (!compiled) continue;  // the rules forbid this rewrite here
    bool duplicate = false;
    for (const Variant& v : out) duplicate |= v.shader == text;
    if (duplicate) continue;
    out.push_back({kind, text, *compiled});
  }
  return out;
}

}  // namespace ps1x::fuzz
