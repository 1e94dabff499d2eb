// Small helpers shared by the front-end tests.
#pragma once

#include <string>

#include "frontend/diagnostics.h"
#include "frontend/ir/program.h"
#include "frontend/parser.h"
#include "frontend/source.h"

namespace ps1x::testing {

struct Parsed {
  ir::Program program;
  Diagnostics diags;
  std::string formatted;  ///< Diagnostics::Format output, file name "t.psh"
};

inline Parsed ParseText(const std::string& text) {
  SourceFile file("t.psh", text);
  Parsed p;
  p.program = Parse(file, p.diags);
  p.formatted = p.diags.Format(file);
  return p;
}

/// "LINE:COL CODE" of every diagnostic in source order, one per line.
inline std::string Positions(const std::string& text) {
  SourceFile file("t.psh", text);
  Diagnostics diags;
  Parse(file, diags);
  std::string out;
  for (const Diagnostic& d : diags.list()) {
    LineCol lc = file.Locate(d.span.begin);
    out += std::to_string(lc.line) + ":" + std::to_string(lc.column) + " " + CodeName(d) + "\n";
  }
  return out;
}

/// The text a span covers.
inline std::string SpanText(const std::string& text, Span s) {
  return text.substr(s.begin, s.end - s.begin);
}

}  // namespace ps1x::testing
