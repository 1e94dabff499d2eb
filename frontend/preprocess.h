// The C preprocessor that runs before the ps.1.x parser, as Microsoft's assembler runs one
// (D3DXAssembleShader takes macro definitions and an include handler). It is Boost.Wave,
// driven so that:
//   - included files are read through ps1x (ReadInputFile, or the caller's IncludeHandler),
//     never by the library itself;
//   - every byte of the output maps back to the file, line and column it was written at, a
//     macro expansion to the macro's name where it is used (SourceMap); diagnostics print
//     there, with one "included from" note per #include;
//   - assembler comments (`;` to the end of the line) are removed first, so an apostrophe in
//     one is not read as a C character literal;
//   - `#line` is accepted and has no effect (diagnostics always name the physical line);
//   - hostile input ends with a diagnostic: include nesting (kMaxIncludeDepth), the number of
//     files opened (kMaxIncludes), macro expansion (kMaxExpansionTokens), parenthesis nesting
//     (kMaxParenDepth, which bounds the library's recursion) and the output size are capped.
// Codes E1030-E1039 (parser_codes.h).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics.h"
#include "frontend/source.h"
#include "frontend/support/result.h"

namespace ps1x {

/// One `-D NAME[=VALUE]`: a name alone defines it as 1, as the C preprocessor does.
struct MacroDefinition {
  std::string name;
  std::string value = "1";
};

/// A file an `#include` reads: `path` is the name diagnostics show for it (unique per file).
struct IncludedFile {
  std::string path;
  std::string text;
};

/// Reads the `#include` that `includer` (a file name as shown in diagnostics) asks for:
/// `name` as written between the quotes or brackets, `system` for the <...> form. On failure
/// the error's message is the reason ("not found in ...").
using IncludeHandler = std::function<Result<IncludedFile>(const std::string& name, bool system,
                                                          const std::string& includer)>;

struct PreprocessOptions {
  std::vector<MacroDefinition> defines;
  /// Searched in order for `#include "x"` (after the including file's folder) and <x>.
  std::vector<std::string> include_dirs;
  /// Replaces the search of the file system when set.
  IncludeHandler include;
};

inline constexpr int kMaxIncludeDepth = 32;
inline constexpr int kMaxIncludes = 512;
inline constexpr size_t kMaxExpansionTokens = size_t(1) << 20;
inline constexpr int kMaxParenDepth = 256;
inline constexpr size_t kMaxPreprocessedBytes = size_t(16) << 20;

/// Whether the preprocessor has work to do: `text` has a line whose first non-blank character,
/// outside comments, is '#', or `options` defines macros.
bool NeedsPreprocessing(std::string_view text, const PreprocessOptions& options);

/// The searching include handler: "x" is looked up in the folder of the including file, then
/// in `dirs`; <x> only in `dirs`. Files are read with ReadInputFile.
IncludeHandler FileSystemIncludeHandler(std::vector<std::string> dirs);

/// Preprocesses `file`: returns the output text with its SourceMap (named as `file`). The
/// preprocessor's own diagnostics go to `diags` with spans in the returned text; after an
/// error the text is what was produced up to it.
SourceFile Preprocess(const SourceFile& file, const PreprocessOptions& options, Diagnostics& diags);

}  // namespace ps1x
