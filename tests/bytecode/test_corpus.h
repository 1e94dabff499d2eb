// The shader programs of testdata/ for the token-stream tests: every .psh file outside
// testdata/errors/ and every scene's inline `shader_source`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ps1x::testing {

struct CorpusShader {
  std::string name;  ///< path relative to testdata/ (a scene's: "scenes/x.json:shader_source")
  std::string text;
};

std::filesystem::path TestdataRoot();
std::vector<CorpusShader> CorpusShaders();

}  // namespace ps1x::testing
