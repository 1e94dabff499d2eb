#include "runtime/fuzz/generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "frontend/frontend.h"
#include "frontend/support/check.h"
#include "runtime/fuzz/generator_program.h"
#include "runtime/fuzz/generator_values.h"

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

float BiasedValue(Rng& rng, std::span<const ValueKind> kinds, float rounded_bound) {
  switch (kinds[rng.Below(uint32_t(kinds.size()))]) {
    case ValueKind::kZero:
      return 0.0f;
    case ValueKind::kOne:
      return 1.0f;
    case ValueKind::kMinusOne:
      return -1.0f;
    case ValueKind::kAlmostOne:
      return 1.0f - 1.0f / 255.0f;
    case ValueKind::kHalf:
      return 0.5f;
    case ValueKind::kTie255:
      return (float(rng.Below(255)) + 0.5f) / 255.0f;
    case ValueKind::kGrid255:
      return float(rng.Below(256)) / 255.0f;
    case ValueKind::kSignedTie255:
      return (float(int(rng.Below(510)) - 255) + 0.5f) / 255.0f;
    case ValueKind::kSignedGrid255:
      return float(int(rng.Below(511)) - 255) / 255.0f;
    case ValueKind::kTie4096:
      return (float(int(rng.Below(8192)) - 4096) + 0.5f) / 4096.0f;
    case ValueKind::kOutOfRange:
      return rng.Chance(1, 2) ? 1.5f : -2.0f;
    case ValueKind::kRangeBound:
      return rng.Chance(1, 2) ? 8.0f : -8.0f;
    case ValueKind::kDenormal:
      return rng.Chance(1, 2) ? 1.0e-40f : -3.0e-39f;
    case ValueKind::kNanOrInfinity: {
      const uint32_t k = rng.Below(3);
      return k == 0   ? std::numeric_limits<float>::quiet_NaN()
             : k == 1 ? std::numeric_limits<float>::infinity()
                      : -std::numeric_limits<float>::infinity();
    }
    case ValueKind::kTwo:
      return 2.0f;
    case ValueKind::kRounded:
      return std::round(rng.Uniform(-rounded_bound, rounded_bound) * 1000.0f) / 1000.0f;
  }
  PS1X_UNREACHABLE("unknown value kind");
}

Result<ir::Program> CompileShader(const std::string& text) {
  SourceFile file("(generated).psh", text);
  FrontendResult r = CompileText(file);
  if (!r.program) return Error{ErrorKind::kInvalidInput, r.diagnostics.Format(file)};
  return std::move(*r.program);
}

Case GenerateCase(uint64_t seed, uint64_t index, const GeneratorOptions& o) {
  Rng rng(seed * 0x100000001B3ull ^ (index + 0x51ED270B27ull));
  Case c;
  c.seed = seed;
  c.index = index;
  const int lo = std::clamp(o.min_version, 10, 14), hi = std::clamp(o.max_version, lo, 14);
  c.version = lo + int(rng.Below(uint32_t(hi - lo + 1)));
  c.shader = gen::BuildProgram(rng, c.version);
  if (Result<ir::Program> compiled = CompileShader(c.shader); compiled)
    c.program = std::move(*compiled);
  else
    c.rejection = compiled.error().message;
  if (c.program) c.scene = MakeScene(*c.program, c.shader, rng, o);
  return c;
}

}  // namespace ps1x::fuzz
