// Helpers of the fuzzers' replay tests: the seed corpus and deterministic mutations of it.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace ps1x::fuzz {

/// The bytes of every file of `dir` (relative to the source tree) ending in `extension`, in
/// name order.
inline std::vector<std::string> ReadSeeds(const std::string& dir, const std::string& extension) {
  std::vector<std::filesystem::path> paths;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(PS1X_SOURCE_DIR) / dir))
    if (e.path().extension() == extension) paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  std::vector<std::string> out;
  for (const std::filesystem::path& p : paths) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    out.push_back(ss.str());
  }
  return out;
}

/// `s` after 1 to `max_edits` random edits, each replacing a byte with, or inserting, one
/// character of `alphabet`, deleting 1 to 3 bytes, or truncating.
inline std::string Mutate(std::string s, std::mt19937& rng, const std::string& alphabet,
                          int max_edits) {
  const int edits = 1 + static_cast<int>(rng() % unsigned(max_edits));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const size_t at = rng() % s.size();
    switch (rng() % 4) {
      case 0:
        s[at] = alphabet[rng() % alphabet.size()];
        break;
      case 1:
        s.insert(s.begin() + long(at), alphabet[rng() % alphabet.size()]);
        break;
      case 2:
        s.erase(at, 1 + rng() % 3);
        break;
      case 3:
        s.resize(at);
        break;
    }
  }
  return s;
}

}  // namespace ps1x::fuzz
