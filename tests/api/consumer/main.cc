// Compiles a ps.1.1 shader through the installed <ps1x/ps1x.h>, reads its reflection and
// SPIR-V, and runs it on the reference interpreter. Prints "consumer: ok" on success.
#include <cstdio>

#include "ps1x/ps1x.h"

int main() {
  ps1x::CompileResult r = ps1x::Compile("ps.1.1\nmul r0, v0, c3\n", "consumer.psh");
  if (!r.ok()) {
    std::fputs(r.diagnostics.c_str(), stderr);
    return 1;
  }
  if (r.spirv.empty() || r.spirv[0] != 0x07230203u || !r.reflection.ReadsConstant(3) ||
      r.reflection.FindInput("v0") == nullptr) {
    std::fputs("consumer: unexpected SPIR-V or reflection\n", stderr);
    return 1;
  }
  // v0 = (1, 0.5, 0, 1) and c3 = (1, 1, 1, 0.2): in fixed8 (step 1/255) v0.g loads as
  // roundEven(0.5 * 255) / 255 = 128/255 and c3.a as roundEven(0.2 * 255) / 255 = 51/255, so
  // r0 = (1, 128/255, 0, 51/255) and the UNORM8 output is (255, 128, 0, 51).
  ps1x::DrawInputs in;
  in.colors[0] = ps1x::Varying::Constant({1.0f, 0.5f, 0.0f, 1.0f});
  in.constants[3] = {1.0f, 1.0f, 1.0f, 0.2f};
  ps1x::RunResult run = ps1x::RunReference(*r.shader, in);
  if (!run.ok()) {
    std::fprintf(stderr, "consumer: %s\n", run.error.c_str());
    return 1;
  }
  auto px = run.frame.Rgba8At(0, 0);
  if (px[0] != 255 || px[1] != 128 || px[2] != 0 || px[3] != 51) {
    std::fprintf(stderr, "consumer: pixel (%d, %d, %d, %d)\n", px[0], px[1], px[2], px[3]);
    return 1;
  }
  std::printf("consumer: ok (ps1x %s, %zu SPIR-V words)\n", ps1x::VersionString(), r.spirv.size());
  return 0;
}
