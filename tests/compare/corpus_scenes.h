// The scene corpus the cross-check tests run: every scene of testdata/scenes and
// tests/compare/scenes.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/files.h"

namespace ps1x::test {

/// The paths of the corpus scenes, sorted.
inline std::vector<std::string> CorpusScenes() {
  std::vector<std::string> files;
  for (const char* sub : {"testdata/scenes", "tests/compare/scenes"})
    for (const auto& p : ListFiles(std::filesystem::path(PS1X_SOURCE_DIR) / sub, ".json"))
      files.push_back(p.string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace ps1x::test
