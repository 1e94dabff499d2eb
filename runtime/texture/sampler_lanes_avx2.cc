// The batched sampler's loops for AVX2 with FMA (x86-64 only). With FMA enabled std::fma is one
// instruction instead of a library call, with the same result; the file is compiled without
// contraction like the rest of the library, so no separate multiply and add is fused.
#include "runtime/texture/sampler_lanes.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PS1X_LANES_NS avx2
#define PS1X_LANES_ATTR __attribute__((target("avx2,fma")))
#define PS1X_LANES_FMA 1
#include "runtime/texture/sampler_lanes.inc"

namespace ps1x::tex::lanes {

Lavapipe2dFn Avx2Lavapipe2d() {
  static const Lavapipe2dFn fn =
      __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? &avx2::Lavapipe2d : nullptr;
  return fn;
}

}  // namespace ps1x::tex::lanes
#else
namespace ps1x::tex::lanes {

Lavapipe2dFn Avx2Lavapipe2d() {
  return nullptr;
}

}  // namespace ps1x::tex::lanes
#endif
