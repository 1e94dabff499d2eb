#include "tests/support/golden.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "tests/support/files.h"

namespace ps1x::test {

namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

bool UpdateGoldens() {
  const char* v = std::getenv("PS1X_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

std::string LineDiff(const std::string& expected, const std::string& actual, size_t max_lines) {
  const std::vector<std::string> a = Lines(expected), b = Lines(actual);
  // Longest common subsequence of lines (goldens are small: quadratic is fine).
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<uint32_t>> lcs(n + 1, std::vector<uint32_t>(m + 1, 0));
  for (size_t i = n; i-- > 0;)
    for (size_t j = m; j-- > 0;)
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  std::string out;
  size_t shown = 0, i = 0, j = 0;
  auto emit = [&](char sign, size_t line, const std::string& text) {
    if (shown++ < max_lines) out += sign + std::to_string(line + 1) + ": " + text + "\n";
  };
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      ++i, ++j;
    } else if (i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1])) {
      emit('-', i, a[i]);
      ++i;
    } else {
      emit('+', j, b[j]);
      ++j;
    }
  }
  if (out.empty() && expected != actual) out = "(the texts differ only in line endings)\n";
  if (shown > max_lines) out += "... " + std::to_string(shown - max_lines) + " more lines\n";
  return out;
}

::testing::AssertionResult MatchesGolden(const std::filesystem::path& golden,
                                         const std::string& actual) {
  if (UpdateGoldens()) {
    WriteFile(golden, actual);
    return ::testing::AssertionSuccess();
  }
  const std::string expected = ReadFile(golden);
  if (expected == actual) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << golden.string() << " differs (- golden, + now; PS1X_UPDATE_GOLDENS=1 rewrites it):\n"
         << LineDiff(expected, actual);
}

}  // namespace ps1x::test
