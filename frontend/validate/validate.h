// The ps.1.x validator: every per-version rule of the reference (§2-§6, §10) checked on a
// parsed ir::Program. Errors carry E2xxx codes, warnings W2xxx (validate/codes.h).
#pragma once

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"

namespace ps1x {

struct ValidateOptions {
  /// Report the D9-documented rules that the DX8.1 runtime does not enforce as errors
  /// instead of warnings (§10, last list).
  bool strict_d9 = false;
};

/// Checks `program` and appends every violation to `diags`. The program is valid when no
/// error was added.
void Validate(const ir::Program& program, const ValidateOptions& options, Diagnostics& diags);

}  // namespace ps1x
