// Byte offsets of the values of a JSON text, by key path ("textures.1.format"), so scene
// diagnostics can point at a line and column. nlohmann_json's DOM keeps no positions; this
// runs its SAX parser over an iterator that records how far the lexer has read.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace ps1x::scene {

class JsonLocator {
 public:
  /// Indexes `text` (which must outlive nothing: offsets are copied). Invalid JSON indexes the
  /// prefix before the error.
  explicit JsonLocator(std::string_view text);

  /// Offset of the first byte of the value at `path` ("" is the root); for an object member
  /// that is absent, the offset of the closest enclosing value that exists.
  uint32_t Find(const std::string& path) const;
  /// Whether a value exists at `path`.
  bool Has(const std::string& path) const { return offsets_.count(path) > 0; }

  /// The first key that an object names twice: its path and the offset of the second one.
  struct Duplicate {
    std::string path;
    uint32_t offset = 0;
  };
  const std::optional<Duplicate>& duplicate() const { return duplicate_; }

 private:
  std::unordered_map<std::string, uint32_t> offsets_;
  std::optional<Duplicate> duplicate_;
};

/// Offset of the first '[' or '{' (outside strings) that opens a container nested more than
/// `max_depth` deep, if any. Linear in the text, whatever it holds.
std::optional<uint32_t> FindNestingBeyond(std::string_view text, int max_depth);

/// Offset at which nlohmann_json's parser stops on `text`, for errors its DOM parser reports
/// without a position (a number outside the range of double, for instance): the first byte of
/// the offending token. 0 when the text parses.
uint32_t JsonErrorOffset(std::string_view text);

}  // namespace ps1x::scene
