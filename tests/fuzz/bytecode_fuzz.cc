#include "tests/fuzz/bytecode_fuzz.h"

#include <initializer_list>
#include <string_view>
#include <vector>

#include "frontend/bytecode/input.h"
#include "frontend/bytecode/reader.h"
#include "frontend/bytecode/writer.h"
#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/ir/verify.h"

namespace ps1x::fuzz {
namespace {

std::string CheckSpans(const Diagnostics& diags, const SourceFile* file) {
  if (!file) return diags.list().empty() ? "" : "diagnostics without a file";
  const size_t size = file->text().size();
  for (const Diagnostic& d : diags.list()) {
    if (d.span.begin > d.span.end || d.span.end > size)
      return "diagnostic span [" + std::to_string(d.span.begin) + ", " +
             std::to_string(d.span.end) + ") outside the file: " + d.message;
  }
  (void)diags.Format(*file);
  return "";
}

std::string CheckProgram(const ir::Program& program, const FrontendOptions& options) {
  for (const std::string& problem : ir::Verify(program)) return "verify: " + problem;
  // Text read without validation may use tex/texld in the other version's opcode meaning;
  // such a program has no tokens (and a validated one always has).
  if (bytecode::EncodingProblem(program).empty()) {
    const std::vector<uint32_t> tokens = bytecode::Write(program);
    bytecode::ReadResult again = bytecode::Read("again.pso", tokens, options);
    if (!again.program)
      return "written tokens do not read back:\n" + again.diagnostics.Format(*again.listing);
    if (!(*again.program == program)) return "written tokens read back to a different program";
    if (bytecode::Write(*again.program) != tokens) return "writing is not stable";
  } else if (!options.skip_validation) {
    return "a validated program has no token encoding: " + bytecode::EncodingProblem(program);
  }
  const std::string printed = ir::Print(program);
  SourceFile text("printed", printed);
  FrontendOptions parse_only;
  parse_only.skip_validation = true;
  FrontendResult r = CompileText(text, parse_only);
  if (!r.program) return "printed program does not parse:\n" + printed + r.diagnostics.Format(text);
  if (!(*r.program == program)) return "printed program parses to a different program:\n" + printed;
  return "";
}

}  // namespace

std::string CheckBytecodeInvariants(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  FrontendOptions skip;
  skip.skip_validation = true;
  for (const FrontendOptions& options : {skip, FrontendOptions{}}) {
    bytecode::ReadResult r = bytecode::ReadBytes("fuzz.pso", bytes, options);
    if (std::string s = CheckSpans(r.diagnostics, r.listing.get()); !s.empty()) return s;
    if (r.program.has_value() == r.diagnostics.HasErrors())
      return "a program was returned together with errors, or neither";
    if (!r.program) continue;
    if (std::string s = CheckProgram(*r.program, options); !s.empty()) return s;
    if (r.comments.empty() && bytecode::ToBytes(bytecode::Write(*r.program)) != bytes)
      return "a stream without comments is not written back unchanged";
  }
  bytecode::CompiledInput in =
      bytecode::CompileInput("fuzz", std::string(bytes), bytecode::InputFormat::kAuto, skip);
  if (std::string s = CheckSpans(in.diagnostics, in.file.get()); !s.empty()) return s;
  if (in.program.has_value() == in.diagnostics.HasErrors())
    return "auto-detected input: a program together with errors, or neither";
  if (in.program)
    if (std::string s = CheckProgram(*in.program, skip); !s.empty()) return s;
  return "";
}

}  // namespace ps1x::fuzz
