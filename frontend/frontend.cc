#include "frontend/frontend.h"

#include "frontend/ir/verify.h"
#include "frontend/parser.h"
#include "frontend/parser_codes.h"

namespace ps1x {
namespace {

// Spans are 32-bit byte offsets; a pixel shader is at most a few kilobytes, so anything past
// this limit is not a shader.
constexpr size_t kMaxSourceBytes = 64u << 20;

}  // namespace

FrontendResult CompileText(const SourceFile& file, const FrontendOptions& options) {
  FrontendResult result;
  if (file.text().size() > kMaxSourceBytes) {
    result.diagnostics.AddError({0, 0}, parse_codes::kSourceTooLarge,
                                "the shader source is larger than 64 MiB");
    return result;
  }
  const SourceFile* text = &file;
  if (NeedsPreprocessing(file.text(), options.preprocess)) {
    result.preprocessed = std::make_shared<const SourceFile>(
        Preprocess(file, options.preprocess, result.diagnostics));
    if (result.diagnostics.HasErrors()) return result;
    text = result.preprocessed.get();
  }
  ir::Program program = Parse(*text, result.diagnostics);
  if (result.diagnostics.HasErrors()) return result;
  if (!options.skip_validation) Validate(program, options.validate, result.diagnostics);
  if (result.diagnostics.HasErrors()) return result;
  // What leaves the front end is well formed; validated, it is executable (ir::Verify).
  ir::CheckValid(
      program, options.skip_validation ? ir::VerifyLevel::kStructure : ir::VerifyLevel::kExecutable,
      "the front end");
  result.program = std::move(program);
  return result;
}

}  // namespace ps1x
