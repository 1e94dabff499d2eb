#include "tests/validate/test_files.h"

#include "tests/support/files.h"

namespace ps1x::testing {

std::vector<std::filesystem::path> ShaderFiles(const std::string& dir) {
  return test::ListFiles(std::filesystem::path(PS1X_SOURCE_DIR) / dir, ".psh");
}

}  // namespace ps1x::testing
