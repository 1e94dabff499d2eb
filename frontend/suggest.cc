#include "frontend/suggest.h"

#include <algorithm>
#include <vector>

namespace ps1x {
namespace {

// Optimal string alignment distance: insertions, deletions, substitutions and transpositions
// of neighbours each cost 1.
size_t EditDistance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::optional<std::string> Nearest(std::string_view word, const std::vector<std::string>& names,
                                   size_t max_distance) {
  if (word.empty() || word.size() > 32) return std::nullopt;
  size_t best = max_distance + 1;
  const std::string* choice = nullptr;
  bool tie = false;
  for (const std::string& name : names) {
    size_t d = EditDistance(word, name);
    if (d < best) {
      best = d;
      choice = &name;
      tie = false;
    } else if (d == best) {
      tie = true;
    }
  }
  if (!choice || tie || best == 0) return std::nullopt;
  return *choice;
}

}  // namespace

std::optional<std::string> NearestMnemonic(std::string_view lower) {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v = {"def", "phase"};
#define PS1X_OPCODE(name, mnemonic, ...) v.push_back(mnemonic);
#include "frontend/ir/opcodes.def"
#undef PS1X_OPCODE
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }();
  return Nearest(lower, kNames, lower.size() <= 3 ? 1 : 2);
}

std::optional<std::string> NearestRegister(std::string_view lower) {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v;
    for (int i = 0; i < 6; ++i) v.push_back("r" + std::to_string(i));
    for (int i = 0; i < 6; ++i) v.push_back("t" + std::to_string(i));
    for (int i = 0; i < 8; ++i) v.push_back("c" + std::to_string(i));
    for (int i = 0; i < 2; ++i) v.push_back("v" + std::to_string(i));
    return v;
  }();
  // A letter typed for a look-alike digit ("vo", "rl") names one register, though every index
  // is one edit away.
  if (lower.size() >= 2) {
    std::string fixed(lower);
    for (size_t i = 1; i < fixed.size(); ++i) {
      if (fixed[i] == 'o') fixed[i] = '0';
      if (fixed[i] == 'l' || fixed[i] == 'i') fixed[i] = '1';
    }
    if (fixed != lower && std::find(kNames.begin(), kNames.end(), fixed) != kNames.end())
      return fixed;
  }
  return Nearest(lower, kNames, 1);
}

std::string DidYouMean(const std::optional<std::string>& suggestion) {
  return suggestion ? "; did you mean '" + *suggestion + "'?" : "";
}

}  // namespace ps1x
