// The front end's one entry point: ps.1.x text to a validated ir::Program (preprocessed
// first when the text has a directive line or macros are defined, frontend/preprocess.h).
#pragma once

#include <memory>
#include <optional>

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/preprocess.h"
#include "frontend/source.h"
#include "frontend/validate/validate.h"

namespace ps1x {

struct FrontendOptions {
  ValidateOptions validate;
  bool skip_validation = false;  ///< parse only (used by the printer round-trip of raw syntax)
  PreprocessOptions preprocess;  ///< -D, -I and the include handler
};

struct FrontendResult {
  std::optional<ir::Program> program;  ///< set when there were no errors
  Diagnostics diagnostics;
  /// The preprocessed text when the preprocessor ran: then the spans of `diagnostics` and of
  /// `program` are offsets into it, and it maps them back to the files (SourceFile::Origin).
  std::shared_ptr<const SourceFile> preprocessed;

  /// The file the spans refer to: `preprocessed`, or `original` when the preprocessor did
  /// not run.
  const SourceFile& SpanFile(const SourceFile& original) const {
    return preprocessed ? *preprocessed : original;
  }
};

/// Lexes, parses and validates `file`.
FrontendResult CompileText(const SourceFile& file, const FrontendOptions& options = {});

}  // namespace ps1x
