#include "tests/validate/test_files.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace ps1x::testing {

std::vector<std::filesystem::path> ShaderFiles(const std::string& dir) {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path root = std::filesystem::path(PS1X_SOURCE_DIR) / dir;
  std::error_code ec;
  if (!std::filesystem::is_directory(root, ec)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(root, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".psh") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ps1x::testing
