// The input forms of a shader: ps.1.x text, a binary token stream, or a C-style list of
// 32-bit hex numbers (the form in which most published token streams appear), recognised by
// content or named explicitly, each compiled to the same ir::Program.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/bytecode/reader.h"
#include "frontend/diagnostics.h"
#include "frontend/frontend.h"
#include "frontend/source.h"

namespace ps1x::bytecode {

enum class InputFormat : uint8_t { kAuto, kText, kBytecode, kHex };

/// "text", "bytecode", "hex" (and "auto").
std::string_view InputFormatName(InputFormat format);
/// The format named `name` (text, bytecode, hex), if it is one.
std::optional<InputFormat> ParseInputFormat(std::string_view name);

/// Recognises the form of `bytes`: a binary token stream when the first little-endian token
/// is a shader version token (0xFFFF01xx; also 0xFFFE.... vertex shaders and 0xFFFF02xx+ so
/// that they are named as such), a hex list when the first thing after white space and
/// comments is `0x` or `{`, or a `{` is followed by `0x` (a C declaration), text otherwise.
InputFormat DetectInputFormat(std::string_view bytes);

/// Parses a C-style list of 32-bit hex numbers: `0x` numbers (an optional u/l suffix)
/// separated by commas or white space, with // and /* */ comments, braces, and anything
/// before a `{` ignored (so a whole `static const DWORD ps[] = { ... };` reads). Errors
/// (E6030) go to `diags`, located in `file`.
std::vector<uint32_t> ParseHexList(const SourceFile& file, Diagnostics& diags);

/// A shader compiled from any input form.
struct CompiledInput {
  std::optional<ir::Program> program;  ///< set when there were no errors
  Diagnostics diagnostics;
  /// The file the diagnostics point into: the text, or the listing of a token stream (a hex
  /// list with syntax errors: the hex text).
  std::shared_ptr<const SourceFile> file;
  InputFormat format = InputFormat::kText;  ///< the form read
  std::vector<Comment> comments;            ///< token input: the comment tokens
  std::string Format() const { return file ? diagnostics.Format(*file) : std::string(); }
};

/// Compiles `bytes` (named `name` in diagnostics) in the given or detected form.
CompiledInput CompileInput(std::string name, std::string bytes, InputFormat format,
                           const FrontendOptions& options = {});

}  // namespace ps1x::bytecode
