// libFuzzer entry point of the token reader: any broken invariant aborts with its description.
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/bytecode_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string problem = ps1x::fuzz::CheckBytecodeInvariants(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "%s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
