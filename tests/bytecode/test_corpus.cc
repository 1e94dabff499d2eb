#include "tests/bytecode/test_corpus.h"
#include "tests/support/files.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ps1x::testing {

namespace fs = std::filesystem;

fs::path TestdataRoot() {
  return fs::path(PS1X_SOURCE_DIR) / "testdata";
}

std::vector<CorpusShader> CorpusShaders() {
  std::vector<fs::path> paths;
  for (const auto& e : fs::recursive_directory_iterator(TestdataRoot())) {
    if (!e.is_regular_file()) continue;
    fs::path rel = fs::relative(e.path(), TestdataRoot());
    if (*rel.begin() == "errors" || *rel.begin() == "errors-bytecode") continue;
    if (e.path().extension() == ".psh" || e.path().extension() == ".json") paths.push_back(rel);
  }
  std::sort(paths.begin(), paths.end());
  std::vector<CorpusShader> out;
  for (const fs::path& rel : paths) {
    std::string text = test::ReadFile(TestdataRoot() / rel);
    if (rel.extension() == ".psh") {
      out.push_back({rel.generic_string(), std::move(text)});
      continue;
    }
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object() && j.contains("shader_source") && j["shader_source"].is_string())
      out.push_back(
          {rel.generic_string() + ":shader_source", j["shader_source"].get<std::string>()});
  }
  return out;
}

}  // namespace ps1x::testing
