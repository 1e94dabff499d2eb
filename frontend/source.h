// Source files and byte-offset spans. Line and column are computed only when a diagnostic is
// formatted (naga/Tint style), so spans stay two integers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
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

  /// Marks the text as the disassembly listing of a token stream: `offsets[i]` is the byte
  /// offset in the stream of the token that line i + 1 shows. Diagnostics then print
  /// `FILE:+0x001c:` instead of `FILE:LINE:COL:` (frontend/bytecode/reader.h).
  void SetStreamOffsets(std::vector<uint32_t> offsets) { stream_offsets_ = std::move(offsets); }
  bool IsListing() const { return !stream_offsets_.empty(); }
  /// Stream byte offset of 1-based listing line `line` (0 when out of range).
  uint32_t StreamOffset(uint32_t line) const {
    return line >= 1 && line <= stream_offsets_.size() ? stream_offsets_[line - 1] : 0;
  }

 private:
  std::string name_;
  std::string text_;
  std::vector<uint32_t> line_starts_;     // byte offset of the start of each line
  std::vector<uint32_t> stream_offsets_;  // listing of a token stream: see SetStreamOffsets
};

/// The largest input file ps1x reads (shader and scene text): spans are 32-bit offsets, and a
/// device such as /dev/zero must not be read forever.
inline constexpr size_t kMaxInputBytes = size_t(256) << 20;

/// Reads the whole of `path` ("-" is standard input) into `text`. On failure returns false
/// with the reason in `error` (the system's message, or that the input exceeds
/// kMaxInputBytes).
bool ReadInputFile(const std::string& path, std::string* text, std::string* error);

}  // namespace ps1x
