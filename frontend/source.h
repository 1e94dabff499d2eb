// Source files and byte-offset spans. Line and column are computed only when a diagnostic is
// formatted (naga/Tint style), so spans stay two integers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/support/result.h"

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

class SourceFile;

/// Where a byte of a (possibly preprocessed) text was written: a file as read from disk or
/// given by the caller, and a byte offset into its text.
struct SourceOrigin {
  const SourceFile* file = nullptr;
  uint32_t offset = 0;
  int instance = -1;  ///< index into SourceMap::instances; -1 when the text is not preprocessed
};

/// How the text the preprocessor produced maps back to the files it read. Each inclusion of a
/// file is one instance (the same file included twice has two, with different parents).
struct SourceMap {
  struct Instance {
    std::shared_ptr<const SourceFile> file;
    int parent = -1;             ///< the instance holding the #include; -1 for the main file
    uint32_t parent_offset = 0;  ///< the '#' of that #include in the parent's text
  };
  /// Output bytes [begin, begin + length) come from instance bytes [offset, offset + length);
  /// later bytes up to the next segment stay at offset + length (a macro expansion maps to
  /// the macro's name at the place it is used).
  struct Segment {
    uint32_t begin = 0;
    uint32_t instance = 0;
    uint32_t offset = 0;
    uint32_t length = 0;
  };
  std::vector<Instance> instances;  ///< [0] is the main file
  std::vector<Segment> segments;    ///< sorted by begin
};

/// The text of one shader file together with its display name. A preprocessed file also
/// carries the map back to the files it was made from.
class SourceFile {
 public:
  SourceFile(std::string name, std::string text);
  SourceFile(std::string name, std::string text, std::shared_ptr<const SourceMap> map);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  const SourceMap* map() const { return map_.get(); }

  /// Line and column of byte offset `offset` (clamped to the end of the text); for a
  /// preprocessed text, those of the place it was written (see Origin for the file).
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

  /// Where byte `offset` of this text was written (itself when not preprocessed).
  SourceOrigin Origin(uint32_t offset) const;
  /// The #include directives that brought `origin`'s file in, innermost first.
  std::vector<SourceOrigin> IncludedFrom(const SourceOrigin& origin) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<uint32_t> line_starts_;     // byte offset of the start of each line
  std::vector<uint32_t> stream_offsets_;  // listing of a token stream: see SetStreamOffsets
  std::shared_ptr<const SourceMap> map_;
};

/// The largest input file ps1x reads (shader and scene text): spans are 32-bit offsets, and a
/// device such as /dev/zero must not be read forever.
inline constexpr size_t kMaxInputBytes = size_t(256) << 20;

/// Reads the whole of `path` ("-" is standard input). On failure the error's message is the
/// reason: the system's message (ErrorKind::kIo), or that the input exceeds kMaxInputBytes
/// (ErrorKind::kLimit).
Result<std::string> ReadInputFile(const std::string& path);

}  // namespace ps1x
