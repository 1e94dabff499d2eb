// Reading the shader files of testdata/ for the validator tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ps1x::testing {

/// The `*.psh` files directly inside `PS1X_SOURCE_DIR/dir`, sorted by name.
std::vector<std::filesystem::path> ShaderFiles(const std::string& dir);
/// The whole file, or an empty string when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace ps1x::testing
