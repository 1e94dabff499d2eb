// User-facing diagnostics: errors and warnings are values with a code, a span and a message.
//
// Printed form (GCC style, architecture.md), the code in brackets at the end:
//
//   shader.psh:3:9: error: texture register t4 is not available in ps.1.1 [E2003]
//    3 | tex t4
//      |     ^~
//   shader.psh:1:1: note: the version is declared here
//
// Codes are numbered per component: lexer/parser E1xxx, validator E2xxx (warnings W2xxx),
// backend E3xxx, scenes/runtime E4xxx. Messages are lower-case, one sentence, no final period.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frontend/source.h"

namespace ps1x {

enum class Severity : uint8_t { kError, kWarning, kNote };

struct DiagnosticNote {
  Span span;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::kError;
  uint16_t code = 0;  ///< e.g. 2003 prints as E2003 (or W2003 for a warning)
  Span span;
  std::string message;
  std::vector<DiagnosticNote> notes;
};

/// Collects diagnostics for one source file. Recovery is the producer's business; the list
/// stops growing after `max_errors` errors (a final "too many errors" note is added).
class Diagnostics {
 public:
  static constexpr size_t kDefaultMaxErrors = 50;

  /// Adds an error and returns it so notes can be attached.
  Diagnostic& AddError(Span span, uint16_t code, std::string message);
  Diagnostic& AddWarning(Span span, uint16_t code, std::string message);

  bool HasErrors() const { return error_count_ > 0; }
  size_t error_count() const { return error_count_; }
  size_t warning_count() const { return warning_count_; }
  bool TooManyErrors() const { return error_count_ >= max_errors_; }
  void set_max_errors(size_t n) { max_errors_ = n; }
  const std::vector<Diagnostic>& list() const { return list_; }
  void Append(const Diagnostics& other);

  /// Formats every diagnostic, sorted by position (stable), with source line and caret.
  std::string Format(const SourceFile& file) const;

 private:
  std::vector<Diagnostic> list_;
  Diagnostic overflow_;  // returned once the cap is reached, never printed
  size_t error_count_ = 0;
  size_t warning_count_ = 0;
  size_t max_errors_ = kDefaultMaxErrors;
};

/// "E2003" / "W2301" for a diagnostic.
std::string CodeName(const Diagnostic& d);

}  // namespace ps1x
