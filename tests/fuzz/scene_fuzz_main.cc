// libFuzzer entry point for scene files: any broken invariant aborts with its description.
// Scenes are named as if they stood in testdata/scenes, so shader paths of the seed corpus
// resolve.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/fuzz/scene_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string name = std::string(PS1X_SOURCE_DIR) + "/testdata/scenes/fuzz.json";
  std::string problem = ps1x::fuzz::CheckSceneInvariants(name, data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "%s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
