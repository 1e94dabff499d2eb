// Reading the shader files of testdata/ for the validator tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ps1x::testing {

/// The `*.psh` files directly inside `PS1X_SOURCE_DIR/dir`, sorted by name.
std::vector<std::filesystem::path> ShaderFiles(const std::string& dir);

}  // namespace ps1x::testing
