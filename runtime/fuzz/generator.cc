#include "runtime/fuzz/generator.h"

#include <algorithm>

#include "frontend/frontend.h"
#include "runtime/fuzz/generator_program.h"

namespace ps1x::fuzz {

uint64_t Rng::Next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

uint32_t Rng::Below(uint32_t n) {
  return n <= 1 ? 0 : uint32_t(Next() % n);
}

float Rng::Uniform(float lo, float hi) {
  const float u = float(Next() >> 40) / float(1ull << 24);  // [0, 1), 24 bits
  return lo + (hi - lo) * u;
}

std::optional<ir::Program> CompileShader(const std::string& text, std::string* error) {
  SourceFile file("(generated).psh", text);
  FrontendResult r = CompileText(file);
  if (!r.program) {
    if (error != nullptr) *error = r.diagnostics.Format(file);
    return std::nullopt;
  }
  return r.program;
}

Case GenerateCase(uint64_t seed, uint64_t index, const GeneratorOptions& o) {
  Rng rng(seed * 0x100000001B3ull ^ (index + 0x51ED270B27ull));
  Case c;
  c.seed = seed;
  c.index = index;
  const int lo = std::clamp(o.min_version, 10, 14), hi = std::clamp(o.max_version, lo, 14);
  c.version = lo + int(rng.Below(uint32_t(hi - lo + 1)));
  c.shader = gen::BuildProgram(rng, c.version);
  c.program = CompileShader(c.shader, &c.rejection);
  if (c.program) c.scene = MakeScene(*c.program, c.shader, rng, o);
  return c;
}

}  // namespace ps1x::fuzz
