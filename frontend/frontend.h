// The front end's one entry point: ps.1.x text to a validated ir::Program.
#pragma once

#include <optional>

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/source.h"
#include "frontend/validate/validate.h"

namespace ps1x {

struct FrontendOptions {
  ValidateOptions validate;
  bool skip_validation = false;  ///< parse only (used by the printer round-trip of raw syntax)
};

struct FrontendResult {
  std::optional<ir::Program> program;  ///< set when there were no errors
  Diagnostics diagnostics;
};

/// Lexes, parses and validates `file`.
FrontendResult CompileText(const SourceFile& file, const FrontendOptions& options = {});

}  // namespace ps1x
