// Source files and byte-offset spans. Line and column are computed only when a diagnostic is
// formatted (naga/Tint style), so spans stay two integers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ps1x {

/// A half-open byte range [begin, end) into one SourceFile's text.
struct Span {
  uint32_t begin = 0;
  uint32_t end = 0;

  bool operator==(const Span&) const = default;
  bool empty() const { return begin == end; }
};

/// 1-based line and column (column counts bytes).
struct LineCol {
  uint32_t line = 1;
  uint32_t column = 1;
};

/// The text of one shader file together with its display name.
class SourceFile {
 public:
  SourceFile(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }

  /// Line and column of byte offset `offset` (clamped to the end of the text).
  LineCol Locate(uint32_t offset) const;
  /// The text of 1-based line `line`, without its line terminator.
  std::string_view Line(uint32_t line) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<uint32_t> line_starts_;  // byte offset of the start of each line
};

/// The largest input file ps1x reads (shader and scene text): spans are 32-bit offsets, and a
/// device such as /dev/zero must not be read forever.
inline constexpr size_t kMaxInputBytes = size_t(256) << 20;

/// Reads the whole of `path` ("-" is standard input) into `text`. On failure returns false
/// with the reason in `error` (the system's message, or that the input exceeds
/// kMaxInputBytes).
bool ReadInputFile(const std::string& path, std::string* text, std::string* error);

}  // namespace ps1x
