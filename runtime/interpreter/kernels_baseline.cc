// The tiled kernels for the baseline instruction set of the target (SSE2 on x86-64).
#define PS1X_KERNEL_NS baseline
#define PS1X_KERNEL_ATTR
#define PS1X_KERNEL_FMA 0
#include "runtime/interpreter/tiled_kernels.inc"

namespace ps1x::interp::tiled {

const KernelTable& BaselineKernels() {
  static const KernelTable table = baseline::MakeTable();
  return table;
}

}  // namespace ps1x::interp::tiled
