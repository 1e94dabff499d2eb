#include "bench/pow/addition_chain.h"

#include <algorithm>
#include <functional>

namespace ps1x::bench {
namespace {

bool Search(int n, int length, AdditionChain& c,
            const std::function<bool(const AdditionChain&)>& accept) {
  const int k = int(c.values.size());  // index of the value to add
  if (k - 1 == length) return c.values.back() == n && accept(c);
  const int remaining = length - k;  // steps after this one
  for (int i = k - 1; i >= 0; --i) {
    for (int j = i; j >= 0; --j) {
      const int v = c.values[size_t(i)] + c.values[size_t(j)];
      if (v <= c.values.back() || v > n) continue;
      // Doubling on every remaining step is the fastest growth.
      if ((static_cast<long long>(v) << remaining) < n) break;  // smaller j only smaller
      if (remaining == 0 && v != n) continue;
      c.values.push_back(v);
      c.ops.emplace_back(i, j);
      if (Search(n, length, c, accept)) return true;
      c.values.pop_back();
      c.ops.pop_back();
    }
  }
  return false;
}

std::string Operand(int value_index, const std::vector<int>& reg) {
  return reg[size_t(value_index)] < 0 ? "v0" : "r" + std::to_string(reg[size_t(value_index)]);
}

std::string ValueList(const AdditionChain& c) {
  std::string s;
  for (int v : c.values) s += (s.empty() ? "" : ",") + std::to_string(v);
  return s;
}

// The first chain for n of exactly `length` steps that `accept` takes, or nullopt.
std::optional<AdditionChain> FindChain(int n, int length,
                                       const std::function<bool(const AdditionChain&)>& accept) {
  AdditionChain c;
  c.values = {1};
  if (Search(n, length, c, accept)) return c;
  return std::nullopt;
}

}  // namespace

std::optional<std::vector<int>> AllocateRegisters(const AdditionChain& chain, bool x_in_register,
                                                  int registers) {
  const int count = int(chain.values.size());
  const int last = count - 1;
  // last_use[v]: the step that reads value v last (v itself when nothing reads it).
  std::vector<int> last_use(static_cast<size_t>(count));
  for (int v = 0; v < count; ++v) last_use[size_t(v)] = v;
  for (int k = 1; k < count; ++k) {
    auto [i, j] = chain.ops[size_t(k - 1)];
    last_use[size_t(i)] = std::max(last_use[size_t(i)], k);
    last_use[size_t(j)] = std::max(last_use[size_t(j)], k);
  }
  last_use[size_t(last)] = count;  // the result stays until the end
  std::vector<int> reg(static_cast<size_t>(count), -1);
  std::vector<bool> busy(static_cast<size_t>(registers), false);
  auto take = [&]() -> int {
    for (int r = 0; r < registers; ++r)
      if (!busy[size_t(r)]) {
        busy[size_t(r)] = true;
        return r;
      }
    return -1;
  };
  if (x_in_register && (reg[0] = take()) < 0) return std::nullopt;
  for (int k = 1; k < count; ++k) {
    auto [i, j] = chain.ops[size_t(k - 1)];
    // Operands read for the last time free their registers: the destination may reuse one.
    for (int v : {i, j})
      if (last_use[size_t(v)] == k && reg[size_t(v)] >= 0) busy[size_t(reg[size_t(v)])] = false;
    if ((reg[size_t(k)] = take()) < 0) return std::nullopt;
    if (last_use[size_t(k)] == k) busy[size_t(reg[size_t(k)])] = false;
  }
  // Rename so the result is in register 0.
  const int result = reg[size_t(last)];
  for (int& r : reg) {
    if (r == result)
      r = 0;
    else if (r == 0)
      r = result;
  }
  return reg;
}

std::optional<ChainProgram> SuccessiveMultiplication(int n) {
  if (n < 2) return std::nullopt;
  for (int length = 1; length <= 16; ++length) {
    ChainProgram out;
    std::vector<int> reg;
    // ps.1.1: r0, r1; x in v0.
    if (length <= 8) {
      auto c = FindChain(n, length, [&](const AdditionChain& ch) {
        auto r = AllocateRegisters(ch, false, 2);
        if (r) reg = *r;
        return r.has_value();
      });
      if (c) {
        out.chain = *c;
        std::string t = "ps.1.1\n";
        for (int k = 1; k <= length; ++k) {
          auto [i, j] = c->ops[size_t(k - 1)];
          t += "mul r" + std::to_string(reg[size_t(k)]) + ", " + Operand(i, reg) + ", " +
               Operand(j, reg) + "\n";
        }
        out.text = t;
        out.description = "ps.1.1, " + std::to_string(length) + " mul: " + ValueList(*c);
        return out;
      }
      // ps.1.4 without a phase marker: r0-r5, x in v0.
      c = FindChain(n, length, [&](const AdditionChain& ch) {
        auto r = AllocateRegisters(ch, false, 6);
        if (r) reg = *r;
        return r.has_value();
      });
      if (c) {
        out.chain = *c;
        std::string t = "ps.1.4\n";
        for (int k = 1; k <= length; ++k) {
          auto [i, j] = c->ops[size_t(k - 1)];
          t += "mul r" + std::to_string(reg[size_t(k)]) + ", " + Operand(i, reg) + ", " +
               Operand(j, reg) + "\n";
        }
        out.text = t;
        out.description = "ps.1.4, " + std::to_string(length) + " mul: " + ValueList(*c);
        return out;
      }
      continue;
    }
    // ps.1.4, two phases: texcrd brings x into a register in phase 1 (v# is readable only
    // in phase 2); the colour channels carry the values across the marker.
    auto c = FindChain(n, length, [&](const AdditionChain& ch) {
      auto r = AllocateRegisters(ch, true, 6);
      if (r) reg = *r;
      return r.has_value();
    });
    if (!c) continue;
    out.chain = *c;
    out.x_from_texcrd = true;
    std::string t =
        "ps.1.4\ndef c0, 1.0, 1.0, 1.0, 1.0\ntexcrd r" + std::to_string(reg[0]) + ".rgb, t0\n";
    for (int k = 1; k <= length; ++k) {
      if (k == 9) t += "phase\n";
      auto [i, j] = c->ops[size_t(k - 1)];
      t += "mul r" + std::to_string(reg[size_t(k)]) + ".rgb, " + Operand(i, reg) + ", " +
           Operand(j, reg) + "\n";
    }
    t += "+mov r0.a, c0\n";
    out.text = t;
    out.description =
        "ps.1.4 (2 phases, texcrd), " + std::to_string(length) + " mul: " + ValueList(*c);
    return out;
  }
  return std::nullopt;
}

}  // namespace ps1x::bench
