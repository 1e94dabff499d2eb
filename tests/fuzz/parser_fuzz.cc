#include "tests/fuzz/parser_fuzz.h"

#include <initializer_list>

#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/ir/verify.h"

namespace ps1x::fuzz {
namespace {

std::string CheckSpans(const Diagnostics& diags, size_t size) {
  for (const Diagnostic& d : diags.list()) {
    if (d.span.begin > d.span.end || d.span.end > size)
      return "diagnostic span [" + std::to_string(d.span.begin) + ", " +
             std::to_string(d.span.end) + ") outside the text: " + d.message;
  }
  return "";
}

std::string CheckProgram(const ir::Program& program) {
  for (const std::string& problem : ir::Verify(program)) return "verify: " + problem;
  std::string printed = ir::Print(program);
  SourceFile again("printed", printed);
  FrontendOptions parse_only;
  parse_only.skip_validation = true;
  FrontendResult r = CompileText(again, parse_only);
  if (!r.program)
    return "printed program does not parse:\n" + printed + r.diagnostics.Format(again);
  if (!(*r.program == program)) return "printed program parses to a different program:\n" + printed;
  if (ir::Print(*r.program) != printed) return "printing is not stable:\n" + printed;
  return "";
}

}  // namespace

std::string CheckParserInvariants(const uint8_t* data, size_t size) {
  SourceFile file("fuzz.psh", std::string(reinterpret_cast<const char*>(data), size));
  FrontendOptions parse_only;
  parse_only.skip_validation = true;
  for (const FrontendOptions& options : {parse_only, FrontendOptions{}}) {
    FrontendResult r = CompileText(file, options);
    // Spans refer to the preprocessed text when the preprocessor ran, to `file` otherwise.
    const SourceFile& spans = r.SpanFile(file);
    (void)r.diagnostics.Format(spans);
    if (std::string s = CheckSpans(r.diagnostics, spans.text().size()); !s.empty()) return s;
    if (r.program.has_value() == r.diagnostics.HasErrors())
      return "a program was returned together with errors, or neither";
    if (r.program)
      if (std::string s = CheckProgram(*r.program); !s.empty()) return s;
  }
  return "";
}

}  // namespace ps1x::fuzz
