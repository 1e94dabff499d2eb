// The tiled kernels for AVX2 and FMA (x86-64 only). The file is compiled without contraction
// like the rest of the interpreter: the only fused multiply-add is the explicit one of the
// bounded quantizer, where it rounds as the baseline's multiply and add do (tiled_kernels.h),
// so every lane computes what the baseline kernels compute.
#include "runtime/interpreter/tiled_kernels.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PS1X_KERNEL_NS avx2
#define PS1X_KERNEL_ATTR __attribute__((target("avx2,fma")))
#define PS1X_KERNEL_FMA 1
#include "runtime/interpreter/tiled_kernels.inc"

namespace ps1x::interp::tiled {

const KernelTable* Avx2Kernels() {
  static const KernelTable* const table = [] {
    static KernelTable t = avx2::MakeTable();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? &t : nullptr;
  }();
  return table;
}

}  // namespace ps1x::interp::tiled
#else
namespace ps1x::interp::tiled {

const KernelTable* Avx2Kernels() {
  return nullptr;
}

}  // namespace ps1x::interp::tiled
#endif
